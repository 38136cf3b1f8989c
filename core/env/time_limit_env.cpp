#include "core/env/time_limit_env.h"

#include <stdexcept>

#include "core/base/binary_io.h"

namespace dojo::core {

TimeLimitEnv::TimeLimitEnv(std::unique_ptr<Env> inner, long long maxEpisodeSteps)
    : m_inner(std::move(inner)), m_maxEpisodeSteps(maxEpisodeSteps) {
  if (!m_inner) throw std::invalid_argument("TimeLimitEnv needs an env to wrap");
  if (maxEpisodeSteps < 1) throw InputError({.key = "max_episode_steps"}, "must be at least 1");
  // Start from the wrapped env's weights so rewardWeights() reports the scene's defaults.
  m_rewardWeights = m_inner->rewardWeights();
}

void TimeLimitEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  m_elapsedSteps = 0;
  m_inner->setRewardWeights(m_rewardWeights);
  m_inner->reset(seed, observation);
}

void TimeLimitEnv::step(const Eigen::VectorXf& action, StepResult& out) {
  // Weights set on the wrapper are what the scene must use (same size: no allocation).
  m_inner->setRewardWeights(m_rewardWeights);
  m_inner->step(action, out);
  // The step that reaches the limit truncates, as Gymnasium's TimeLimit: even when the MDP also
  // terminated on it (learners give termination precedence when bootstrapping).
  ++m_elapsedSteps;
  if (m_elapsedSteps >= m_maxEpisodeSteps) out.truncated = true;
}

void TimeLimitEnv::setParams(const ParamSet& params) {
  m_inner->setParams(params);
  if (params.has("max_episode_steps")) {
    const auto limit = static_cast<long long>(params.number("max_episode_steps"));
    if (limit > 0) m_maxEpisodeSteps = limit;
  }
}

std::string TimeLimitEnv::snapshot() const {
  BinaryWriter out;
  out.write<std::int64_t>(m_elapsedSteps);
  out.write<std::int64_t>(m_maxEpisodeSteps);
  out.writeBlob(m_inner->snapshot());
  return out.bytes();
}

void TimeLimitEnv::restore(const std::string& snapshot) {
  BinaryReader in(snapshot, "time limit snapshot");
  const auto elapsed = in.read<std::int64_t>();
  const auto limit = in.read<std::int64_t>();
  if (elapsed < 0 || limit < 1) in.corrupt("step counters");
  const std::string inner = in.readString();
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_inner->restore(inner);
  m_elapsedSteps = elapsed;
  m_maxEpisodeSteps = limit;
}

}  // namespace dojo::core
