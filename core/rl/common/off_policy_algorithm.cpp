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
#include <string>
#include <utility>

#include "core/env/rng_state_io.h"
#include "core/rl/common/learner_state.h"

namespace dojo::rl {
namespace {
// 1: counters and buffer; 2 added the report being averaged; 3: the "off_policy/3" header and the
// report as a StatReport.
constexpr std::uint32_t kStateVersion = 3;
}  // namespace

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
  m_phase.assign(m_report.size(), 0.0);
  train(steps, progress, m_phase);
  if (m_settings.logInterval <= 1 && m_report.ticks() == 0) return m_report.label(m_phase);

  // Every log_interval phases report their means (counters: the last value) and start over.
  m_report.addAll(m_phase);
  m_report.tick();
  if (m_report.ticks() < m_settings.logInterval) return {};
  return m_report.take();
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
  // Header and shapes, counters, the report in progress, random stream, pending step, replay
  // contents, then the model.
  writeStateHeader(out, "off_policy", kStateVersion);
  out.write<std::int64_t>(m_observationSize);
  out.write<std::int64_t>(m_actionSize);
  out.write<std::int64_t>(m_numTimesteps);
  out.write<std::int64_t>(m_numUpdates);
  out.write<std::int64_t>(m_stepsSinceTrain);
  out.write<std::int64_t>(m_envStepsSinceTrain);
  out.write<std::int64_t>(m_dueGradientSteps);
  out.write<std::uint8_t>(m_updateDue ? 1 : 0);
  m_report.save(out);
  core::writeRngState(out, m_rng);
  out.write<std::uint8_t>(m_hasPendingStep ? 1 : 0);
  out.writeMatrix(m_lastObservations);
  out.writeMatrix(m_lastActions);
  m_buffer->save(out);
  saveModel(out);
}

void OffPolicyAlgorithm::load(core::BinaryReader& in) {
  // Versions 1 and 2 wrote the bare tag "off_policy" and then their version number.
  std::uint32_t version = readStateHeader(in, "off_policy", {0, kStateVersion});
  if (version == 0) {
    version = in.read<std::uint32_t>();
    if (version != 1 && version != 2)
      in.corrupt("off_policy state version " + std::to_string(version) +
                 " is not supported (this build reads 1, 2, 3)");
  }
  if (in.read<std::int64_t>() != m_observationSize || in.read<std::int64_t>() != m_actionSize)
    in.corrupt("observation or action size differs from this learner");
  const auto numTimesteps = in.read<std::int64_t>();
  const auto numUpdates = in.read<std::int64_t>();
  const auto stepsSinceTrain = in.read<std::int64_t>();
  const auto envStepsSinceTrain = in.read<std::int64_t>();
  const auto dueGradientSteps = in.read<std::int64_t>();
  const auto updateDue = in.read<std::uint8_t>();
  StatReport report = m_report;
  report.reset();
  if (version == 2) {
    // Version 2: the phases so far and one sum per statistic (each sum had one sample per phase).
    const auto phases = in.read<std::int64_t>();
    const auto count = in.read<std::int64_t>();
    if (phases < 0 || count < 0 || count > 1024) in.corrupt("off-policy report state");
    std::vector<double> sums(static_cast<std::size_t>(count));
    for (double& sum : sums) sum = in.read<double>();
    if (phases > 0 && sums.size() != report.size()) in.corrupt("off-policy report state");
    for (long long k = 0; k < phases; ++k) report.tick();
    if (phases > 0) report.addSums(sums, phases);
  } else if (version == 3) {
    report.load(in);
  }
  if (numTimesteps < 0 || numUpdates < 0 || stepsSinceTrain < 0 || envStepsSinceTrain < 0 || dueGradientSteps < 0 ||
      dueGradientSteps > (1 << 30) || updateDue > 1)
    in.corrupt("off-policy counters");
  // Every version wrote the random state in rng_state_io's layout.
  core::Rng rng;
  core::readRngState(in, rng);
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
  m_report = std::move(report);
  m_rng = rng;
  m_hasPendingStep = hasPendingStep;
  m_lastObservations = std::move(lastObservations);
  m_lastActions = std::move(lastActions);
}

}  // namespace dojo::rl
