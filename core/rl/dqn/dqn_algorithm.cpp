// Deep Q-Network: Mnih et al., "Human-level control through deep reinforcement learning", Nature
// 2015; Double DQN: van Hasselt, Guez & Silver, "Deep Reinforcement Learning with Double
// Q-learning", AAAI 2016; prioritized replay: Schaul et al., ICLR 2016. Follows Stable-Baselines3's DQN.
//  1. ε-greedy acting; ε falls linearly from exploration_initial_eps to exploration_final_eps over
//     the first exploration_fraction of the run (or the first exploration_steps env steps, when
//     set) and is re-evaluated after every vector step. Each
//     agent flips its own coin (SB3 flips one coin for the whole vector env).
//  2. Target y = r + γ(1 − terminated)·Q̄(s′, a*), a* from the target network (DQN) or the online
//     network (Double DQN); both next-state passes run in inference mode (BatchNorm running stats).
//  3. Huber (smooth-L1, δ = 1) loss on Q(s, a) − y, mean over the batch (`loss: l1` takes |Q − y|,
//     whose minimizer is the median of the targets rather than their mean; `loss: mse` (Q − y)²); with prioritized
//     replay each sample's loss is scaled by its importance weight and |y − Q(s, a)| becomes its priority, and β is
//     annealed linearly from prioritized_replay_beta0 to 1 over the run.
//  4. The gradient is clipped to max_grad_norm (global L2 norm) before the optimizer step.
//  5. The target network is updated every target_update_interval env steps (summed over agents),
//     by copying when tau = 1 and by Polyak averaging otherwise, as SB3's _on_step does.
//  6. Acting uses a copy of the Q-network refreshed after each update phase, so acting and
//     training keep their own batch-sized buffers.
//  7. A CNN extractor puts its trunk in front of the Q MLP in the same network, so clipping, the
//     target copy and checkpoints cover both.
//  8. dueling: true builds stable-baselines' dueling streams (dqn_q_function.h): Q = V + A − mean A,
//     value and advantage MLPs of net_arch over the extracted features; one optimizer per part and
//     one global gradient clip, so the update is the same as for the plain network.
#include "core/rl/dqn/dqn_algorithm.h"

#include <algorithm>
#include <cmath>

#include "core/nn/loss.h"
#include "core/rl/common/algorithm_entry_helpers.h"
#include "core/rl/common/learner_state.h"
#include "core/rl/common/schedules.h"
#include "core/rl/dqn/dqn_targets.h"

namespace dojo::rl {
namespace {

nn::OptimizerOptions optimizerOptions(const DqnConfig& config) {
  nn::OptimizerOptions options;
  options.kind = config.optimizer;
  options.learningRate = config.learningRate;
  options.weightDecay = config.weightDecay;
  return options;
}

}  // namespace

DqnAlgorithm::DqnAlgorithm(const DqnConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OffPolicyAlgorithm(behaviour, config.loopSettings(), seed, makeQReplayBuffer(config, behaviour, 1)),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_actionCount(behaviour.actionSpace.nvec.at(0)),
      m_workers(makeWorkers(config.features)),
      m_q(config, behaviour.observationSpace, m_actionCount, rng()),
      m_exploration{config.explorationInitialEps, 0} {
  m_prioritized = dynamic_cast<PrioritizedReplayBuffer*>(&buffer());
  m_q.setWorkers(m_workers);
  m_actingQ = m_q;
  m_qTarget = m_q;
  for (nn::Network* part : m_q.parts())
    m_optimizers.emplace_back(optimizerOptions(config), static_cast<int>(part->parameters().size()));
  // SB3's names; averaged over log_interval phases, the update count kept.
  m_statLoss = declareStat("train/loss");
  m_statQMean = declareStat("train/q_mean");
  m_statExplorationRate = declareStat("train/exploration_rate");
  m_statLearningRate = declareStat("train/learning_rate");
  m_statUpdates = declareStat("train/n_updates", StatReduction::Last);
}

void DqnAlgorithm::explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) {
  // Greedy values for every agent, then one coin per agent: a uniform action with probability ε.
  const Eigen::MatrixXf& q = m_actingQ.forward(observations);
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    if (rng().uniform() < m_exploration.explorationRate) {
      bufferActions(0, i) = static_cast<float>(rng().integer(static_cast<std::uint64_t>(m_actionCount)));
    } else {
      Eigen::Index best = 0;
      q.col(i).maxCoeff(&best);
      bufferActions(0, i) = static_cast<float>(best);
    }
  }
}

void DqnAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  const Eigen::MatrixXf& q = m_actingQ.forward(observations);
  actions.resize(1, observations.cols());
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    Eigen::Index best = 0;
    q.col(i).maxCoeff(&best);
    actions(0, i) = static_cast<float>(best);
  }
}

bool DqnAlgorithm::estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  // The greedy value: the best Q-value of the network predict() uses.
  values = m_actingQ.forward(observations).colwise().maxCoeff().transpose();
  return true;
}

void DqnAlgorithm::onStep(const TrainingProgress& progress) {
  // ε follows the run's progress; the target network follows the env-step count.
  if (m_exploration.advance(m_config, progress, behaviour().numAgents)) syncTarget();
}

void DqnAlgorithm::syncTarget() {
  if (m_config.tau >= 1.0)
    m_qTarget.copyFrom(m_q);
  else
    m_qTarget.polyakUpdate(m_q, static_cast<float>(m_config.tau));
}

