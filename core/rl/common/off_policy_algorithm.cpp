// The off-policy collection loop, following Stable-Baselines3's OffPolicyAlgorithm.
//  1. Before learning_starts env steps every action is uniform over the action space.
//  2. Each observe() stores one transition per agent; s′ is the final observation where the
//     episode ended, and only termination (never truncation) stops bootstrapping.
//  3. Every train_freq vector steps an update phase is due, once more than learning_starts env
//     steps have been taken; it runs gradient_steps gradient steps (−1: one per env step collected).
//  4. Box actions are stored in [−1, 1] and rescaled to the bounds for the env, as SB3 does for
//     squashed policies; discrete actions are stored as indices.
#include "core/rl/common/off_policy_algorithm.h"

#include <cmath>

namespace dojo::rl {
namespace {
constexpr std::uint32_t kStateVersion = 2;  // 2 added the report being averaged
}

const std::vector<std::pair<std::string, nn::Activation>>& activationChoices() {
  static const std::vector<std::pair<std::string, nn::Activation>> choices = {
      {"relu", nn::Activation::Relu}, {"tanh", nn::Activation::Tanh}, {"sigmoid", nn::Activation::Sigmoid}};
  return choices;
}

OffPolicyAlgorithm::OffPolicyAlgorithm(const BehaviourInfo& behaviour, const OffPolicySettings& settings,
                                       std::uint64_t seed, std::unique_ptr<ReplayBuffer> buffer)
    : m_behaviour(behaviour),
      m_settings(settings),
      m_observationSize(behaviour.observationSpace.flatSize()),
      m_actionSize(behaviour.actionSpace.flatSize()),
      m_rng(seed),
      m_buffer(std::move(buffer)) {
  if (behaviour.actionSpace.kind != core::Space::Kind::Box) m_buffer->requireActionIndices(behaviour.actionSpace.nvec);
  m_lastObservations.setZero(m_observationSize, behaviour.numAgents);
  m_lastActions.setZero(m_actionSize, behaviour.numAgents);
}

void OffPolicyAlgorithm::setLoopSettings(const OffPolicySettings& settings) {
  m_settings.batchSize = settings.batchSize;
  m_settings.trainFreq = settings.trainFreq;
  m_settings.gradientSteps = settings.gradientSteps;
}

void OffPolicyAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  // Remember s, pick a in buffer form (random during warm-up), hand the env its rescaled form.
  m_lastObservations = observations;
  m_lastActions.resize(m_actionSize, observations.cols());
  if (m_numTimesteps < m_settings.learningStarts)
    randomBufferActions(m_lastActions);
  else
    explore(observations, m_lastActions);
  toEnvActions(m_lastActions, actions);
  m_hasPendingStep = true;
}

void OffPolicyAlgorithm::observe(const AgentBatch& batch, const TrainingProgress& progress) {
  if (!m_hasPendingStep) return;
  m_hasPendingStep = false;
  // One transition per agent; an ended episode's s′ is its final observation, and truncation
  // is stored as non-terminal so the target bootstraps from it.
  const Eigen::Index agents = m_lastObservations.cols();
  for (Eigen::Index i = 0; i < agents; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool terminated = k < batch.terminated.size() && batch.terminated[k] != 0;
    const bool truncated = k < batch.truncated.size() && batch.truncated[k] != 0;
    const bool ended = (terminated || truncated) && i < batch.finalObservations.cols();
    if (ended)
      m_buffer->add(m_lastObservations.col(i), m_lastActions.col(i), batch.rewards[i], batch.finalObservations.col(i),
                    terminated);
    else
      m_buffer->add(m_lastObservations.col(i), m_lastActions.col(i), batch.rewards[i], batch.observations.col(i),
                    terminated);
  }
  m_numTimesteps += agents;
  m_envStepsSinceTrain += agents;
  onStep(progress);
  // An update phase falls due every train_freq vector steps once learning has started.
  if (++m_stepsSinceTrain >= m_settings.trainFreq) {
    m_stepsSinceTrain = 0;
    if (m_numTimesteps > m_settings.learningStarts) {
      const long long steps = m_settings.gradientSteps >= 0 ? m_settings.gradientSteps : m_envStepsSinceTrain;
      m_dueGradientSteps = static_cast<int>(std::min<long long>(steps, 1 << 30));
      m_updateDue = m_dueGradientSteps > 0;
    }
    m_envStepsSinceTrain = 0;
  }
}

UpdateStats OffPolicyAlgorithm::update(const TrainingProgress& progress) {
  // An update asked for outside the schedule runs one phase of the configured size.
  int steps = m_dueGradientSteps;
  if (!m_updateDue) steps = m_settings.gradientSteps > 0 ? m_settings.gradientSteps : 1;
  m_updateDue = false;
  m_dueGradientSteps = 0;
  if (m_buffer->size() == 0) steps = 0;
  UpdateStats stats = train(steps, progress);
  if (m_settings.logInterval <= 1 && m_phasesSinceReport == 0) return stats;

  // Sum the phase's statistics; every log_interval phases report their means (counters: the last
  // value) and start over.
  if (m_phasesSinceReport == 0 || m_reportSums.size() != stats.size()) {
    m_reportSums.assign(stats.size(), 0.0);
    m_phasesSinceReport = 0;
  }
  for (std::size_t k = 0; k < stats.size(); ++k) m_reportSums[k] += stats[k].second;
  if (++m_phasesSinceReport < m_settings.logInterval) return {};
  const double phases = static_cast<double>(m_phasesSinceReport);
  for (std::size_t k = 0; k < stats.size(); ++k)
    if (stats[k].first != "train/n_updates") stats[k].second = m_reportSums[k] / phases;
  m_phasesSinceReport = 0;
  return stats;
}

