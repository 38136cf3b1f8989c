#pragma once
// Proximal Policy Optimization with a clipped surrogate objective (Schulman et al. 2017).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/nn/optimizer.h"
#include "core/rl/common/on_policy_algorithm.h"
#include "core/rl/ppo/actor_critic_policy.h"
#include "core/rl/ppo/ppo_config.h"
#include "core/rl/ppo/ppo_loss.h"

namespace dojo::rl {

/// PPO for Box observations and Discrete, MultiDiscrete or Box actions, with SB3's details.
class PpoAlgorithm : public OnPolicyAlgorithm {
 public:
  /// A learner for `behaviour` with the given hyperparameters, initialized from `seed`.
  PpoAlgorithm(const PpoConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  /// Applies the Live keys (learning rate, coefficients, clip range, epochs, …); others are ignored.
  void setParams(const ParamSet& params) override;
  /// The hyperparameters in effect, as a ParamSet of PpoConfig's specs.
  const ParamSet& params() const override { return m_params; }
  PolicyExport exportPolicy() const override;
  /// The actor, the critic and (Box actions) the log σ vector, for the divergence guard.
  std::vector<ParameterBlock> parameterBlocks() const override;
  /// Current learning rate, clip range, entropy coefficient and (Box actions) mean σ.
  UpdateStats scheduleValues() const override;

  /// The hyperparameters in effect.
  const PpoConfig& config() const { return m_config; }
  /// The policy (for tests and export).
  ActorCriticPolicy& policy() { return m_policy; }
  const ActorCriticPolicy& policy() const { return m_policy; }

 protected:
  // The on-policy hooks: sampling, mode and values come from the actor-critic policy; train()
  // runs PPO's epochs over the buffer; the learner state is the policy, optimizers and counters.
  void policySample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions,
                    Eigen::VectorXf& values, Eigen::VectorXf& logProbs) override;
  void policyMode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void policyValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) override;
  /// SB3's keys: train/policy_gradient_loss, value_loss, entropy_loss, approx_kl, clip_fraction, loss,
  /// explained_variance, learning_rate, clip_range, [clip_range_vf], [ent_coef], n_updates, [std].
  void train(const TrainingProgress& progress, std::vector<double>& stats) override;
  void saveLearner(core::BinaryWriter& out) const override;
  void loadLearner(core::BinaryReader& in) override;

 private:
  // Copies the samples m_indices[start, start + n) of the buffer into `batch`.
  void gatherMinibatch(int start, PpoMinibatch& batch) const;
  // Scheduled values at a progress_remaining.
  double learningRateAt(double remaining) const;
  double clipRangeAt(double remaining) const;
  double entCoefAt(double remaining) const;

  PpoConfig m_config;
  ParamSet m_params;
  ActorCriticPolicy m_policy;
  nn::Optimizer m_actorOptimizer, m_criticOptimizer, m_logStdOptimizer;
  PpoLoss m_loss;
  // Minibatch buffers: full-size and (when batch_size does not divide the rollout) the remainder.
  PpoMinibatch m_minibatch, m_remainderMinibatch;
  std::vector<int> m_indices;
  long long m_nUpdates = 0;
  double m_lastProgressRemaining = 1.0;
  // Statistic indices; clip_range_vf, ent_coef and std are declared only when they apply (else −1).
  int m_statPolicyLoss, m_statValueLoss, m_statEntropyLoss, m_statApproxKl, m_statClipFraction, m_statLoss,
      m_statExplainedVariance, m_statLearningRate, m_statClipRange, m_statClipRangeVf = -1, m_statUpdates,
                                                                    m_statStd = -1, m_statEntCoef = -1;
};

/// Adds the "ppo" entry to the algorithm registry.
void registerPpo(AlgorithmRegistry& registry);

}  // namespace dojo::rl
