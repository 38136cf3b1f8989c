#pragma once
// Deep Q-Network for Discrete action spaces, with optional Double-DQN targets and prioritized replay.

#include <cstdint>
#include <vector>

#include "core/nn/network.h"
#include "core/nn/optimizer.h"
#include "core/params/param_binding.h"
#include "core/rl/common/feature_extractor.h"
#include "core/rl/common/off_policy_algorithm.h"
#include "core/rl/common/prioritized_replay_buffer.h"
#include "core/rl/common/q_learning_settings.h"
#include "core/rl/dqn/dqn_q_function.h"

namespace dojo::rl {

/// The regression loss of DQN on Q(s, a) − y.
enum class DqnLoss {
  Huber,  ///< smooth L1 with threshold 1 (SB3's and Mnih et al.'s error clipping)
  L1,     ///< |Q − y| (the gym study's DQN in Belton's seed, Appendix B)
  Mse     ///< (Q − y)²
};

/// DQN hyperparameters, with Stable-Baselines3's key names and defaults (plus Double DQN,
/// prioritized replay, the optimizer and hidden-layer normalization). The keys every Q-learner
/// shares are QLearningSettings'.
struct DqnConfig : QLearningSettings {
  /// SB3's DQN defaults: 32 transitions per gradient step, an update phase every 4 vector steps, a
  /// target copy every 10,000 env steps, final ε 0.05.
  DqnConfig() : QLearningSettings({.batchSize = 32, .trainFreq = 4}, 10000, 0.05) {}

  /// Target update coefficient: 1 copies the network, < 1 is Polyak averaging (tau, in (0, 1]).
  double tau = 1.0;
  /// Loss on the TD error, mean over the batch (loss).
  DqnLoss loss = DqnLoss::Huber;
  /// Hidden layer widths of the Q-network (net_arch).
  std::vector<int> netArch = {64, 64};
  /// Hidden activation (activation_fn).
  nn::Activation activationFn = nn::Activation::Relu;
  /// Normalization after each hidden linear layer (normalization).
  nn::Normalization normalization = nn::Normalization::None;
  /// Dueling streams Q = V + A − mean A, each of net_arch, over the extractor's features (dueling).
  bool dueling = false;
  /// Optimizer (optimizer).
  nn::OptimizerOptions::Kind optimizer = nn::OptimizerOptions::Kind::Adam;
  /// L2 penalty (adam, sgd) or decoupled weight decay (adamw) (weight_decay, ≥ 0).
  double weightDecay = 0.0;
  /// The feature extractor under the Q head (extractor, conv, features_dim, extra_channels, learner_threads).
  ExtractorSettings features;

  /// The loop settings the base class uses.
  const OffPolicySettings& loopSettings() const { return *this; }

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    describeLearningRate(b);
    describeReplay(b);
    b.field(tau, {.key = "tau",
                  .label = "Target τ",
                  .help = "Target update coefficient: 1 copies the network, less than 1 averages (Polyak).",
                  .min = 1e-6,
                  .max = 1.0,
                  .group = "Targets",
                  .when = ApplyWhen::Live});
    describeGamma(b);
    describeSchedule(b);
    describeTargetInterval(b);
    describeExploration(b);
    describeGradientClip(b);
    b.enumField(loss,
                {.key = "loss",
                 .label = "Loss",
                 .help = "Loss on Q(s, a) − y, mean over the batch: huber (smooth L1, threshold 1), l1 |Q − y| or "
                         "mse (Q − y)².",
                 .group = "Optimizer",
                 .when = ApplyWhen::Live},
                {{"huber", DqnLoss::Huber}, {"l1", DqnLoss::L1}, {"mse", DqnLoss::Mse}});
    b.field(netArch, {.key = "net_arch",
                      .label = "Hidden layers",
                      .help = "Hidden layer widths of the Q-network.",
                      .min = 1,
                      .max = 4096,
                      .group = "Network"});
    b.enumField(activationFn,
                {.key = "activation_fn", .label = "Activation", .help = "Hidden-layer activation.", .group = "Network"},
                nn::activationChoices());
    b.enumField(normalization,
                {.key = "normalization",
                 .label = "Normalization",
                 .help = "Normalization after each hidden linear layer.",
                 .group = "Network"},
                nn::normalizationChoices());
    describeDoubleQ(b);
    b.field(dueling, {.key = "dueling",
                      .label = "Dueling",
                      .help = "Separate value and advantage streams (each of net_arch) combined as Q = V + A − mean A, "
                              "as stable-baselines' dueling DQN.",
                      .group = "Network"});
    b.enumField(optimizer,
                {.key = "optimizer", .label = "Optimizer", .help = "Gradient optimizer.", .group = "Optimizer"},
                {{"adam", nn::OptimizerOptions::Kind::Adam},
                 {"adamw", nn::OptimizerOptions::Kind::AdamW},
                 {"sgd", nn::OptimizerOptions::Kind::Sgd}});
    b.field(weightDecay, {.key = "weight_decay",
                          .label = "Weight decay",
                          .help = "L2 penalty (adam, sgd) or decoupled weight decay (adamw).",
                          .min = 0.0,
                          .max = 1.0,
                          .group = "Optimizer"});
    describePrioritizedReplay(b);
    features.describeExtractor(b);
  }
};

