#pragma once
// Layer normalization over the features of each sample (as torch.nn.LayerNorm over the last dimension).

#include "core/nn/layer.h"

namespace dojo::nn {

/// y = gain ⊙ (x − mean(x)) / √(var(x) + ε) + bias per column, with the biased variance over features
/// and ε = 1e-5; gain (init 1) then bias (init 0) are learnable, one per feature.
class LayerNormLayer final : public Layer {
 public:
  /// Normalization over `features` (positive) values per sample.
  explicit LayerNormLayer(int features);

  std::string kind() const override { return "layer_norm"; }
  int inputSize() const override { return m_features; }
  int outputSize() const override { return m_features; }
  int parameterCount() const override { return 2 * m_features; }
  void bindParameters(float* values, float* gradients) override;
  /// Sets gain to 1 and bias to 0 whatever the scheme (as PyTorch).
  void initialize(core::Rng& rng, Init scheme, float gain) override;

  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;

  /// Variance offset ε, as PyTorch's default.
  static constexpr float kEpsilon = 1e-5f;

 private:
  int m_features;
  Eigen::Map<Vector> m_gain{nullptr, 0};
  Eigen::Map<Vector> m_bias{nullptr, 0};
  Eigen::Map<Vector> m_gainGradient{nullptr, 0};
  Eigen::Map<Vector> m_biasGradient{nullptr, 0};
  Matrix m_normalized;                     // x̂, features × batch
  Eigen::RowVectorXf m_inverseStd;         // 1 / √(var + ε) per sample
  Eigen::RowVectorXf m_sumGrad;            // Σ_features ∂L/∂x̂ per sample
  Eigen::RowVectorXf m_sumGradNormalized;  // Σ_features ∂L/∂x̂ · x̂ per sample
  Matrix m_output;
  Matrix m_gradInput;
};

}  // namespace dojo::nn
