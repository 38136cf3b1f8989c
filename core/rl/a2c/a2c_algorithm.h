#pragma once
// A2C as in the maze experiment: an online critic updated every step and a softmax actor updated
// once per episode with the stored TD errors as advantages. Discrete action spaces.

#include <cstdint>
#include <vector>

#include "core/base/rng.h"
#include "core/params/param_binding.h"
#include "core/rl/common/algorithm.h"
#include "core/rl/reinforce/softmax_policy.h"

namespace dojo::rl {

/// The critic's loss on the TD error δ.
enum class ValueLoss {
  L1,     ///< |δ| (the paper's equation 36)
  Huber,  ///< smooth L1 with threshold 1
  Mse     ///< ½ δ²
};

/// A2C hyperparameters; the defaults are the maze experiment's tuned 2-layer values.
struct A2cConfig {
  /// AdamW step size of actor and critic (learning_rate, > 0).
  double learningRate = 1e-3;
  /// AdamW decoupled weight decay (weight_decay, ≥ 0).
  double weightDecay = 0.01;
  /// Discount factor (gamma, in [0, 1]).
  double gamma = 0.99;
  /// Hidden layer widths of actor and critic; empty for the 1-layer variant (net_arch).
  std::vector<int> netArch = {100};
  /// Normalization after each hidden Linear layer (normalization).
  nn::Normalization normalization = nn::Normalization::LayerNorm;
  /// Hidden activation (activation_fn).
  nn::Activation activationFn = nn::Activation::Relu;
  /// The critic's loss (value_loss).
  ValueLoss valueLoss = ValueLoss::L1;
  /// Env steps (observe() calls) summarized in one train.csv row; learning still happens every step
  /// (log_interval, ≥ 1).
  int logInterval = 100;

  template <class Binder>
  void describe(Binder& b);
};

/// Advantage actor-critic with separate actor and critic MLPs. Every step: δ = r + γ(1 − done)·V(s′)
/// − V(s) and one critic step on its loss; at the end of an episode one actor step on
/// L = −Σ_t δ_t log π(a_t|s_t) with the δ_t stored during the episode. Learning happens in
/// observe(); update() reports the means of the last log_interval steps.
class A2cAlgorithm final : public Algorithm {
 public:
  /// Builds actor and critic for a Discrete-action behaviour; `seed` drives initialization and sampling.
  A2cAlgorithm(const A2cConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void observe(const AgentBatch& batch, const TrainingProgress& progress) override;
  /// True once log_interval observe() calls have passed since the last report.
  bool wantsUpdate() const override { return m_stepsSinceReport >= m_config.logInterval; }
  /// The mean statistics of the steps since the last report; learns nothing itself.
  UpdateStats update(const TrainingProgress& progress) override;
  std::vector<std::string> updateStatKeys() const override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  PolicyExport exportPolicy() const override { return {"argmax", &m_actor.network()}; }
  /// The critic's V(s) per column.
  bool estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) override;
  void save(core::BinaryWriter& out) const override;
  void load(core::BinaryReader& in) override;

  /// The actor and the critic (tests).
  SoftmaxPolicy& actor() { return m_actor; }
  nn::Network& critic() { return m_critic; }

 private:
  struct Trajectory {
    Eigen::MatrixXf observations;  // features × capacity
    Eigen::VectorXi actions;
    Eigen::VectorXf deltas;  // TD errors, the actor's advantages
    int length = 0;
    bool ready = false;
  };

  A2cConfig m_config;
  ParamSet m_params;
  BehaviourInfo m_behaviour;
  core::Rng m_rng;
  SoftmaxPolicy m_actor;
  nn::Network m_critic;
  nn::Optimizer m_criticOptimizer;
  std::vector<Trajectory> m_trajectories;

  // The pending step: s, r, s′ and the end flags of every agent.
  Eigen::MatrixXf m_observations;
  Eigen::MatrixXf m_nextObservations;
  Eigen::VectorXf m_rewards;
  Eigen::VectorXf m_notTerminated;
  std::vector<std::uint8_t> m_ended;

  /// One critic step on the pending transition and the actor steps of ended episodes.
  void learn();

  long long m_criticUpdates = 0;
  long long m_actorUpdates = 0;
  double m_lastPolicyLoss = 0.0;
  double m_lastEntropy = 0.0;

  // Sums since the last report (train.csv row).
  long long m_stepsSinceReport = 0;
  long long m_actorUpdatesSinceReport = 0;
  double m_valueLossSum = 0.0;
  double m_deltaSum = 0.0;
  double m_policyLossSum = 0.0;
  double m_entropySum = 0.0;
  Eigen::VectorXf m_nextValues;
  Eigen::MatrixXf m_valueGrad;
};

/// Registers "a2c".
void registerA2c(AlgorithmRegistry& registry);

template <class Binder>
void A2cConfig::describe(Binder& b) {
  using core::ApplyWhen;
  b.field(learningRate, {.key = "learning_rate",
                         .label = "Learning rate",
                         .help = "AdamW step size of actor and critic.",
                         .min = 1e-7,
                         .max = 1.0,
                         .logScale = true,
                         .group = "Optimizer",
                         .when = ApplyWhen::Live});
  b.field(weightDecay, {.key = "weight_decay",
                        .label = "Weight decay",
                        .help = "AdamW decoupled weight decay per step.",
                        .min = 0.0,
                        .max = 1.0,
                        .group = "Optimizer"});
  b.field(gamma, {.key = "gamma",
                  .label = "Discount γ",
                  .help = "Discount factor of the TD error.",
                  .min = 0.0,
                  .max = 1.0,
                  .group = "Targets",
                  .when = ApplyWhen::Live});
  b.field(netArch, {.key = "net_arch",
                    .label = "Hidden layers",
                    .help = "Hidden layer widths of actor and critic; empty for single linear layers.",
                    .min = 1,
                    .max = 4096,
                    .group = "Network"});
  b.enumField(normalization,
              {.key = "normalization",
               .label = "Normalization",
               .help = "Normalization after each hidden linear layer.",
               .group = "Network"},
              {{"none", nn::Normalization::None}, {"layer_norm", nn::Normalization::LayerNorm}});
  b.enumField(activationFn,
              {.key = "activation_fn", .label = "Activation", .help = "Hidden-layer activation.", .group = "Network"},
              {{"relu", nn::Activation::Relu}, {"tanh", nn::Activation::Tanh}});
  b.enumField(valueLoss,
              {.key = "value_loss",
               .label = "Value loss",
               .help = "Critic loss on the TD error: l1 |δ| (the paper's), huber, or mse ½δ².",
               .group = "Targets",
               .when = ApplyWhen::Live},
              {{"l1", ValueLoss::L1}, {"huber", ValueLoss::Huber}, {"mse", ValueLoss::Mse}});
  b.field(logInterval, {.key = "log_interval",
                        .label = "Log interval",
                        .help = "Steps summarized in one train.csv row (means over the interval); learning itself "
                                "happens every step.",
                        .min = 1,
                        .max = 1e7,
                        .unit = "steps",
                        .group = "Logging",
                        .when = ApplyWhen::Live});
}

}  // namespace dojo::rl
