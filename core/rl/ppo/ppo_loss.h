#pragma once
// PPO's minibatch loss (clipped surrogate + value + entropy) and its hand-derived gradient.

#include <Eigen/Core>

#include "core/rl/ppo/actor_critic_policy.h"

namespace dojo::rl {

/// One minibatch of rollout samples, one column (or entry) per sample.
struct PpoMinibatch {
  Eigen::MatrixXf observations;  ///< observationSize × n
  Eigen::MatrixXf actions;       ///< actionSize × n, as sampled (unclipped)
  Eigen::VectorXf oldValues;     ///< V(s) at rollout time
  Eigen::VectorXf oldLogProbs;   ///< log π_old(a|s) at rollout time
  Eigen::VectorXf advantages;    ///< GAE advantages (unnormalized)
  Eigen::VectorXf returns;       ///< λ-returns, the value targets

  /// Sizes every member for n samples.
  void resize(int observationSize, int actionSize, int n);
  /// Number of samples.
  int size() const { return static_cast<int>(oldValues.size()); }
};

/// The loss coefficients of one gradient step.
struct PpoLossSettings {
  /// Ratio clipping ε > 0.
  float clipRange = 0.2f;
  /// Value clipping around the old values; 0 disables it.
  float clipRangeVf = 0.0f;
  /// Entropy bonus weight.
  float entCoef = 0.0f;
  /// Value loss weight.
  float vfCoef = 0.5f;
  /// Normalize the minibatch's advantages (when it has more than one sample).
  bool normalizeAdvantage = true;
};

/// The loss terms of one minibatch, in SB3's definitions.
struct PpoLossTerms {
  /// −mean(min(r·A, clip(r, 1 ± ε)·A)).
  double policyLoss = 0.0;
  /// mean((R − V)²), with V clipped around the old values when clip_range_vf is set.
  double valueLoss = 0.0;
  /// −mean(H).
  double entropyLoss = 0.0;
  /// policyLoss + ent_coef · entropyLoss + vf_coef · valueLoss.
  double loss = 0.0;
  /// mean((r − 1) − log r), an estimator of KL(π_old ‖ π).
  double approxKl = 0.0;
  /// Fraction of samples with |r − 1| > ε.
  double clipFraction = 0.0;
};

/// Evaluates the PPO loss on a minibatch and backpropagates it. Scratch vectors are members,
/// so repeated calls with the same minibatch size allocate nothing.
class PpoLoss {
 public:
  /// Forward pass through `policy`; with `backward`, adds ∂loss/∂parameters to the policy's gradients.
  PpoLossTerms compute(ActorCriticPolicy& policy, const PpoMinibatch& batch, const PpoLossSettings& settings,
                       bool backward);

 private:
  Eigen::VectorXf m_values, m_logProbs, m_entropy, m_advantages;
  Eigen::VectorXf m_dValues, m_dLogProbs, m_dEntropy;
};

}  // namespace dojo::rl
