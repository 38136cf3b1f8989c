// Action distributions with closed-form gradients.
//
// Categorical over logits z (p = softmax z, per branch):
//   log π(a) = z_a − logsumexp(z)          ∂/∂z_i = [i = a] − p_i
//   H = −Σ p_i log p_i                      ∂H/∂z_i = −p_i (log p_i + H)
// Diagonal Gaussian with mean μ and state-independent log σ (per dimension d):
//   log π(a) = Σ_d −(a−μ)²/(2σ²) − log σ − ½ log 2π
//   ∂/∂μ = (a−μ)/σ²,  ∂/∂log σ = (a−μ)²/σ² − 1
//   H = Σ_d ½ + ½ log 2π + log σ            ∂H/∂log σ = 1
#include "core/rl/common/distributions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dojo::rl {

namespace {
constexpr float kHalfLogTwoPi = 0.91893853320467274178f;
}  // namespace

// ---- MultiCategorical (and Categorical, its one-branch case) ----

MultiCategoricalDistribution::MultiCategoricalDistribution(std::vector<int> choices) : m_choices(std::move(choices)) {
  if (m_choices.empty()) throw std::invalid_argument("categorical distribution needs at least one branch");
  for (int n : m_choices) {
    if (n < 1) throw std::invalid_argument("categorical branch needs at least one choice");
    m_offsets.push_back(m_totalChoices);
    m_totalChoices += n;
  }
}

void MultiCategoricalDistribution::setParameters(const Eigen::MatrixXf& networkOutput, const Eigen::VectorXf&) {
  const Eigen::Index batch = networkOutput.cols();
  if (m_logProbabilities.cols() != batch) {
    m_logProbabilities.resize(m_totalChoices, batch);
    m_probabilities.resize(m_totalChoices, batch);
  }
  // Stable log-softmax per branch: subtract the max before exponentiating.
  for (std::size_t k = 0; k < m_choices.size(); ++k) {
    const int offset = m_offsets[k];
    const int n = m_choices[k];
    for (Eigen::Index j = 0; j < batch; ++j) {
      const auto logits = networkOutput.col(j).segment(offset, n);
      const float maxLogit = logits.maxCoeff();
      const float logSum = maxLogit + std::log((logits.array() - maxLogit).exp().sum());
      m_logProbabilities.col(j).segment(offset, n) = logits.array() - logSum;
    }
  }
  m_probabilities = m_logProbabilities.array().exp();
}

int MultiCategoricalDistribution::actionIndex(const Eigen::MatrixXf& actions, int k, Eigen::Index j) const {
  const int index = static_cast<int>(std::lround(actions(k, j)));  // indices are stored exactly as floats
  return std::clamp(index, 0, m_choices[k] - 1);
}

void MultiCategoricalDistribution::sample(core::Rng& rng, Eigen::MatrixXf& actions) const {
  const Eigen::Index batch = m_probabilities.cols();
  actions.resize(actionSize(), batch);
  // Inverse-CDF sampling, one uniform draw per branch and column.
  for (Eigen::Index j = 0; j < batch; ++j) {
    for (std::size_t k = 0; k < m_choices.size(); ++k) {
      const float u = static_cast<float>(rng.uniform());
      const int n = m_choices[k];
      int choice = n - 1;
      float cumulative = 0.0f;
      for (int i = 0; i < n; ++i) {
        cumulative += m_probabilities(m_offsets[k] + i, j);
        if (u < cumulative) {
          choice = i;
          break;
        }
      }
      actions(static_cast<Eigen::Index>(k), j) = static_cast<float>(choice);
    }
  }
}

void MultiCategoricalDistribution::mode(Eigen::MatrixXf& actions) const {
  const Eigen::Index batch = m_logProbabilities.cols();
  actions.resize(actionSize(), batch);
  for (Eigen::Index j = 0; j < batch; ++j) {
    for (std::size_t k = 0; k < m_choices.size(); ++k) {
      Eigen::Index best = 0;
      m_logProbabilities.col(j).segment(m_offsets[k], m_choices[k]).maxCoeff(&best);
      actions(static_cast<Eigen::Index>(k), j) = static_cast<float>(best);
    }
  }
}

void MultiCategoricalDistribution::logProb(const Eigen::MatrixXf& actions, Eigen::VectorXf& out) const {
  const Eigen::Index batch = m_logProbabilities.cols();
  out.resize(batch);
  for (Eigen::Index j = 0; j < batch; ++j) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < m_choices.size(); ++k)
      sum += m_logProbabilities(m_offsets[k] + actionIndex(actions, static_cast<int>(k), j), j);
    out(j) = sum;
  }
}

