// Branching Dueling Q-Network: A. Tavakoli, F. Pardo and P. Kormushev, "Action Branching
// Architectures for Deep Reinforcement Learning", AAAI 2018; with the settings of the gripper seed's
// bdq_sb fork (spec §4). The loop (random steps until learning_starts, train_freq, log_interval) is
// the off-policy base's.
//  1. Acting: per-branch ε-greedy; each branch of each agent flips its own coin and takes a uniform
//     sub-action with probability ε, else its argmax. ε falls linearly as DQN's.
//  2. One gradient step: the target and loss of bdq_update.h (mean-over-branches Double-Q target,
//     per-branch TD loss weighted by importance weights), the branching network's backward with the
//     trunk's gradient scaled by 1/(N + 1), one global gradient-norm clip, one Adam step per part.
//  3. Prioritized replay: the priority of a transition is the mean over branches of |δ_d|; β goes
//     linearly from prioritized_replay_beta0 to 1 over prioritized_replay_beta_steps (or the run).
//     Off (the default), replay is uniform, which is what bdq_sb's prioritized_replay_eps = 1e8 amounts to.
//  4. The target network is a hard copy every target_update_interval env steps (summed over agents).
#include "core/rl/bdq/bdq_algorithm.h"

#include <algorithm>

#include "core/base/input_error.h"
#include "core/rl/bdq/bdq_update.h"
#include "core/rl/common/algorithm_entry_helpers.h"
#include "core/rl/common/learner_state.h"
#include "core/rl/common/schedules.h"

namespace dojo::rl {
namespace {

// The branches of the action space: one per MultiDiscrete element, or one for Discrete.
std::vector<int> branchSizesOf(const core::Space& action) {
  if (action.kind == core::Space::Kind::Box)
    throw core::InputError({.key = "trainer.discretize_pads"},
                           "BDQ needs discrete actions; discretize the Box " + action.describe() +
                               " with trainer.discretize_pads (2 to 33) and discretize_mode branches");
  return action.nvec;
}

BranchingQSpec networkSpec(const BdqConfig& config, const std::vector<int>& branchSizes) {
  BranchingQSpec spec;
  spec.sharedArch = config.sharedArch;
  spec.branchArch = config.branchArch;
  spec.valueArch = config.valueArch;
  spec.branchSizes = branchSizes;
  spec.activation = config.activationFn;
  spec.trunkGradientScale = 1.0f / static_cast<float>(branchSizes.size() + 1);
  return spec;
}

}  // namespace

BdqAlgorithm::BdqAlgorithm(const BdqConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OffPolicyAlgorithm(behaviour, config.loopSettings(), seed,
                         makeQReplayBuffer(config, behaviour, behaviour.actionSpace.flatSize())),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_branchSizes(branchSizesOf(behaviour.actionSpace)),
      m_workers(makeWorkers(config.features)),
      m_q(config.features, behaviour.observationSpace, networkSpec(config, m_branchSizes), rng()),
      m_exploration{config.explorationInitialEps, 0} {
  m_prioritized = dynamic_cast<PrioritizedReplayBuffer*>(&buffer());
  m_q.setWorkers(m_workers);
  m_actingQ = m_q;
  m_qTarget = m_q;
  nn::OptimizerOptions options;
  options.kind = nn::OptimizerOptions::Kind::Adam;
  options.learningRate = config.learningRate;
  for (nn::Network* part : m_q.parts()) m_optimizers.emplace_back(options, static_cast<int>(part->parameters().size()));
  m_statLoss = declareStat("train/loss");
  m_statQMean = declareStat("train/q_mean");
  m_statExplorationRate = declareStat("train/exploration_rate");
  m_statLearningRate = declareStat("train/learning_rate");
  m_statUpdates = declareStat("train/n_updates", StatReduction::Last);
}

void BdqAlgorithm::explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) {
  // 1. Greedy sub-actions for every branch, then one coin per agent and branch.
  const std::vector<Eigen::MatrixXf>& q = m_actingQ.forward(observations);
  for (Eigen::Index i = 0; i < observations.cols(); ++i)
    for (std::size_t d = 0; d < q.size(); ++d) {
      Eigen::Index choice = 0;
      if (rng().uniform() < m_exploration.explorationRate)
        choice = static_cast<Eigen::Index>(rng().integer(static_cast<std::uint64_t>(m_branchSizes[d])));
      else
        q[d].col(i).maxCoeff(&choice);
      bufferActions(static_cast<Eigen::Index>(d), i) = static_cast<float>(choice);
    }
}

void BdqAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  const std::vector<Eigen::MatrixXf>& q = m_actingQ.forward(observations);
  actions.resize(static_cast<Eigen::Index>(q.size()), observations.cols());
  for (Eigen::Index i = 0; i < observations.cols(); ++i)
    for (std::size_t d = 0; d < q.size(); ++d) {
      Eigen::Index best = 0;
      q[d].col(i).maxCoeff(&best);
      actions(static_cast<Eigen::Index>(d), i) = static_cast<float>(best);
    }
}

bool BdqAlgorithm::estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  // The value the target uses: the mean over branches of each branch's best Q.
  const std::vector<Eigen::MatrixXf>& q = m_actingQ.forward(observations);
  values.setZero(observations.cols());
  for (const auto& branch : q) values += branch.colwise().maxCoeff().transpose();
  values /= static_cast<float>(q.size());
  return true;
}

