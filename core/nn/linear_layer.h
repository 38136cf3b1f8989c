#pragma once
// Fully connected layer y = W·x + b.

#include "core/nn/layer.h"

namespace dojo::nn {

/// Affine map y = W·x + b with W of shape outputs × inputs; parameters are views into the network's
/// flat vector, stored as W (column-major) followed by b.
class LinearLayer final : public Layer {
 public:
  /// Creates an unbound layer; `inputs` and `outputs` must be positive.
  LinearLayer(int inputs, int outputs);

  std::string kind() const override { return "linear"; }
  int inputSize() const override { return m_inputs; }
  int outputSize() const override { return m_outputs; }
  int parameterCount() const override { return m_outputs * m_inputs + m_outputs; }
  void bindParameters(float* values, float* gradients) override;
  void initialize(core::Rng& rng, Init scheme, float gain) override;

  /// Computes W·x + b. The layer keeps a pointer to `input`, which must stay unchanged until backward.
  const Matrix& forward(const Matrix& input, bool training) override;
  /// Adds dW += g·xᵀ and db += Σ_columns g, and returns Wᵀ·g.
  const Matrix& backward(const Matrix& gradOutput) override;
  std::unique_ptr<Layer> cloneShape() const override;
  /// Wide layers (≥ kParallelWeights weights) split the batch columns over the pool; dW shares are
  /// summed in share order. Without a pool (or for narrow layers) the single-GEMM path runs unchanged.
  void setWorkers(WorkerPool* pool) override { m_workers = pool; }
  void setInputGradientNeeded(bool needed) override { m_inputGradientNeeded = needed; }

  /// Weights from which a layer splits its batch over the worker pool.
  static constexpr int kParallelWeights = 32768;

  /// The weight matrix (outputs × inputs) and bias, viewing the bound parameter vector.
  Eigen::Map<Matrix>& weight() { return m_weight; }
  Eigen::Map<Vector>& bias() { return m_bias; }
  const Eigen::Map<Matrix>& weight() const { return m_weight; }
  const Eigen::Map<Vector>& bias() const { return m_bias; }

 private:
  int m_inputs;
  int m_outputs;
  Eigen::Map<Matrix> m_weight{nullptr, 0, 0};
  Eigen::Map<Vector> m_bias{nullptr, 0};
  Eigen::Map<Matrix> m_weightGradient{nullptr, 0, 0};
  Eigen::Map<Vector> m_biasGradient{nullptr, 0};
  bool splits(Eigen::Index batch) const;

  WorkerPool* m_workers = nullptr;
  bool m_inputGradientNeeded = true;
  const Matrix* m_input = nullptr;
  Matrix m_shareGradients;  // outputs × (inputs · (shares − 1)): weight gradients of shares 1…
  Matrix m_output;
  Matrix m_gradInput;
};

}  // namespace dojo::nn
