// The rollout phase shared by on-policy learners, following SB3's OnPolicyAlgorithm.collect_rollouts:
//  1. act(): one batched policy pass over all agents samples a_t, log π(a_t|s_t) and V(s_t); the
//     buffer stores s_t, the unclipped a_t and whether s_t began an episode; the env gets a_t
//     clipped to the Box bounds.
//  2. observe(): where an episode was truncated (time limit) but not terminated, the reward
//     becomes r_t + γ·V(s_final), since the return would have continued past the cut.
//  3. The step's done flags become the next step's episode starts.
//  4. After nSteps steps, V(s_{T}) of the current observations and the last done flags close the
//     GAE recursion; the derived class then trains on the buffer and the buffer is emptied.
#include "core/rl/common/on_policy_algorithm.h"

#include <stdexcept>
#include <string>

#include "core/env/rng_state_io.h"
#include "core/rl/common/learner_state.h"

namespace dojo::rl {

namespace {
// 1: a bare version number first; 2: the "on_policy/2" header and the checked random state.
constexpr std::uint32_t kStateVersion = 2;
}  // namespace

OnPolicyAlgorithm::OnPolicyAlgorithm(const BehaviourInfo& behaviour, const RolloutSettings& settings,
                                     std::uint64_t seed)
    : m_behaviour(behaviour),
      m_settings(settings),
      m_observationSize(behaviour.observationSpace.flatSize()),
      m_actionSize(behaviour.actionSpace.flatSize()),
      m_nAgents(behaviour.numAgents),
      m_clipToBox(behaviour.actionSpace.kind == core::Space::Kind::Box),
      m_rng(seed),
      m_buffer(settings.nSteps, behaviour.numAgents, m_observationSize, m_actionSize) {
  if (behaviour.observationSpace.kind != core::Space::Kind::Box)
    throw std::invalid_argument("on-policy learners need a Box observation space");
  if (m_clipToBox) {
    m_actionLow = behaviour.actionSpace.low;
    m_actionHigh = behaviour.actionSpace.high;
  }
  m_lastEpisodeStarts.setOnes(m_nAgents);
  m_stepActions.setZero(m_actionSize, m_nAgents);
  m_bootstrapObservations.setZero(m_observationSize, m_nAgents);
  m_stepValues.setZero(m_nAgents);
  m_stepLogProbs.setZero(m_nAgents);
  m_stepRewards.setZero(m_nAgents);
  m_bootstrapValues.setZero(m_nAgents);
  m_lastValues.setZero(m_nAgents);
}

void OnPolicyAlgorithm::clipActions(const Eigen::MatrixXf& sampled, Eigen::MatrixXf& actions) const {
  if (actions.rows() != sampled.rows() || actions.cols() != sampled.cols())
    actions.resize(sampled.rows(), sampled.cols());
  if (!m_clipToBox) {
    actions = sampled;
    return;
  }
  for (Eigen::Index j = 0; j < sampled.cols(); ++j)
    actions.col(j) = sampled.col(j).cwiseMax(m_actionLow).cwiseMin(m_actionHigh);
}

void OnPolicyAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  if (observations.rows() != m_observationSize || observations.cols() != m_nAgents)
    throw std::invalid_argument("act(): observations must be " + std::to_string(m_observationSize) + " x " +
                                std::to_string(m_nAgents));
  if (m_buffer.full()) throw std::logic_error("act(): the rollout is complete; call update() first");
  // Sample from the current policy for all agents at once.
  policySample(observations, m_rng, m_stepActions, m_stepValues, m_stepLogProbs);
  // Remember the step; its rewards arrive in observe().
  m_buffer.stepObservations() = observations;
  m_buffer.stepActions() = m_stepActions;
  m_buffer.stepValues() = m_stepValues;
  m_buffer.stepLogProbs() = m_stepLogProbs;
  m_buffer.stepEpisodeStarts() = m_lastEpisodeStarts;
  m_pendingStep = true;
  clipActions(m_stepActions, actions);
}

void OnPolicyAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  if (observations.rows() != m_observationSize)
    throw std::invalid_argument("predict(): observations must have " + std::to_string(m_observationSize) + " rows");
  policyMode(observations, m_modeActions);
  clipActions(m_modeActions, actions);
}