void BdqAlgorithm::onStep(const TrainingProgress& progress) {
  // ε follows the run's progress; 4. the hard target copy follows the env-step count.
  if (m_exploration.advance(m_config, progress, behaviour().numAgents)) m_qTarget.copyFrom(m_q);
}

void BdqAlgorithm::train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) {
  const int batch = loopSettings().batchSize;
  for (auto& optimizer : m_optimizers) optimizer.setLearningRate(m_config.learningRate);
  if (m_prioritized)
    m_prioritized->setBeta(stepsOrFractionRamp(m_config.prioritizedReplayBeta0, 1.0,
                                               m_config.prioritizedReplayBetaSteps, 1.0, progress.steps,
                                               progress.remaining()));

  double lossSum = 0.0, qSum = 0.0;
  for (int step = 0; step < gradientSteps; ++step) {
    buffer().sample(batch, rng(), m_batch);

    // 2. Targets from s′ (inference mode): the online network picks, the target network scores.
    if (m_config.doubleQ) m_nextQOnline = m_q.forward(m_batch.nextObservations, false);
    m_nextQTarget = m_qTarget.forward(m_batch.nextObservations, false);
    bdqTargets(m_batch.rewards, m_batch.terminated, m_nextQTarget, m_config.doubleQ ? &m_nextQOnline : nullptr,
               static_cast<float>(m_config.gamma), m_targets);

    // The loss of Q_d(s, a_d) over branches, importance-weighted under prioritized replay.
    const std::vector<Eigen::MatrixXf>& q = m_q.forward(m_batch.observations, true);
    const float loss = bdqLoss(q, m_batch.actions, m_targets, m_prioritized ? &m_batch.weights : nullptr, m_config.loss,
                               m_gradQ, m_tdErrors);
    double chosen = 0.0;
    for (std::size_t d = 0; d < q.size(); ++d)
      for (int i = 0; i < batch; ++i)
        chosen += q[d](static_cast<Eigen::Index>(m_batch.actions(static_cast<Eigen::Index>(d), i)), i);
    qSum += chosen / static_cast<double>(static_cast<std::size_t>(batch) * q.size());

    // Backward (trunk ×1/(N + 1)), one clip over all parts, one Adam step per part.
    m_q.zeroGradients();
    m_q.backward(m_gradQ);
    if (m_config.maxGradNorm > 0.0) m_q.clipGradientNorm(static_cast<float>(m_config.maxGradNorm));
    const auto parts = m_q.parts();
    for (std::size_t k = 0; k < parts.size(); ++k) m_optimizers[k].step(parts[k]->parameters(), parts[k]->gradients());

    // 3. New priorities.
    if (m_prioritized) m_prioritized->updatePriorities(m_batch.indices, m_tdErrors);
    lossSum += loss;
  }
  addUpdates(gradientSteps);
  if (gradientSteps > 0) m_actingQ.copyFrom(m_q);

  const double n = std::max(1, gradientSteps);
  phase[m_statLoss] = lossSum / n;
  phase[m_statQMean] = qSum / n;
  phase[m_statExplorationRate] = m_exploration.explorationRate;
  phase[m_statLearningRate] = m_config.learningRate;
  phase[m_statUpdates] = static_cast<double>(numUpdates());
}

void BdqAlgorithm::setParams(const ParamSet& params) {
  core::applyLiveEdits(m_config, params);
  applyLoopEdits(params);
  m_params = core::paramSetOf(m_config);
}

UpdateStats BdqAlgorithm::scheduleValues() const {
  return {{"train/exploration_rate", m_exploration.explorationRate}, {"train/learning_rate", m_config.learningRate}};
}

void BdqAlgorithm::saveModel(core::BinaryWriter& out) const {
  writeStateHeader(out, "bdq", 1);
  m_q.save(out);
  m_qTarget.save(out);
  for (const auto& optimizer : m_optimizers) optimizer.save(out);
  m_exploration.save(out);
}

void BdqAlgorithm::loadModel(core::BinaryReader& in) {
  readStateHeader(in, "bdq", {1});
  m_q.load(in);
  m_qTarget.load(in);
  for (auto& optimizer : m_optimizers) optimizer.load(in);
  m_exploration.load(in, "BDQ");
  m_actingQ.copyFrom(m_q);
}

void registerBdq(AlgorithmRegistry& registry) {
  registry.add({
      .id = "bdq",
      .displayName = "BDQ",
      .description = "Branching Dueling Q-Network: a shared trunk, one advantage head per action dimension and a "
                     "state value, a mean-over-branches Double-Q target and per-branch ε-greedy exploration, for "
                     "MultiDiscrete actions or a Box cut into pads by trainer.discretize_pads (Tavakoli et al. 2018).",
      .paramSpecs = [] { return core::paramSpecsOf<BdqConfig>(); },
      .supports =
          [](const core::Space& observation, const core::Space& action) {
            return observation.kind == core::Space::Kind::Box && action.kind != core::Space::Kind::Box;
          },
      .create = createFromConfig<BdqAlgorithm, BdqConfig>(),
  });
}

}  // namespace dojo::rl
