#include "core/env/noop_reset_env.h"

#include <string>

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"

namespace dojo::core {
namespace {
// Mixed into the reset seed so this stream differs from the scene's and the other wrappers'.
constexpr std::uint64_t kStreamTag = 0x4E00B5E7ull;
}  // namespace

NoopResetEnv::NoopResetEnv(std::unique_ptr<PixelEnv> inner, int noopMax)
    : PixelWrapper(std::move(inner), frameShapeOf(inner)), m_noopMax(noopMax) {
  if (noopMax < 1) throw InputError({.key = "noop_max"}, "must be at least 1, got " + std::to_string(noopMax));
  m_noop = Eigen::VectorXf::Zero(m_inner->actionSpace().flatSize());
}

void NoopResetEnv::resetFrame(std::optional<std::uint64_t> seed) {
  if (seed) m_rng.reseed(*seed ^ kStreamTag);
  passWeights();
  m_inner->resetFrame(seed);
  // 1..noop_max NOOP frames; an episode that ends meanwhile starts again (unseeded).
  m_lastNoops = 1 + static_cast<int>(m_rng.integer(static_cast<std::uint64_t>(m_noopMax)));
  for (int i = 0; i < m_lastNoops; ++i) {
    m_inner->stepFrame(m_noop, m_scratch);
    if (m_scratch.terminated || m_scratch.truncated) m_inner->resetFrame(std::nullopt);
  }
}

void NoopResetEnv::stepFrame(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  m_inner->stepFrame(action, out);
}

std::string NoopResetEnv::snapshot() const {
  BinaryWriter out;
  writeRngState(out, m_rng);
  out.write<std::int32_t>(m_lastNoops);
  out.writeBlob(m_inner->snapshot());
  return out.bytes();
}

void NoopResetEnv::restore(const std::string& snapshot) {
  BinaryReader in(snapshot, "no-op reset snapshot");
  Rng rng;
  readRngState(in, rng);
  const auto noops = in.read<std::int32_t>();
  if (noops < 0) in.corrupt("no-op count");
  const std::string inner = in.readString();
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_inner->restore(inner);
  m_rng = rng;
  m_lastNoops = noops;
}

}  // namespace dojo::core
