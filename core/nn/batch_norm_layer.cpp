// Batch normalization (Ioffe & Szegedy 2015, "Batch Normalization: Accelerating Deep Network Training by
// Reducing Internal Covariate Shift"), with PyTorch's BatchNorm1d conventions:
//   1. Training normalizes by the batch mean and the biased batch variance (mean subtracted first).
//   2. Running statistics: r ← (1 − momentum)·r + momentum·batch, with the unbiased variance n/(n − 1)·σ².
//   3. Evaluation normalizes by the running statistics, so backward is then a per-feature scale.
//   4. Training backward, per feature: dx = (1/σ)·(ĝ − mean(ĝ) − x̂·mean(ĝ·x̂)), ĝ = γ ⊙ g.
//   5. Running statistics are non-trainable state: saved in checkpoints and averaged by Polyak updates.
#include "core/nn/batch_norm_layer.h"

#include <cmath>
#include <stdexcept>

namespace dojo::nn {

BatchNormLayer::BatchNormLayer(int features, float momentum)
    : m_features(features),
      m_momentum(momentum),
      m_runningMean(Vector::Zero(features > 0 ? features : 0)),
      m_runningVariance(Vector::Ones(features > 0 ? features : 0)),
      m_mean(features > 0 ? features : 0),
      m_inverseStd(features > 0 ? features : 0),
      m_scale(features > 0 ? features : 0),
      m_sumGrad(features > 0 ? features : 0),
      m_sumGradNormalized(features > 0 ? features : 0) {
  if (features <= 0) throw std::invalid_argument("BatchNormLayer: feature count must be positive");
  if (!(momentum >= 0.0f && momentum <= 1.0f))
    throw std::invalid_argument("BatchNormLayer: momentum must be in [0, 1]");
}

void BatchNormLayer::bindParameters(float* values, float* gradients) {
  new (&m_gamma) Eigen::Map<Vector>(values, m_features);
  new (&m_beta) Eigen::Map<Vector>(values + m_features, m_features);
  new (&m_gammaGradient) Eigen::Map<Vector>(gradients, m_features);
  new (&m_betaGradient) Eigen::Map<Vector>(gradients + m_features, m_features);
}

void BatchNormLayer::initialize(core::Rng&, Init, float) {
  m_gamma.setOnes();
  m_beta.setZero();
  m_runningMean.setZero();
  m_runningVariance.setOnes();
}

const Matrix& BatchNormLayer::forward(const Matrix& input, bool training) {
  const Eigen::Index batch = input.cols();
  m_lastTraining = training;
  m_normalized.resize(m_features, batch);
  m_output.resize(m_features, batch);

  if (training && batch > 0) {
    // Batch statistics: mean, then the biased variance of the centered values.
    const float inverseCount = 1.0f / static_cast<float>(batch);
    m_mean.noalias() = input.rowwise().sum() * inverseCount;
    m_normalized.noalias() = input.colwise() - m_mean;
    m_inverseStd.array() = m_normalized.array().square().rowwise().sum() * inverseCount;  // σ² for now

    // Running statistics move towards the batch's mean and unbiased variance.
    const float unbiased = batch > 1 ? static_cast<float>(batch) / static_cast<float>(batch - 1) : 1.0f;
    m_runningMean = (1.0f - m_momentum) * m_runningMean + m_momentum * m_mean;
    m_runningVariance = (1.0f - m_momentum) * m_runningVariance + (m_momentum * unbiased) * m_inverseStd;

    m_inverseStd.array() = (m_inverseStd.array() + kEpsilon).rsqrt();
  } else {
    // Evaluation: the running statistics.
    m_mean = m_runningMean;
    m_inverseStd.array() = (m_runningVariance.array() + kEpsilon).rsqrt();
    m_normalized.noalias() = input.colwise() - m_mean;
  }

  // x̂ = (x − μ)/σ, then y = γ x̂ + β.
  m_normalized.array().colwise() *= m_inverseStd.array();
  m_output.array() = (m_normalized.array().colwise() * m_gamma.array()).colwise() + m_beta.array();
  return m_output;
}

const Matrix& BatchNormLayer::backward(const Matrix& gradOutput) {
  const Eigen::Index batch = gradOutput.cols();

  // Parameter gradients: dγ += Σ_batch g ⊙ x̂, dβ += Σ_batch g.
  m_gammaGradient.array() += (gradOutput.array() * m_normalized.array()).rowwise().sum();
  m_betaGradient.noalias() += gradOutput.rowwise().sum();

  // ĝ = γ ⊙ g; in evaluation mode dx = ĝ / σ.
  // (γ/σ goes into a buffer first: broadcasting an expression would make Eigen allocate a temporary.)
  m_gradInput.resize(m_features, batch);
  m_scale.array() = m_gamma.array() * m_inverseStd.array();
  m_gradInput.array() = gradOutput.array().colwise() * m_scale.array();
  if (!m_lastTraining || batch == 0) return m_gradInput;

  // Training mode also differentiates the batch statistics: per feature,
  // dx = (1/σ)·(ĝ − mean ĝ − x̂·mean(ĝ x̂)); σ is constant along a feature and the buffer already holds
  // ĝ/σ, so dx = b − mean(b) − x̂·mean(b x̂) with b the buffer.
  const float inverseCount = 1.0f / static_cast<float>(batch);
  m_sumGrad.noalias() = m_gradInput.rowwise().sum() * inverseCount;
  m_sumGradNormalized.array() = (m_gradInput.array() * m_normalized.array()).rowwise().sum() * inverseCount;
  m_gradInput.array() -= (m_normalized.array().colwise() * m_sumGradNormalized.array()).colwise() + m_sumGrad.array();
  return m_gradInput;
}

void BatchNormLayer::saveState(core::BinaryWriter& out) const {
  out.writeMatrix(m_runningMean);
  out.writeMatrix(m_runningVariance);
  out.write<float>(m_momentum);
}

void BatchNormLayer::loadState(core::BinaryReader& in) {
  // Validate everything before touching the layer.
  Vector mean = in.readMatrix<Vector>(m_features, 1);
  Vector variance = in.readMatrix<Vector>(m_features, 1);
  const auto momentum = in.read<float>();
  if (!mean.allFinite()) in.corrupt("batch norm running mean is not finite");
  if (!variance.allFinite() || (variance.array() < 0.0f).any())
    in.corrupt("batch norm running variance is negative or not finite");
  if (!(momentum >= 0.0f && momentum <= 1.0f)) in.corrupt("batch norm momentum outside [0, 1]");
  m_runningMean = mean;
  m_runningVariance = variance;
  m_momentum = momentum;
}

const BatchNormLayer& BatchNormLayer::sameShape(const Layer& source) const {
  const auto* other = dynamic_cast<const BatchNormLayer*>(&source);
  if (!other || other->m_features != m_features)
    throw std::invalid_argument("BatchNormLayer: state source has a different kind or shape");
  return *other;
}

void BatchNormLayer::copyStateFrom(const Layer& source) {
  const BatchNormLayer& other = sameShape(source);
  m_runningMean = other.m_runningMean;
  m_runningVariance = other.m_runningVariance;
  m_momentum = other.m_momentum;
}

void BatchNormLayer::blendStateFrom(const Layer& source, float tau) {
  const BatchNormLayer& other = sameShape(source);
  m_runningMean = (1.0f - tau) * m_runningMean + tau * other.m_runningMean;
  m_runningVariance = (1.0f - tau) * m_runningVariance + tau * other.m_runningVariance;
}

std::unique_ptr<Layer> BatchNormLayer::cloneShape() const {
  auto copy = std::make_unique<BatchNormLayer>(m_features, m_momentum);
  copy->m_runningMean = m_runningMean;
  copy->m_runningVariance = m_runningVariance;
  return copy;
}

}  // namespace dojo::nn
