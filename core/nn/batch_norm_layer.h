#pragma once
// Batch normalization over the batch for each feature (as torch.nn.BatchNorm1d on features × batch data).

#include "core/nn/layer.h"

namespace dojo::nn {

/// Training: y = γ ⊙ (x − μ_batch) / √(σ²_batch + ε) + β per feature, and the running statistics move by
/// `momentum` towards the batch mean and the unbiased batch variance. Evaluation uses the running
/// statistics. γ (init 1) then β (init 0) are learnable; ε = 1e-5 and momentum = 0.1 as PyTorch.
class BatchNormLayer final : public Layer {
 public:
  /// Normalization of `features` (positive) values; `momentum` in [0, 1] weights the newest batch.
  explicit BatchNormLayer(int features, float momentum = 0.1f);

  std::string kind() const override { return "batch_norm"; }
  int inputSize() const override { return m_features; }
  int outputSize() const override { return m_features; }
  int parameterCount() const override { return 2 * m_features; }
  void bindParameters(float* values, float* gradients) override;
  /// Sets γ to 1, β to 0, running mean to 0 and running variance to 1 whatever the scheme (as PyTorch).
  void initialize(core::Rng& rng, Init scheme, float gain) override;

  /// With `training`, normalizes by this batch's statistics and updates the running ones (a batch of one
  /// sample leaves the running variance's unbiased correction out).
  const Matrix& forward(const Matrix& input, bool training) override;
  /// Backward through whichever statistics the last forward used.
  const Matrix& backward(const Matrix& gradOutput) override;

  /// Running mean and running (unbiased) variance, then the momentum.
  void saveState(core::BinaryWriter& out) const override;
  void loadState(core::BinaryReader& in) override;
  void copyStateFrom(const Layer& source) override;
  void blendStateFrom(const Layer& source, float tau) override;
  std::unique_ptr<Layer> cloneShape() const override;

  /// Running statistics used in evaluation mode.
  const Vector& runningMean() const { return m_runningMean; }
  const Vector& runningVariance() const { return m_runningVariance; }

  /// Variance offset ε, as PyTorch's default.
  static constexpr float kEpsilon = 1e-5f;

 private:
  const BatchNormLayer& sameShape(const Layer& source) const;

  int m_features;
  float m_momentum;
  Vector m_runningMean;
  Vector m_runningVariance;
  Eigen::Map<Vector> m_gamma{nullptr, 0};
  Eigen::Map<Vector> m_beta{nullptr, 0};
  Eigen::Map<Vector> m_gammaGradient{nullptr, 0};
  Eigen::Map<Vector> m_betaGradient{nullptr, 0};
  bool m_lastTraining = false;
  Vector m_mean;               // statistics of the last forward (batch or running)
  Vector m_inverseStd;         // 1 / √(var + ε) per feature
  Vector m_scale;              // γ / σ per feature
  Vector m_sumGrad;            // Σ_batch ∂L/∂x̂ per feature
  Vector m_sumGradNormalized;  // Σ_batch ∂L/∂x̂ · x̂ per feature
  Matrix m_normalized;         // x̂, features × batch
  Matrix m_output;
  Matrix m_gradInput;
};

}  // namespace dojo::nn