void OnPolicyAlgorithm::observe(const AgentBatch& batch, const TrainingProgress&) {
  if (!m_pendingStep) throw std::logic_error("observe() without a preceding act()");
  if (batch.rewards.size() != m_nAgents || static_cast<int>(batch.terminated.size()) != m_nAgents ||
      static_cast<int>(batch.truncated.size()) != m_nAgents)
    throw std::invalid_argument("observe(): batch does not have one entry per agent");
  m_stepRewards = batch.rewards;

  // Truncated, not terminated: bootstrap from the final observation. One batched critic pass
  // (other columns hold the current observations and are ignored).
  bool anyTruncated = false;
  for (int i = 0; i < m_nAgents; ++i) anyTruncated |= batch.truncated[i] && !batch.terminated[i];
  if (anyTruncated) {
    for (int i = 0; i < m_nAgents; ++i)
      m_bootstrapObservations.col(i) =
          batch.truncated[i] && !batch.terminated[i] ? batch.finalObservations.col(i) : batch.observations.col(i);
    policyValues(m_bootstrapObservations, m_bootstrapValues);
    for (int i = 0; i < m_nAgents; ++i)
      if (batch.truncated[i] && !batch.terminated[i]) m_stepRewards(i) += m_settings.gamma * m_bootstrapValues(i);
  }

  // Store the step; its done flags mark the next observation as an episode start.
  m_buffer.stepRewards() = m_stepRewards;
  m_buffer.commit();
  for (int i = 0; i < m_nAgents; ++i)
    m_lastEpisodeStarts(i) = (batch.terminated[i] || batch.truncated[i]) ? 1.0f : 0.0f;
  m_pendingStep = false;
  m_numTimesteps += m_nAgents;

  // Rollout complete: close the recursion with V of the observations after the last step.
  if (m_buffer.full()) {
    policyValues(batch.observations, m_lastValues);
    m_buffer.computeReturnsAndAdvantages(m_lastValues, m_lastEpisodeStarts, m_settings.gamma, m_settings.gaeLambda);
  }
}

UpdateStats OnPolicyAlgorithm::update(const TrainingProgress& progress) {
  if (!m_buffer.full()) throw std::logic_error("update() before the rollout is complete");
  m_stats.assign(m_report.size(), 0.0);
  train(progress, m_stats);
  m_buffer.reset();
  return m_report.label(m_stats);
}

void OnPolicyAlgorithm::save(core::BinaryWriter& out) const {
  // Shape first so load() can refuse a checkpoint of another configuration.
  writeStateHeader(out, "on_policy", kStateVersion);
  out.write<std::int32_t>(m_observationSize);
  out.write<std::int32_t>(m_actionSize);
  out.write<std::int32_t>(m_nAgents);
  core::writeRngState(out, m_rng);
  // Rollout in progress.
  m_buffer.save(out);
  out.writeMatrix(m_lastEpisodeStarts);
  out.write<std::uint8_t>(m_pendingStep ? 1 : 0);
  out.write<std::int64_t>(m_numTimesteps);
  saveLearner(out);
}

void OnPolicyAlgorithm::load(core::BinaryReader& in) {
  // Version 1 opened with the number 1 (a header's first word is its tag length, never 1).
  const bool legacy = in.peek<std::uint32_t>() == 1;
  if (legacy)
    in.read<std::uint32_t>();
  else
    readStateHeader(in, "on_policy", {kStateVersion});
  const auto observationSize = in.read<std::int32_t>();
  const auto actionSize = in.read<std::int32_t>();
  const auto nAgents = in.read<std::int32_t>();
  if (observationSize != m_observationSize || actionSize != m_actionSize || nAgents != m_nAgents)
    in.corrupt("checkpoint was made for other observation/action sizes or agent count");
  // Every version wrote the random state in rng_state_io's layout.
  core::Rng rng;
  core::readRngState(in, rng);
  m_buffer.load(in);
  Eigen::VectorXf lastEpisodeStarts = in.readMatrix<Eigen::VectorXf>(m_nAgents, 1);
  const bool pendingStep = in.read<std::uint8_t>() != 0;
  const auto numTimesteps = in.read<std::int64_t>();
  if (numTimesteps < 0) in.corrupt("negative step count");
  loadLearner(in);
  m_rng = rng;
  m_lastEpisodeStarts = lastEpisodeStarts;
  m_pendingStep = pendingStep;
  m_numTimesteps = numTimesteps;
}

}  // namespace dojo::rl
