// SquashedGaussian: log-density against the change-of-variables formula, and its gradients
// against central finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/rng.h"
#include "core/rl/common/squashed_gaussian.h"

namespace dojo::rl {
namespace {

Eigen::MatrixXf randomMatrix(Eigen::Index rows, Eigen::Index cols, core::Rng& rng, double scale) {
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal() * scale);
  return m;
}

TEST(SquashedGaussian, LogProbIsTheDensityOfTheSquashedSample) {
  // Two dims, one sample: μ = (0.3, −0.5), log σ = (−0.2, 0.4), ε = (0.7, −1.1).
  Eigen::MatrixXf output(4, 1);
  output << 0.3f, -0.5f, -0.2f, 0.4f;
  Eigen::MatrixXf noise(2, 1);
  noise << 0.7f, -1.1f;
  SquashedGaussian dist;
  dist.sample(output, noise);
  double expected = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double mean = output(j, 0), logStd = output(2 + j, 0), std = std::exp(logStd);
    const double u = mean + std * noise(j, 0);
    const double a = std::tanh(u);
    EXPECT_NEAR(dist.actions()(j, 0), a, 1e-6);
    // N(u; μ, σ) divided by |da/du| = 1 − a² (+1e-6 as SB3).
    const double gaussian = std::exp(-0.5 * (u - mean) * (u - mean) / (std * std)) / (std * std::sqrt(2.0 * M_PI));
    expected += std::log(gaussian) - std::log(1.0 - a * a + 1e-6);
  }
  EXPECT_NEAR(dist.logProb()[0], expected, 1e-5);
}

TEST(SquashedGaussian, LogStdIsClamped) {
  Eigen::MatrixXf output(2, 2);
  output << 0.0f, 0.0f, 5.0f, -30.0f;  // log σ 5 → 2, −30 → −20
  Eigen::MatrixXf noise(1, 2);
  noise << 0.1f, 0.1f;
  SquashedGaussian dist;
  dist.sample(output, noise);
  EXPECT_NEAR(dist.actions()(0, 0), std::tanh(std::exp(2.0) * 0.1), 1e-6);
  EXPECT_NEAR(dist.actions()(0, 1), std::tanh(std::exp(-20.0) * 0.1), 1e-12);
}

TEST(SquashedGaussian, GradientsMatchFiniteDifferences) {
  // L = Σ c ⊙ a + Σ d ⊙ log π with random c, d; check ∂L/∂output element by element.
  core::Rng rng(11);
  const int dims = 3, batch = 4;
  Eigen::MatrixXf output = randomMatrix(2 * dims, batch, rng, 0.6);
  output(dims + 1, 2) = 2.5f;  // clamped: no gradient to this log σ
  const Eigen::MatrixXf noise = randomMatrix(dims, batch, rng, 1.0);
  const Eigen::MatrixXf c = randomMatrix(dims, batch, rng, 1.0);
  const Eigen::RowVectorXf d = randomMatrix(1, batch, rng, 1.0);
  SquashedGaussian dist;
  auto loss = [&](const Eigen::MatrixXf& out) {
    SquashedGaussian local;
    local.sample(out, noise);
    return static_cast<double>((c.array() * local.actions().array()).sum() +
                               (d.array() * local.logProb().array()).sum());
  };
  dist.sample(output, noise);
  Eigen::MatrixXf grad;
  dist.backward(c, d, grad);
  ASSERT_EQ(grad.rows(), 2 * dims);
  ASSERT_EQ(grad.cols(), batch);
  const float h = 1e-2f;
  for (Eigen::Index k = 0; k < output.size(); ++k) {
    Eigen::MatrixXf plus = output, minus = output;
    plus.data()[k] += h;
    minus.data()[k] -= h;
    const double numeric = (loss(plus) - loss(minus)) / (2.0 * h);
    EXPECT_NEAR(grad.data()[k], numeric, 2e-3 + 1e-2 * std::abs(numeric)) << "element " << k;
  }
  EXPECT_EQ(grad(dims + 1, 2), 0.0f);
}

TEST(SquashedGaussian, ModeIsTanhOfTheMean) {
  Eigen::MatrixXf output(2, 3);
  output << 0.5f, -3.0f, 0.0f, 1.0f, 1.0f, 1.0f;
  Eigen::MatrixXf actions;
  SquashedGaussian::mode(output, actions);
  ASSERT_EQ(actions.rows(), 1);
  EXPECT_NEAR(actions(0, 0), std::tanh(0.5f), 1e-7);
  EXPECT_NEAR(actions(0, 1), std::tanh(-3.0f), 1e-7);
  EXPECT_EQ(actions(0, 2), 0.0f);
}

}  // namespace
}  // namespace dojo::rl