void OffPolicyAlgorithm::randomBufferActions(Eigen::MatrixXf& bufferActions) {
  // Box: uniform in [−1, 1] (the buffer form of uniform in the bounds); discrete: uniform indices.
  const core::Space& space = m_behaviour.actionSpace;
  for (Eigen::Index i = 0; i < bufferActions.cols(); ++i) {
    for (Eigen::Index j = 0; j < bufferActions.rows(); ++j) {
      if (space.kind == core::Space::Kind::Box) {
        bufferActions(j, i) = static_cast<float>(m_rng.uniform(-1.0, 1.0));
      } else {
        const int n = space.nvec[static_cast<std::size_t>(j)];
        bufferActions(j, i) = static_cast<float>(m_rng.integer(static_cast<std::uint64_t>(n)));
      }
    }
  }
}

void OffPolicyAlgorithm::toEnvActions(const Eigen::MatrixXf& bufferActions, Eigen::MatrixXf& envActions) const {
  const core::Space& space = m_behaviour.actionSpace;
  if (space.kind != core::Space::Kind::Box) {
    envActions = bufferActions;
    return;
  }
  // low + (a + 1)/2 · (high − low), per element.
  envActions.resize(bufferActions.rows(), bufferActions.cols());
  for (Eigen::Index i = 0; i < bufferActions.cols(); ++i)
    envActions.col(i).array() =
        space.low.array() + 0.5f * (bufferActions.col(i).array() + 1.0f) * (space.high - space.low).array();
}

void OffPolicyAlgorithm::save(core::BinaryWriter& out) const {
  // Tag and shapes, counters, random stream, pending step, replay contents, then the model.
  out.writeString("off_policy");
  out.write<std::uint32_t>(kStateVersion);
  out.write<std::int64_t>(m_observationSize);
  out.write<std::int64_t>(m_actionSize);
  out.write<std::int64_t>(m_numTimesteps);
  out.write<std::int64_t>(m_numUpdates);
  out.write<std::int64_t>(m_stepsSinceTrain);
  out.write<std::int64_t>(m_envStepsSinceTrain);
  out.write<std::int64_t>(m_dueGradientSteps);
  out.write<std::uint8_t>(m_updateDue ? 1 : 0);
  out.write<std::int64_t>(m_phasesSinceReport);
  out.write<std::int64_t>(static_cast<std::int64_t>(m_reportSums.size()));
  for (double sum : m_reportSums) out.write<double>(sum);
  const core::Rng::State state = m_rng.state();
  for (std::uint64_t word : state.words) out.write<std::uint64_t>(word);
  out.write<double>(state.spareNormal);
  out.write<std::uint8_t>(state.hasSpareNormal ? 1 : 0);
  out.write<std::uint8_t>(m_hasPendingStep ? 1 : 0);
  out.writeMatrix(m_lastObservations);
  out.writeMatrix(m_lastActions);
  m_buffer->save(out);
  saveModel(out);
}

void OffPolicyAlgorithm::load(core::BinaryReader& in) {
  if (in.readString() != "off_policy") in.corrupt("not an off-policy learner state");
  const auto version = in.read<std::uint32_t>();
  if (version != 1 && version != kStateVersion) in.corrupt("off-policy state version");
  if (in.read<std::int64_t>() != m_observationSize || in.read<std::int64_t>() != m_actionSize)
    in.corrupt("observation or action size differs from this learner");
  const auto numTimesteps = in.read<std::int64_t>();
  const auto numUpdates = in.read<std::int64_t>();
  const auto stepsSinceTrain = in.read<std::int64_t>();
  const auto envStepsSinceTrain = in.read<std::int64_t>();
  const auto dueGradientSteps = in.read<std::int64_t>();
  const auto updateDue = in.read<std::uint8_t>();
  // Version 1 states had no averaged report in progress.
  long long phasesSinceReport = 0;
  std::vector<double> reportSums;
  if (version >= 2) {
    phasesSinceReport = in.read<std::int64_t>();
    const auto count = in.read<std::int64_t>();
    if (phasesSinceReport < 0 || count < 0 || count > 1024) in.corrupt("off-policy report state");
    reportSums.resize(static_cast<std::size_t>(count));
    for (double& sum : reportSums) sum = in.read<double>();
  }
  if (numTimesteps < 0 || numUpdates < 0 || stepsSinceTrain < 0 || envStepsSinceTrain < 0 || dueGradientSteps < 0 ||
      dueGradientSteps > (1 << 30) || updateDue > 1)
    in.corrupt("off-policy counters");
  core::Rng::State state;
  for (auto& word : state.words) word = in.read<std::uint64_t>();
  state.spareNormal = in.read<double>();
  state.hasSpareNormal = in.read<std::uint8_t>() != 0;
  const bool hasPendingStep = in.read<std::uint8_t>() != 0;
  auto lastObservations = in.readMatrix<Eigen::MatrixXf>(m_observationSize);
  auto lastActions = in.readMatrix<Eigen::MatrixXf>(m_actionSize, lastObservations.cols());
  m_buffer->load(in);
  loadModel(in);
  // Commit the loop state only after everything parsed.
  m_numTimesteps = numTimesteps;
  m_numUpdates = numUpdates;
  m_stepsSinceTrain = stepsSinceTrain;
  m_envStepsSinceTrain = envStepsSinceTrain;
  m_dueGradientSteps = static_cast<int>(dueGradientSteps);
  m_updateDue = updateDue == 1;
  m_phasesSinceReport = phasesSinceReport;
  m_reportSums = std::move(reportSums);
  m_rng.setState(state);
  m_hasPendingStep = hasPendingStep;
  m_lastObservations = std::move(lastObservations);
  m_lastActions = std::move(lastActions);
}

}  // namespace dojo::rl