void DqnAlgorithm::train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) {
  const int batch = loopSettings().batchSize;
  for (auto& optimizer : m_optimizers) optimizer.setLearningRate(m_config.learningRate);
  if (m_prioritized)
    m_prioritized->setBeta(linearInterpolation(m_config.prioritizedReplayBeta0, 1.0, 1.0, progress.remaining()));
  m_chosenQ.resize(1, batch);
  m_tdErrors.resize(batch);

  double lossSum = 0.0, qSum = 0.0;
  for (int step = 0; step < gradientSteps; ++step) {
    buffer().sample(batch, rng(), m_batch);

    // Targets from the next states, in inference mode.
    const Eigen::MatrixXf* nextOnline = nullptr;
    if (m_config.doubleQ) {
      m_nextQOnline = m_q.forward(m_batch.nextObservations, false);
      nextOnline = &m_nextQOnline;
    }
    dqnTargets(m_batch.rewards, m_batch.terminated, m_qTarget.forward(m_batch.nextObservations, false), nextOnline,
               static_cast<float>(m_config.gamma), m_targets);

    // Q(s, a) of the replayed actions, in training mode.
    const Eigen::MatrixXf& q = m_q.forward(m_batch.observations, true);
    for (int i = 0; i < batch; ++i) m_chosenQ(0, i) = q(static_cast<Eigen::Index>(m_batch.actions(0, i)), i);

    // The loss (importance-weighted under prioritized replay), scattered back to the taken actions.
    const float loss = tdLoss();
    m_gradQ.setZero(m_actionCount, batch);
    for (int i = 0; i < batch; ++i) m_gradQ(static_cast<Eigen::Index>(m_batch.actions(0, i)), i) = m_gradChosen(0, i);

    // Backward, clip, step.
    m_q.zeroGradients();
    m_q.backward(m_gradQ);
    if (m_config.maxGradNorm > 0.0) m_q.clipGradientNorm(static_cast<float>(m_config.maxGradNorm));
    const auto parts = m_q.parts();
    for (std::size_t k = 0; k < parts.size(); ++k) m_optimizers[k].step(parts[k]->parameters(), parts[k]->gradients());

    // New priorities from the TD errors of this batch.
    if (m_prioritized) {
      m_tdErrors = (m_targets - m_chosenQ).transpose();
      m_prioritized->updatePriorities(m_batch.indices, m_tdErrors);
    }
    lossSum += loss;
    qSum += m_chosenQ.mean();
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

float DqnAlgorithm::tdLoss() {
  // L1 is the smooth L1 with threshold 0 (PyTorch's convention, as nn::huberLoss implements it).
  const Eigen::VectorXf* weights = m_prioritized ? &m_batch.weights : nullptr;
  if (m_config.loss == DqnLoss::Mse)
    return weights ? nn::weightedMseLoss(m_chosenQ, m_targets, *weights, m_gradChosen)
                   : nn::mseLoss(m_chosenQ, m_targets, m_gradChosen);
  const float threshold = m_config.loss == DqnLoss::L1 ? 0.0f : 1.0f;
  return weights ? nn::weightedHuberLoss(m_chosenQ, m_targets, *weights, m_gradChosen, threshold)
                 : nn::huberLoss(m_chosenQ, m_targets, m_gradChosen, threshold);
}

void DqnAlgorithm::setParams(const ParamSet& params) {
  // The Live keys change, the loop's among them; the rule reads them from m_config when used.
  core::applyLiveEdits(m_config, params);
  applyLoopEdits(params);
  m_params = core::paramSetOf(m_config);
}

UpdateStats DqnAlgorithm::scheduleValues() const {
  return {{"train/exploration_rate", m_exploration.explorationRate}, {"train/learning_rate", m_config.learningRate}};
}

void DqnAlgorithm::saveModel(core::BinaryWriter& out) const {
  writeStateHeader(out, "dqn", 1);
  m_q.save(out);
  m_qTarget.save(out);
  for (const auto& optimizer : m_optimizers) optimizer.save(out);
  m_exploration.save(out);
}

void DqnAlgorithm::loadModel(core::BinaryReader& in) {
  readStateHeader(in, "dqn", {0, 1});  // 0: the bare tag of the same layout
  m_q.load(in);
  m_qTarget.load(in);
  for (auto& optimizer : m_optimizers) optimizer.load(in);
  m_exploration.load(in, "DQN");
  m_actingQ.copyFrom(m_q);
}

PolicyExport DqnAlgorithm::exportPolicy() const {
  // predict() is the greedy action of the acting copy of the Q-network; the dueling streams are not
  // one network, so they are not exported.
  if (m_actingQ.dueling()) return {};
  return {"argmax", &m_actingQ.plain()};
}

void registerDqn(AlgorithmRegistry& registry) {
  registry.add({
      .id = "dqn",
      .displayName = "DQN",
      .description =
          "Deep Q-Network with ε-greedy exploration, a target network, a Huber, L1 or MSE loss and optional Double-DQN "
          "targets and prioritized replay, for discrete actions (Mnih et al. 2015).",
      .paramSpecs = [] { return core::paramSpecsOf<DqnConfig>(); },
      .supports = boxObservationDiscreteAction,
      .create = createFromConfig<DqnAlgorithm, DqnConfig>(),
  });
}

}  // namespace dojo::rl
