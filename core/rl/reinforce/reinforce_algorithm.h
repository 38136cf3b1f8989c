#pragma once
// REINFORCE: Monte-Carlo policy gradient with a softmax policy, for Discrete action spaces.

#include <cstdint>
#include <vector>

#include "core/params/param_binding.h"
#include "core/rl/common/episode_buffer.h"
#include "core/rl/common/online_algorithm.h"
#include "core/rl/reinforce/softmax_policy.h"

namespace dojo::rl {

/// How the episode's per-step terms −G_t log π(a_t|s_t) are combined into the loss.
enum class EpisodeLossReduction {
  Sum,  ///< Σ_t (Williams; the maze experiment)
  Mean  ///< the mean over the episode's steps (the gym study's code in Belton's seed)
};

/// REINFORCE hyperparameters; the defaults are the maze experiment's tuned 2-layer values.
struct ReinforceConfig : SoftmaxLearnerSettings {
  /// Discount factor of the returns G_t (gamma, in [0, 1]).
  double gamma = 0.99;
  /// Standardize each episode's returns to zero mean and unit variance before the step, as the
  /// original maze code does (normalize_returns).
  bool normalizeReturns = true;
  /// When > 0, an episode is a fixed window of this many steps per agent and the env's episode
  /// ends (goal reaches, time limits) are ignored, as in the original maze code; 0 follows the
  /// env's episodes (episode_steps, ≥ 0).
  int episodeSteps = 0;
  /// Sum or mean of the per-step terms over the episode (loss_reduction).
  EpisodeLossReduction lossReduction = EpisodeLossReduction::Sum;

  template <class Binder>
  void describe(Binder& b);
};

/// Williams' REINFORCE: sample a ~ softmax(MLP(s)) through an episode, then take one AdamW step on
/// L = −Σ_t G_t log π(a_t|s_t). An episode ends where the env terminates or truncates it, or
/// after every episode_steps steps when that is set. The step is taken in observe() as the
/// episode ends; update() then reports it.
class ReinforceAlgorithm final : public OnlineAlgorithm {
 public:
  /// Builds the policy for a Discrete-action behaviour; `seed` drives initialization and sampling.
  ReinforceAlgorithm(const ReinforceConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  PolicyExport exportPolicy() const override { return {"argmax", &m_policy.network()}; }

  /// The policy (tests).
  SoftmaxPolicy& policy() { return m_policy; }

 protected:
  /// Stores the step's rewards and takes one policy step per episode that ended.
  void learn(const Transition& step, const TrainingProgress& progress) override;
  /// True when some agent's episode was learned since the last report.
  bool reportDue() const override { return report().samples(m_statPolicyLoss) > 0; }
  void completeReport(StatReport& report) override;
  void saveLearner(core::BinaryWriter& out) const override;
  void loadLearner(core::BinaryReader& in) override;

 private:
  /// One policy step on agent i's finished episode, which is then emptied.
  void learnEpisode(int agent);

  ReinforceConfig m_config;
  ParamSet m_params;
  SoftmaxPolicy m_policy;
  // Each agent's episode so far, with the reward of every step.
  EpisodeBuffer m_episodes;
  long long m_updates = 0;
  Eigen::VectorXf m_returns;
  // Statistics: means over the episodes learned in the interval, then the current rate and count.
  int m_statPolicyLoss, m_statEntropy, m_statEpisodeReturn, m_statLearningRate, m_statUpdates;
};

/// Registers "reinforce".
void registerReinforce(AlgorithmRegistry& registry);

template <class Binder>
void ReinforceConfig::describe(Binder& b) {
  using core::ApplyWhen;
  describeOptimizer(b);
  b.field(gamma, {.key = "gamma",
                  .label = "Discount γ",
                  .help = "Discount factor of the episode returns.",
                  .min = 0.0,
                  .max = 1.0,
                  .group = "Returns",
                  .when = ApplyWhen::Live});
  describeNetwork(b);
  b.field(normalizeReturns, {.key = "normalize_returns",
                             .label = "Normalize returns",
                             .help = "Standardize each episode's returns (zero mean, unit variance) before the step.",
                             .group = "Returns",
                             .when = ApplyWhen::Live});
  b.field(episodeSteps, {.key = "episode_steps",
                         .label = "Episode window",
                         .help = "Steps per update window, ignoring the env's episode ends (goal reaches); 0 uses "
                                 "the env's episodes.",
                         .min = 0,
                         .max = 1e8,
                         .unit = "steps",
                         .group = "Returns"});
  b.enumField(lossReduction,
              {.key = "loss_reduction",
               .label = "Loss reduction",
               .help = "sum: L = −Σ_t G_t log π(a_t|s_t) over the episode; mean: that sum divided by the episode's "
                       "length.",
               .group = "Returns",
               .when = ApplyWhen::Live},
              {{"sum", EpisodeLossReduction::Sum}, {"mean", EpisodeLossReduction::Mean}});
}

}  // namespace dojo::rl
