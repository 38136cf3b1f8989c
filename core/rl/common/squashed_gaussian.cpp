// The tanh-Gaussian of Haarnoja et al. 2018 ("Soft Actor-Critic", appendix C), as SB3 implements it.
//  1. u = μ + σ·ε with σ = exp(clamp(log σ, −20, 2)); a = tanh(u).
//  2. log π(a) = Σ_j [−ε_j²/2 − log σ_j − log(2π)/2 − log(1 − a_j² + 1e-6)].
//  3. With ε held fixed, ∂u/∂μ = 1 and ∂u/∂log σ = σ·ε; the Gaussian part of log π depends on
//     log σ only through −log σ (its ε²/2 is constant), so ∂log π/∂μ = s and
//     ∂log π/∂log σ = −1 + s·σ·ε, with s = 2a(1 − a²)/(1 − a² + 1e-6) the squash term's slope.
//  4. ∂a/∂u = 1 − a²; the clamp passes gradient only inside its range.
#include "core/rl/common/squashed_gaussian.h"

#include <algorithm>
#include <cmath>

namespace dojo::rl {
namespace {
constexpr float kHalfLogTwoPi = 0.918938533204672742f;
}

void SquashedGaussian::sample(const Eigen::MatrixXf& actorOutput, const Eigen::MatrixXf& noise) {
  const Eigen::Index dims = noise.rows();
  const Eigen::Index batch = noise.cols();
  m_actions.resize(dims, batch);
  m_scaledNoise.resize(dims, batch);
  m_squashSlope.resize(dims, batch);
  m_clampOpen.resize(dims, batch);
  m_logProb.resize(batch);
  for (Eigen::Index i = 0; i < batch; ++i) {
    float logProb = 0.0f;
    for (Eigen::Index j = 0; j < dims; ++j) {
      // Clamp log σ and remember where the clamp was inactive.
      const float rawLogStd = actorOutput(dims + j, i);
      const float logStd = std::clamp(rawLogStd, kLogStdMin, kLogStdMax);
      m_clampOpen(j, i) = (rawLogStd >= kLogStdMin && rawLogStd <= kLogStdMax) ? 1.0f : 0.0f;
      // Reparameterized Gaussian sample, then the squash.
      const float eps = noise(j, i);
      const float scaled = std::exp(logStd) * eps;
      const float a = std::tanh(actorOutput(j, i) + scaled);
      const float oneMinusSquare = 1.0f - a * a;
      m_actions(j, i) = a;
      m_scaledNoise(j, i) = scaled;
      m_squashSlope(j, i) = 2.0f * a * oneMinusSquare / (oneMinusSquare + kSquashEpsilon);
      // Gaussian log-density of u minus the log-Jacobian of tanh.
      logProb += -0.5f * eps * eps - logStd - kHalfLogTwoPi - std::log(oneMinusSquare + kSquashEpsilon);
    }
    m_logProb[i] = logProb;
  }
}

void SquashedGaussian::backward(const Eigen::MatrixXf& gradActions, const Eigen::RowVectorXf& gradLogProb,
                                Eigen::MatrixXf& gradActorOutput) const {
  const Eigen::Index dims = m_actions.rows();
  const Eigen::Index batch = m_actions.cols();
  gradActorOutput.resize(2 * dims, batch);
  for (Eigen::Index i = 0; i < batch; ++i) {
    for (Eigen::Index j = 0; j < dims; ++j) {
      // ∂L/∂u collects the path through a and the squash term of log π.
      const float a = m_actions(j, i);
      const float gradU = gradActions(j, i) * (1.0f - a * a) + gradLogProb[i] * m_squashSlope(j, i);
      gradActorOutput(j, i) = gradU;
      // log σ reaches L through u (scaled by σ·ε) and through the −log σ of the density.
      const float gradLogStd = gradU * m_scaledNoise(j, i) - gradLogProb[i];
      gradActorOutput(dims + j, i) = gradLogStd * m_clampOpen(j, i);
    }
  }
}

void SquashedGaussian::mode(const Eigen::MatrixXf& actorOutput, Eigen::MatrixXf& actions) {
  const Eigen::Index dims = actorOutput.rows() / 2;
  actions = actorOutput.topRows(dims).array().tanh().matrix();
}

}  // namespace dojo::rl
