#pragma once
// The SAC policy objective and its gradient with respect to the actor's outputs.

#include <Eigen/Core>

#include "core/nn/network.h"
#include "core/rl/common/squashed_gaussian.h"

namespace dojo::rl {

/// J = mean_i [α · log π(a_i|s_i) − min(Q₁(s_i, a_i), Q₂(s_i, a_i))] for actions a_i freshly sampled
/// from the policy. ∂J/∂a comes from the critics' input gradients (the action follows the
/// observation in the critic input), then the chain rule runs through tanh and the reparameterization.
class SacActorObjective {
 public:
  /// Evaluates J for the policy's last sample at `observations` (obsSize × batch) and writes
  /// ∂J/∂actorOutput (2A × batch). Runs forward and backward on both critics: their parameter
  /// gradients are left dirty and must be zeroed before the next critic update.
  float evaluate(const Eigen::MatrixXf& observations, const SquashedGaussian& policy, float alpha, nn::Network& q1,
                 nn::Network& q2, Eigen::MatrixXf& gradActorOutput);

 private:
  Eigen::MatrixXf m_criticInput;  // [s; a] (obsSize + A) × batch
  Eigen::MatrixXf m_gradQ1;       // ∂J/∂Q₁ (1 × batch), nonzero where Q₁ is the minimum
  Eigen::MatrixXf m_gradQ2;
  Eigen::MatrixXf m_gradActions;  // ∂J/∂a (A × batch)
  Eigen::RowVectorXf m_gradLogProb;
};

}  // namespace dojo::rl
