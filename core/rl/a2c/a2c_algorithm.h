#pragma once
// A2C as in the maze experiment: an online critic updated every step and a softmax actor updated
// once per episode with the stored TD errors as advantages. Discrete action spaces.

#include <cstdint>
#include <vector>

#include "core/params/param_binding.h"
#include "core/rl/common/episode_buffer.h"
#include "core/rl/common/online_algorithm.h"
#include "core/rl/reinforce/softmax_policy.h"

namespace dojo::rl {

/// The critic's loss on the TD error δ.
enum class ValueLoss {
  L1,     ///< |δ| (the paper's equation 36)
  Huber,  ///< smooth L1 with threshold 1
  Mse     ///< ½ δ²
};

/// A2C hyperparameters; the defaults are the maze experiment's tuned 2-layer values.
struct A2cConfig : SoftmaxLearnerSettings {
  /// Discount factor (gamma, in [0, 1]).
  double gamma = 0.99;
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
class A2cAlgorithm final : public OnlineAlgorithm {
 public:
  /// Builds actor and critic for a Discrete-action behaviour; `seed` drives initialization and sampling.
  A2cAlgorithm(const A2cConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  PolicyExport exportPolicy() const override { return {"argmax", &m_actor.network()}; }
  /// The actor and the critic, for the divergence guard.
  std::vector<ParameterBlock> parameterBlocks() const override {
    return {networkBlock("actor", m_actor.network()), networkBlock("critic", m_critic)};
  }
  /// The critic's V(s) per column.
  bool estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) override;

  /// The actor and the critic (tests).
  SoftmaxPolicy& actor() { return m_actor; }
  nn::Network& critic() { return m_critic; }

 protected:
  /// One critic step on the observed transition and the actor steps of ended episodes.
  void learn(const Transition& step, const TrainingProgress& progress) override;
  int logInterval() const override { return m_config.logInterval; }
  void completeReport(StatReport& report) override;
  void saveLearner(core::BinaryWriter& out) const override;
  void loadLearner(core::BinaryReader& in) override;

 private:
  A2cConfig m_config;
  ParamSet m_params;
  SoftmaxPolicy m_actor;
  nn::Network m_critic;
  nn::Optimizer m_criticOptimizer;
  // Each agent's episode so far, with the TD error of every step (the actor's advantages).
  EpisodeBuffer m_episodes;
  // s of the pending step (features × agents).
  Eigen::MatrixXf m_observations;
  long long m_actorUpdates = 0;
  // Statistics: critic loss and δ per step, policy loss and entropy per actor step, counters.
  int m_statValueLoss, m_statTdError, m_statPolicyLoss, m_statEntropy, m_statUpdates, m_statActorUpdates;
  // Per-step scratch, sized once.
  Eigen::VectorXf m_nextValues;
  Eigen::MatrixXf m_valueGrad;
};

/// Registers "a2c".
void registerA2c(AlgorithmRegistry& registry);

template <class Binder>
void A2cConfig::describe(Binder& b) {
  using core::ApplyWhen;
  describeOptimizer(b);
  b.field(gamma, {.key = "gamma",
                  .label = "Discount γ",
                  .help = "Discount factor of the TD error.",
                  .min = 0.0,
                  .max = 1.0,
                  .group = "Targets",
                  .when = ApplyWhen::Live});
  describeNetwork(b);
  b.enumField(valueLoss,
              {.key = "value_loss",
               .label = "Value loss",
               .help = "Critic loss on the TD error: l1 |δ| (the paper's), huber, or mse ½δ².",
               .group = "Targets",
               .when = ApplyWhen::Live},
              {{"l1", ValueLoss::L1}, {"huber", ValueLoss::Huber}, {"mse", ValueLoss::Mse}});
  describeLogInterval(b, logInterval);
}

}  // namespace dojo::rl
