#pragma once
// Separate actor and critic MLPs with an action distribution head (SB3's ActorCriticPolicy with
// net_arch = dict(pi=[...], vf=[...])).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/base/binary_io.h"
#include "core/base/rng.h"
#include "core/env/space.h"
#include "core/nn/network.h"
#include "core/rl/common/distributions.h"

namespace dojo::rl {

/// Shape and initialization of an ActorCriticPolicy.
struct ActorCriticSpec {
  /// Hidden widths of the actor (policy) MLP; may be empty.
  std::vector<int> piLayers = {64, 64};
  /// Hidden widths of the critic (value) MLP; may be empty.
  std::vector<int> vfLayers = {64, 64};
  /// Hidden activation of both MLPs.
  nn::Activation activation = nn::Activation::Tanh;
  /// Orthogonal init with gains √2 (hidden), 0.01 (policy head) and 1 (value head); else PyTorch's default.
  bool orthoInit = true;
  /// Initial log σ of a Gaussian policy.
  float logStdInit = 0.0f;
  /// ML-Agents' initialization instead of orthoInit: Kaiming-normal N(0, 1/fan_in) hidden weights, the
  /// policy head × 0.2 (Gaussian) or × 0.1 (logits), a Xavier-uniform value head, zero biases.
  bool mlagentsInit = false;
};

/// A stochastic policy π(a|s) and a value function V(s) over a batch of observations
/// (observationSize × batch). Gradients are accumulated by hand: the caller provides
/// ∂L/∂V, ∂L/∂log π and ∂L/∂H per sample and backward() pushes them through both MLPs.
class ActorCriticPolicy {
 public:
  /// Builds the networks for these spaces and initializes them from `rng`.
  ActorCriticPolicy(const ActorCriticSpec& spec, const core::Space& observationSpace, const core::Space& actionSpace,
                    core::Rng& rng);

  /// Samples actions (unclipped) with their log-probabilities, and the values V(s).
  void sample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions, Eigen::VectorXf& values,
              Eigen::VectorXf& logProbs);
  /// The distribution's mode per column (argmax or mean); no randomness.
  void mode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions);
  /// V(s) per column.
  void predictValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values);
  /// Training forward pass: V(s), log π(a|s) and entropy per column; keeps what backward() needs.
  void evaluateActions(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions, Eigen::VectorXf& values,
                       Eigen::VectorXf& logProbs, Eigen::VectorXf& entropy);
  /// Accumulates the parameter gradients of the last evaluateActions() for the given per-sample
  /// derivatives of the loss with respect to V, log π and H.
  void backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dValues, const Eigen::VectorXf& dLogProbs,
                const Eigen::VectorXf& dEntropy);

  /// Zeroes all gradients (actor, critic, log σ).
  void zeroGradients();
  /// Global L2 norm of all gradients.
  double gradientNorm() const;
  /// Multiplies all gradients by `factor`.
  void scaleGradients(float factor);

  /// The policy MLP (observations → logits or means) and the value MLP (observations → V).
  nn::Network& actor() { return m_actor; }
  nn::Network& critic() { return m_critic; }
  const nn::Network& actor() const { return m_actor; }
  const nn::Network& critic() const { return m_critic; }
  /// State-independent log σ (empty unless the distribution is Gaussian) and its gradient.
  Eigen::VectorXf& logStd() { return m_logStd; }
  const Eigen::VectorXf& logStd() const { return m_logStd; }
  Eigen::VectorXf& logStdGradient() { return m_logStdGradient; }
  /// True for a Gaussian policy (Box actions).
  bool hasLogStd() const { return m_logStd.size() > 0; }
  /// The action distribution head.
  const ActionDistribution& distribution() const { return *m_distribution; }

  /// Writes both networks and log σ.
  void save(core::BinaryWriter& out) const;
  /// Reads save() output into a policy of the same architecture; a mismatch throws InputError.
  void load(core::BinaryReader& in);

 private:
  nn::Network m_actor, m_critic;
  std::unique_ptr<ActionDistribution> m_distribution;
  Eigen::VectorXf m_logStd, m_logStdGradient;
  Eigen::MatrixXf m_distributionGradient, m_valueGradient;
};

}  // namespace dojo::rl
