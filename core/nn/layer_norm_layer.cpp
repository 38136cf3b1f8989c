// Layer normalization (Ba, Kiros & Hinton 2016, "Layer Normalization").
//   1. Statistics per sample (column) over its features; the variance is the biased one, ε = 1e-5 inside
//      the square root, as torch.nn.LayerNorm.
//   2. The mean is subtracted before squaring (two passes) to keep single precision accurate.
//   3. Backward with x̂ and 1/σ kept from forward: dx = (1/σ)·(ĝ − mean(ĝ) − x̂·mean(ĝ·x̂)), ĝ = gain ⊙ g.
#include "core/nn/layer_norm_layer.h"

#include <cmath>
#include <stdexcept>

namespace dojo::nn {

LayerNormLayer::LayerNormLayer(int features) : m_features(features) {
  if (features <= 0) throw std::invalid_argument("LayerNormLayer: feature count must be positive");
}

void LayerNormLayer::bindParameters(float* values, float* gradients) {
  new (&m_gain) Eigen::Map<Vector>(values, m_features);
  new (&m_bias) Eigen::Map<Vector>(values + m_features, m_features);
  new (&m_gainGradient) Eigen::Map<Vector>(gradients, m_features);
  new (&m_biasGradient) Eigen::Map<Vector>(gradients + m_features, m_features);
}

void LayerNormLayer::initialize(core::Rng&, Init, float) {
  m_gain.setOnes();
  m_bias.setZero();
}

const Matrix& LayerNormLayer::forward(const Matrix& input, bool) {
  const Eigen::Index batch = input.cols();
  const float inverseCount = 1.0f / static_cast<float>(m_features);
  m_normalized.resize(m_features, batch);
  m_inverseStd.resize(batch);
  m_output.resize(m_features, batch);

  // Center each sample, then scale it by its inverse standard deviation.
  for (Eigen::Index c = 0; c < batch; ++c) {
    const float mean = input.col(c).sum() * inverseCount;
    m_normalized.col(c).array() = input.col(c).array() - mean;
    const float variance = m_normalized.col(c).squaredNorm() * inverseCount;
    m_inverseStd(c) = 1.0f / std::sqrt(variance + kEpsilon);
    m_normalized.col(c) *= m_inverseStd(c);
  }

  // Per-feature affine transform.
  m_output.array() = (m_normalized.array().colwise() * m_gain.array()).colwise() + m_bias.array();
  return m_output;
}

const Matrix& LayerNormLayer::backward(const Matrix& gradOutput) {
  const Eigen::Index batch = gradOutput.cols();
  const float inverseCount = 1.0f / static_cast<float>(m_features);

  // Parameter gradients: d gain += Σ_batch g ⊙ x̂, d bias += Σ_batch g.
  m_gainGradient.array() += (gradOutput.array() * m_normalized.array()).rowwise().sum();
  m_biasGradient.noalias() += gradOutput.rowwise().sum();

  // ĝ = gain ⊙ g, written into the input-gradient buffer.
  m_gradInput.resize(m_features, batch);
  m_gradInput.array() = gradOutput.array().colwise() * m_gain.array();

  // Per-sample sums of ĝ and ĝ ⊙ x̂, then dx = (1/σ)·(ĝ − mean ĝ − x̂·mean(ĝ x̂)).
  m_sumGrad.resize(batch);
  m_sumGradNormalized.resize(batch);
  m_sumGrad.noalias() = m_gradInput.colwise().sum();
  m_sumGradNormalized.noalias() = (m_gradInput.array() * m_normalized.array()).matrix().colwise().sum();
  for (Eigen::Index c = 0; c < batch; ++c) {
    m_gradInput.col(c).array() =
        m_inverseStd(c) * (m_gradInput.col(c).array() - inverseCount * m_sumGrad(c) -
                           m_normalized.col(c).array() * (inverseCount * m_sumGradNormalized(c)));
  }
  return m_gradInput;
}

std::unique_ptr<Layer> LayerNormLayer::cloneShape() const { return std::make_unique<LayerNormLayer>(m_features); }

}  // namespace dojo::nn
