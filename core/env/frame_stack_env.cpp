#include "core/env/frame_stack_env.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/base/binary_io.h"

namespace dojo::core {

FrameStackEnv::FrameStackEnv(std::unique_ptr<Env> inner, int k) : EnvWrapper(std::move(inner)), m_k(k) {
  if (k < 1) throw InputError({.key = "frame_stack"}, "must be at least 1, got " + std::to_string(k));
  const Space& single = m_inner->observationSpace();
  if (single.kind != Space::Kind::Box) throw InputError({.key = "frame_stack"}, "needs Box observations");
  // k copies of the bounds; the first axis grows k times.
  m_frameSize = single.flatSize();
  Eigen::VectorXf low(m_frameSize * k), high(m_frameSize * k);
  for (int i = 0; i < k; ++i) {
    low.segment(i * m_frameSize, m_frameSize) = single.low;
    high.segment(i * m_frameSize, m_frameSize) = single.high;
  }
  std::vector<int> shape = single.shape.empty() ? std::vector<int>{static_cast<int>(m_frameSize)} : single.shape;
  shape[0] *= k;
  m_observationSpace = Space::box(low, high, shape);
  m_stack = Eigen::VectorXf::Zero(m_frameSize * k);
}

void FrameStackEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  passWeights();
  m_inner->reset(seed, m_newest);
  // Every slot starts as the first observation.
  for (int i = 0; i < m_k; ++i) m_stack.segment(i * m_frameSize, m_frameSize) = m_newest;
  observation = m_stack;
}

void FrameStackEnv::step(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  m_inner->step(action, m_innerResult);
  // Shift the older observations one slot towards the front, the new one goes last.
  const Eigen::Index older = m_frameSize * (m_k - 1);
  if (older > 0) {
    float* data = m_stack.data();
    std::copy(data + m_frameSize, data + m_frameSize + older, data);
  }
  m_stack.tail(m_frameSize) = m_innerResult.observation;
  // Everything else as the wrapped env reported it (same sizes every step: no allocation).
  out.observation = m_stack;
  out.reward = m_innerResult.reward;
  out.terminated = m_innerResult.terminated;
  out.truncated = m_innerResult.truncated;
  out.rewardTerms = m_innerResult.rewardTerms;
  out.success = m_innerResult.success;
}

std::string FrameStackEnv::snapshot() const {
  BinaryWriter out;
  out.write<std::uint32_t>(static_cast<std::uint32_t>(m_stack.size()));
  out.writeBlob(std::string_view(reinterpret_cast<const char*>(m_stack.data()),
                                 static_cast<std::size_t>(m_stack.size()) * sizeof(float)));
  out.writeBlob(m_inner->snapshot());
  return out.bytes();
}

void FrameStackEnv::restore(const std::string& snapshot) {
  BinaryReader in(snapshot, "frame stack snapshot");
  if (in.read<std::uint32_t>() != static_cast<std::uint32_t>(m_stack.size())) in.corrupt("stack size");
  const std::string stack = in.readString();
  if (stack.size() != static_cast<std::size_t>(m_stack.size()) * sizeof(float)) in.corrupt("stack bytes");
  const std::string inner = in.readString();
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_inner->restore(inner);
  std::memcpy(m_stack.data(), stack.data(), stack.size());
}

}  // namespace dojo::core
