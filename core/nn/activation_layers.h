#pragma once
// Element-wise activation layers: tanh, ReLU, leaky ReLU, logistic sigmoid, Swish and identity.

#include "core/nn/layer.h"

namespace dojo::nn {

/// Shared shape and buffers of the element-wise activations (input size equals output size).
class ActivationLayer : public Layer {
 public:
  /// Creates an activation over `features` inputs; `features` must be positive.
  explicit ActivationLayer(int features);
  int inputSize() const override { return m_features; }
  int outputSize() const override { return m_features; }

 protected:
  int m_features;
  Matrix m_output;
  Matrix m_gradInput;
};

/// y = tanh(x); backward uses the stored output: dx = g·(1 − y²).
class TanhLayer final : public ActivationLayer {
 public:
  using ActivationLayer::ActivationLayer;
  std::string kind() const override { return "tanh"; }
  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;
};

/// y = max(x, 0); the gradient at exactly 0 is 0, as in PyTorch.
class ReluLayer final : public ActivationLayer {
 public:
  using ActivationLayer::ActivationLayer;
  std::string kind() const override { return "relu"; }
  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;
};

/// y = x for x > 0, slope·x otherwise (Maas et al. 2013; the gripper autoencoder's LeakyReLU 0.1). The
/// gradient at exactly 0 is `slope`, as in PyTorch. The slope is the layer's state (saved, checked on load).
class LeakyReluLayer final : public ActivationLayer {
 public:
  /// `features` > 0; `slope` finite (usually in (0, 1)), else std::invalid_argument.
  LeakyReluLayer(int features, float slope);
  std::string kind() const override { return "leaky_relu"; }
  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  void saveState(core::BinaryWriter& out) const override;
  void loadState(core::BinaryReader& in) override;
  std::unique_ptr<Layer> cloneShape() const override;
  /// The negative-side slope.
  float slope() const { return m_slope; }

 private:
  float m_slope;
  Matrix m_input;
};

/// y = 1 / (1 + e^−x); backward uses dx = g·y·(1 − y).
class SigmoidLayer final : public ActivationLayer {
 public:
  using ActivationLayer::ActivationLayer;
  std::string kind() const override { return "sigmoid"; }
  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;
};

/// Swish (SiLU), y = x·σ(x) (Ramachandran et al. 2017; ML-Agents' hidden activation); backward uses the
/// stored σ(x): dx = g·(σ + x·σ·(1 − σ)).
class SwishLayer final : public ActivationLayer {
 public:
  using ActivationLayer::ActivationLayer;
  std::string kind() const override { return "swish"; }
  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;

 private:
  Matrix m_input;
  Matrix m_sigmoid;
};

/// y = x (copied, so the output does not depend on the caller keeping its input alive).
class IdentityLayer final : public ActivationLayer {
 public:
  using ActivationLayer::ActivationLayer;
  std::string kind() const override { return "identity"; }
  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;
};

}  // namespace dojo::nn