void MultiCategoricalDistribution::entropy(Eigen::VectorXf& out) const {
  out.resize(m_logProbabilities.cols());
  out = -(m_probabilities.array() * m_logProbabilities.array()).colwise().sum().transpose();
}

void MultiCategoricalDistribution::backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dLogProb,
                                            const Eigen::VectorXf& dEntropy, Eigen::MatrixXf& gradOutput,
                                            Eigen::VectorXf&) const {
  const Eigen::Index batch = m_logProbabilities.cols();
  gradOutput.resize(m_totalChoices, batch);
  for (Eigen::Index j = 0; j < batch; ++j) {
    for (std::size_t k = 0; k < m_choices.size(); ++k) {
      const int offset = m_offsets[k];
      const int n = m_choices[k];
      const auto p = m_probabilities.col(j).segment(offset, n).array();
      const auto logP = m_logProbabilities.col(j).segment(offset, n).array();
      const float branchEntropy = -(p * logP).sum();
      // Log-probability term: dLogProb · (onehot(a) − p); entropy term: −dEntropy · p (log p + H).
      gradOutput.col(j).segment(offset, n) = -dLogProb(j) * p - dEntropy(j) * p * (logP + branchEntropy);
      gradOutput(offset + actionIndex(actions, static_cast<int>(k), j), j) += dLogProb(j);
    }
  }
}

// ---- Diagonal Gaussian ----

DiagGaussianDistribution::DiagGaussianDistribution(int dimensions) : m_dimensions(dimensions) {
  if (dimensions < 1) throw std::invalid_argument("Gaussian distribution needs at least one dimension");
}

void DiagGaussianDistribution::setParameters(const Eigen::MatrixXf& networkOutput,
                                             const Eigen::VectorXf& freeParameters) {
  m_mean = networkOutput;
  m_logStd = freeParameters;
  m_stddev = m_logStd.array().exp();
}

void DiagGaussianDistribution::sample(core::Rng& rng, Eigen::MatrixXf& actions) const {
  actions.resize(m_dimensions, m_mean.cols());
  // a = μ + σ·ε with ε ~ N(0, 1), column by column so the stream order is fixed.
  for (Eigen::Index j = 0; j < m_mean.cols(); ++j)
    for (Eigen::Index d = 0; d < m_dimensions; ++d)
      actions(d, j) = m_mean(d, j) + m_stddev(d) * static_cast<float>(rng.normal());
}

void DiagGaussianDistribution::mode(Eigen::MatrixXf& actions) const { actions = m_mean; }

void DiagGaussianDistribution::logProb(const Eigen::MatrixXf& actions, Eigen::VectorXf& out) const {
  out.resize(m_mean.cols());
  const float normalizer = m_logStd.sum() + static_cast<float>(m_dimensions) * kHalfLogTwoPi;
  for (Eigen::Index j = 0; j < m_mean.cols(); ++j) {
    const auto z = (actions.col(j) - m_mean.col(j)).array() / m_stddev.array();
    out(j) = -0.5f * z.square().sum() - normalizer;
  }
}

void DiagGaussianDistribution::entropy(Eigen::VectorXf& out) const {
  const float value = m_logStd.sum() + static_cast<float>(m_dimensions) * (0.5f + kHalfLogTwoPi);
  out.setConstant(m_mean.cols(), value);
}

void DiagGaussianDistribution::backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dLogProb,
                                        const Eigen::VectorXf& dEntropy, Eigen::MatrixXf& gradOutput,
                                        Eigen::VectorXf& gradFree) const {
  gradOutput.resize(m_dimensions, m_mean.cols());
  // Entropy depends on log σ only: each column adds dEntropy to every dimension.
  gradFree.array() += dEntropy.sum();
  for (Eigen::Index j = 0; j < m_mean.cols(); ++j) {
    const auto z = (actions.col(j) - m_mean.col(j)).array() / m_stddev.array();
    gradOutput.col(j) = dLogProb(j) * z / m_stddev.array();
    gradFree.array() += dLogProb(j) * (z.square() - 1.0f);
  }
}

std::unique_ptr<ActionDistribution> makeDistribution(const core::Space& actionSpace) {
  switch (actionSpace.kind) {
    case core::Space::Kind::Discrete:
      return std::make_unique<CategoricalDistribution>(actionSpace.nvec.at(0));
    case core::Space::Kind::MultiDiscrete:
      return std::make_unique<MultiCategoricalDistribution>(actionSpace.nvec);
    case core::Space::Kind::Box:
      return std::make_unique<DiagGaussianDistribution>(actionSpace.flatSize());
  }
  throw std::invalid_argument("unknown action space kind");
}

}  // namespace dojo::rl
