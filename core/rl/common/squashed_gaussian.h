#pragma once
// The tanh-squashed diagonal Gaussian policy distribution of SAC, over a batch, with the
// reparameterization gradients written out by hand.

#include <Eigen/Core>

namespace dojo::rl {

/// A batch of distributions a = tanh(μ + σ·ε), ε ~ N(0, I), σ = exp(clamp(log σ, −20, 2)), built from
/// an actor output of 2·A rows per sample (μ in rows 0..A−1, raw log σ in rows A..2A−1).
/// Every buffer is sized once per batch size.
class SquashedGaussian {
 public:
  /// Bounds of log σ (SB3's LOG_STD_MIN and LOG_STD_MAX).
  static constexpr float kLogStdMin = -20.0f;
  static constexpr float kLogStdMax = 2.0f;
  /// Keeps log(1 − tanh² + ε) finite at the boundary.
  static constexpr float kSquashEpsilon = 1e-6f;

  /// Draws a = tanh(μ + σ·ε) for actorOutput (2A × batch) and standard-normal noise (A × batch),
  /// and the log-density log π(a) = Σ_j [log N(u_j; μ_j, σ_j) − log(1 − a_j² + ε)].
  void sample(const Eigen::MatrixXf& actorOutput, const Eigen::MatrixXf& noise);
  /// The sampled actions in (−1, 1) (A × batch).
  const Eigen::MatrixXf& actions() const { return m_actions; }
  /// log π of each sampled action (1 × batch).
  const Eigen::RowVectorXf& logProb() const { return m_logProb; }

  /// For a loss L with ∂L/∂a (A × batch) and ∂L/∂log π (1 × batch) of the last sample, writes
  /// ∂L/∂actorOutput (2A × batch) through the reparameterization (noise held fixed) and the clamp.
  void backward(const Eigen::MatrixXf& gradActions, const Eigen::RowVectorXf& gradLogProb,
                Eigen::MatrixXf& gradActorOutput) const;

  /// The deterministic action tanh(μ) (A × batch) for evaluation.
  static void mode(const Eigen::MatrixXf& actorOutput, Eigen::MatrixXf& actions);

 private:
  Eigen::MatrixXf m_actions;      // a = tanh(u)
  Eigen::MatrixXf m_scaledNoise;  // σ·ε = ∂u/∂log σ
  Eigen::MatrixXf m_squashSlope;  // ∂(−log(1 − a² + ε))/∂u = 2a(1 − a²)/(1 − a² + ε)
  Eigen::MatrixXf m_clampOpen;    // 1 where log σ was inside the clamp range, else 0
  Eigen::RowVectorXf m_logProb;
};

}  // namespace dojo::rl