/// DQN (Mnih et al. 2015) with ε-greedy exploration on a linear schedule, a Huber (or L1, MSE) loss, gradient
/// clipping and a target network synced every target_update_interval env steps. Needs a
/// Discrete action space.
class DqnAlgorithm final : public OffPolicyAlgorithm {
 public:
  /// Builds the Q-network, its target and the optimizer; `seed` drives everything random.
  DqnAlgorithm(const DqnConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  /// argmax_a Q(s, a); uses no randomness.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  PolicyExport exportPolicy() const override;
  UpdateStats scheduleValues() const override;
  /// max_a Q(s, a) of the acting Q-network per column.
  bool estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) override;

  /// The current ε.
  double explorationRate() const { return m_exploration.explorationRate; }
  /// The online Q-network (plain form; empty when dueling), for tests and export.
  const nn::Network& qNetwork() const { return m_q.plain(); }
  /// The online Q-function, plain or dueling.
  DqnQFunction& qFunction() { return m_q; }

 protected:
  void explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) override;
  void onStep(const TrainingProgress& progress) override;
  void train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) override;
  void saveModel(core::BinaryWriter& out) const override;
  void loadModel(core::BinaryReader& in) override;

 private:
  void syncTarget();
  /// The configured loss of m_chosenQ against m_targets; writes its gradient into m_gradChosen.
  float tdLoss();

  DqnConfig m_config;
  ParamSet m_params;
  int m_actionCount;
  PrioritizedReplayBuffer* m_prioritized = nullptr;  // the buffer, when prioritized

  nn::SharedWorkerPool m_workers;  // learner_threads > 1: the pool the networks split their batch over
  DqnQFunction m_q;                // s → Q, its CNN trunk first when the extractor has one
  DqnQFunction m_actingQ;          // copy of m_q for act() and predict(), synced after each phase
  DqnQFunction m_qTarget;
  std::vector<nn::Optimizer> m_optimizers;  // one per part of m_q (one when plain)
  QExplorationState m_exploration;          // ε and the target clock
  // Statistics of a phase (means over its gradient steps).
  int m_statLoss, m_statQMean, m_statExplorationRate, m_statLearningRate, m_statUpdates;

  // Per-update buffers, sized by batch size.
  ReplayBatch m_batch;
  Eigen::MatrixXf m_nextQOnline;
  Eigen::MatrixXf m_targets;     // y (1 × batch)
  Eigen::MatrixXf m_chosenQ;     // Q(s, a) (1 × batch)
  Eigen::MatrixXf m_gradChosen;  // ∂L/∂Q(s, a) (1 × batch)
  Eigen::MatrixXf m_gradQ;       // ∂L/∂Q (actions × batch)
  Eigen::VectorXf m_tdErrors;
};

/// Registers "dqn".
void registerDqn(AlgorithmRegistry& registry);

}  // namespace dojo::rl
