#include "core/env/sticky_action_env.h"

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"

namespace dojo::core {
namespace {
// Mixed into the reset seed so this stream differs from the scene's and the other wrappers'.
constexpr std::uint64_t kStreamTag = 0x5717C4A0A1E5ull;
}  // namespace

StickyActionEnv::StickyActionEnv(std::unique_ptr<PixelEnv> inner, double probability)
    : PixelWrapper(std::move(inner), frameShapeOf(inner)), m_probability(probability) {
  if (!(probability >= 0.0 && probability <= 1.0))
    throw InputError({.key = "repeat_action_probability"}, "must be in [0, 1]");
  m_lastAction = Eigen::VectorXf::Zero(m_inner->actionSpace().flatSize());
}

void StickyActionEnv::resetFrame(std::optional<std::uint64_t> seed) {
  if (seed) m_rng.reseed(*seed ^ kStreamTag);
  m_lastAction.setZero();
  passWeights();
  m_inner->resetFrame(seed);
}

void StickyActionEnv::stepFrame(const Eigen::VectorXf& action, StepResult& out) {
  // With probability p the previous action sticks; otherwise the new one replaces it.
  if (!(m_rng.uniform() < m_probability)) m_lastAction = action;
  passWeights();
  m_inner->stepFrame(m_lastAction, out);
}

std::string StickyActionEnv::snapshot() const {
  BinaryWriter out;
  writeRngState(out, m_rng);
  out.write<std::uint32_t>(static_cast<std::uint32_t>(m_lastAction.size()));
  for (float value : m_lastAction) out.write<float>(value);
  out.writeBlob(m_inner->snapshot());
  return out.bytes();
}

void StickyActionEnv::restore(const std::string& snapshot) {
  BinaryReader in(snapshot, "sticky action snapshot");
  Rng rng;
  readRngState(in, rng);
  if (in.read<std::uint32_t>() != static_cast<std::uint32_t>(m_lastAction.size())) in.corrupt("action size");
  Eigen::VectorXf last(m_lastAction.size());
  for (float& value : last) value = in.read<float>();
  const std::string inner = in.readString();
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_inner->restore(inner);
  m_rng = rng;
  m_lastAction = last;
}

}  // namespace dojo::core
