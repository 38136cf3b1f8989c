#include "core/env/max_and_skip_env.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/base/binary_io.h"

namespace dojo::core {

void maxPoolFrames(const std::uint8_t* a, const std::uint8_t* b, std::uint8_t* out, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) out[i] = std::max(a[i], b[i]);
}

MaxAndSkipEnv::MaxAndSkipEnv(std::unique_ptr<PixelEnv> inner, int skip)
    : PixelWrapper(std::move(inner), frameShapeOf(inner)), m_skip(skip) {
  if (skip < 1) throw InputError({.key = "frame_skip"}, "must be at least 1, got " + std::to_string(skip));
  m_previous.resize(frameShape().size());
  m_pooled.resize(frameShape().size());
}

void MaxAndSkipEnv::resetFrame(std::optional<std::uint64_t> seed) {
  passWeights();
  m_inner->resetFrame(seed);
  std::memcpy(m_pooled.data(), m_inner->frame(), m_pooled.size());
}

void MaxAndSkipEnv::stepFrame(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  const std::size_t terms = rewardTerms().size();
  out.reward = 0.0;
  out.rewardTerms.setZero(static_cast<Eigen::Index>(terms));
  out.terminated = out.truncated = out.success = false;
  // Repeat the action; sum what each frame earned; stop early at the end of the episode.
  int played = 0;
  for (int i = 0; i < m_skip; ++i) {
    m_inner->stepFrame(action, m_frameResult);
    ++played;
    out.reward += m_frameResult.reward;
    out.rewardTerms += m_frameResult.rewardTerms;
    out.success = out.success || m_frameResult.success;
    out.terminated = out.terminated || m_frameResult.terminated;
    out.truncated = out.truncated || m_frameResult.truncated;
    if (out.terminated || out.truncated) break;
    // Keep the second-to-last frame for the max-pool.
    if (i == m_skip - 2) std::memcpy(m_previous.data(), m_inner->frame(), m_previous.size());
  }
  // Max of the last two frames when both were played in this step, else the last one.
  const bool pool = m_skip >= 2 && played == m_skip;
  if (pool)
    maxPoolFrames(m_previous.data(), m_inner->frame(), m_pooled.data(), m_pooled.size());
  else
    std::memcpy(m_pooled.data(), m_inner->frame(), m_pooled.size());
}

std::string MaxAndSkipEnv::snapshot() const {
  BinaryWriter out;
  out.writeBlob(std::string_view(reinterpret_cast<const char*>(m_pooled.data()), m_pooled.size()));
  out.writeBlob(m_inner->snapshot());
  return out.bytes();
}

void MaxAndSkipEnv::restore(const std::string& snapshot) {
  BinaryReader in(snapshot, "frame skip snapshot");
  const std::string pooled = in.readString();
  if (pooled.size() != m_pooled.size()) in.corrupt("pooled frame size");
  const std::string inner = in.readString();
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_inner->restore(inner);
  std::memcpy(m_pooled.data(), pooled.data(), m_pooled.size());
}

}  // namespace dojo::core
