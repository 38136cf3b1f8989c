#pragma once
// Action distributions over a batch, parameterized by a policy network's output, with
// hand-derived gradients of log-probability and entropy (no autograd).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/base/rng.h"
#include "core/env/space.h"

namespace dojo::rl {

/// A batch of action distributions, one per column of the policy network's output. Actions
/// are matrices of actionSize() × batch floats (discrete indices stored as floats). Member
/// buffers are resized only when the batch size changes.
class ActionDistribution {
 public:
  virtual ~ActionDistribution() = default;

  /// Rows of one action (1 for Categorical, the dimension for DiagGaussian, branches for MultiCategorical).
  virtual int actionSize() const = 0;
  /// Rows the policy network must output (logits or means).
  virtual int networkOutputSize() const = 0;
  /// Number of state-independent parameters the caller keeps for this distribution (log σ), else 0.
  virtual int freeParameterCount() const { return 0; }

  /// Sets the batch's parameters: network output (networkOutputSize() × batch) and the free
  /// parameters (freeParameterCount() values).
  virtual void setParameters(const Eigen::MatrixXf& networkOutput, const Eigen::VectorXf& freeParameters) = 0;
  /// Draws one action per column from `rng`.
  virtual void sample(core::Rng& rng, Eigen::MatrixXf& actions) const = 0;
  /// The most likely action per column (argmax, or the mean); uses no randomness.
  virtual void mode(Eigen::MatrixXf& actions) const = 0;
  /// log π(a) per column (summed over dimensions or branches).
  virtual void logProb(const Eigen::MatrixXf& actions, Eigen::VectorXf& out) const = 0;
  /// Entropy per column (summed over dimensions or branches), in nats.
  virtual void entropy(Eigen::VectorXf& out) const = 0;
  /// Gradient of L = Σ_j (dLogProb_j · log π(a_j) + dEntropy_j · H_j) with respect to the
  /// network output (written to gradOutput) and the free parameters (added to gradFree).
  virtual void backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dLogProb,
                        const Eigen::VectorXf& dEntropy, Eigen::MatrixXf& gradOutput,
                        Eigen::VectorXf& gradFree) const = 0;
};

/// Independent categorical distributions, one per branch of a MultiDiscrete space, from
/// unnormalized logits; the network output stacks the branches' logits. Log-probabilities and
/// entropies are summed over branches.
class MultiCategoricalDistribution : public ActionDistribution {
 public:
  /// One branch per element of `choices`; each branch has choices[k] ≥ 1 options {0, …, choices[k] − 1}.
  explicit MultiCategoricalDistribution(std::vector<int> choices);
  int actionSize() const override { return static_cast<int>(m_choices.size()); }
  int networkOutputSize() const override { return m_totalChoices; }
  void setParameters(const Eigen::MatrixXf& networkOutput, const Eigen::VectorXf& freeParameters) override;
  void sample(core::Rng& rng, Eigen::MatrixXf& actions) const override;
  void mode(Eigen::MatrixXf& actions) const override;
  void logProb(const Eigen::MatrixXf& actions, Eigen::VectorXf& out) const override;
  void entropy(Eigen::VectorXf& out) const override;
  void backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dLogProb, const Eigen::VectorXf& dEntropy,
                Eigen::MatrixXf& gradOutput, Eigen::VectorXf& gradFree) const override;

  /// Log-softmax of the last logits, per branch (networkOutputSize() × batch).
  const Eigen::MatrixXf& logProbabilities() const { return m_logProbabilities; }

 private:
  // Checked index of branch k's action in column j.
  int actionIndex(const Eigen::MatrixXf& actions, int k, Eigen::Index j) const;

  std::vector<int> m_choices;
  std::vector<int> m_offsets;
  int m_totalChoices = 0;
  Eigen::MatrixXf m_logProbabilities;
  Eigen::MatrixXf m_probabilities;
};

/// Categorical distribution over n choices from unnormalized logits (one branch).
class CategoricalDistribution : public MultiCategoricalDistribution {
 public:
  /// A distribution over {0, …, choices − 1}; choices ≥ 1.
  explicit CategoricalDistribution(int choices) : MultiCategoricalDistribution({choices}) {}
};

/// Diagonal Gaussian with means from the network and a state-independent log σ per dimension
/// (SB3's DiagGaussianDistribution).
class DiagGaussianDistribution : public ActionDistribution {
 public:
  /// A distribution over R^dimensions; dimensions ≥ 1.
  explicit DiagGaussianDistribution(int dimensions);
  int actionSize() const override { return m_dimensions; }
  int networkOutputSize() const override { return m_dimensions; }
  int freeParameterCount() const override { return m_dimensions; }
  void setParameters(const Eigen::MatrixXf& networkOutput, const Eigen::VectorXf& freeParameters) override;
  void sample(core::Rng& rng, Eigen::MatrixXf& actions) const override;
  void mode(Eigen::MatrixXf& actions) const override;
  void logProb(const Eigen::MatrixXf& actions, Eigen::VectorXf& out) const override;
  void entropy(Eigen::VectorXf& out) const override;
  void backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dLogProb, const Eigen::VectorXf& dEntropy,
                Eigen::MatrixXf& gradOutput, Eigen::VectorXf& gradFree) const override;

  /// The standard deviations σ = exp(log σ) of the last parameters.
  const Eigen::VectorXf& stddev() const { return m_stddev; }

 private:
  int m_dimensions;
  Eigen::MatrixXf m_mean;
  Eigen::VectorXf m_logStd;
  Eigen::VectorXf m_stddev;
};

/// The distribution matching an action space: Categorical for Discrete, MultiCategorical for
/// MultiDiscrete, DiagGaussian for Box.
std::unique_ptr<ActionDistribution> makeDistribution(const core::Space& actionSpace);

}  // namespace dojo::rl
