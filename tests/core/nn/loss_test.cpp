// Losses: hand-computed values and finite-difference gradients for MSE, smooth L1 and their weighted forms.
#include <gtest/gtest.h>

#include <functional>

#include "core/nn/loss.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::randomMatrix;

using LossFunction = std::function<float(const Matrix&, Matrix&)>;

// Largest |analytic − numeric| / (1 + |numeric|) over every prediction entry.
double gradientError(const LossFunction& loss, Matrix prediction) {
  Matrix gradient, scratch;
  loss(prediction, gradient);
  double worst = 0.0;
  const float step = 1e-3f;
  for (Eigen::Index i = 0; i < prediction.size(); ++i) {
    const float saved = prediction.data()[i];
    prediction.data()[i] = saved + step;
    const double plus = loss(prediction, scratch);
    prediction.data()[i] = saved - step;
    const double minus = loss(prediction, scratch);
    prediction.data()[i] = saved;
    const double numeric = (plus - minus) / (2.0 * step);
    worst = std::max(worst, std::abs(gradient.data()[i] - numeric) / (1.0 + std::abs(numeric)));
  }
  return worst;
}

Matrix pair(float a, float b) {
  Matrix m(1, 2);
  m << a, b;
  return m;
}

TEST(Loss, MseValueAndGradient) {
  Matrix gradient;
  // Differences (1, −3): mean of squares 5, gradient 2·d/2.
  EXPECT_FLOAT_EQ(mseLoss(pair(2, 0), pair(1, 3), gradient), 5.0f);
  EXPECT_EQ(gradient, pair(1, -3));
}

TEST(Loss, HuberMatchesSmoothL1) {
  Matrix gradient;
  // delta 1: d = 0.5 → 0.125 (quadratic), d = −3 → 2.5 (linear); mean 1.3125.
  EXPECT_FLOAT_EQ(huberLoss(pair(1.5f, 0), pair(1, 3), gradient), 1.3125f);
  EXPECT_FLOAT_EQ(gradient(0), 0.25f);
  EXPECT_FLOAT_EQ(gradient(1), -0.5f);
  // delta 2 (beta): d = 0.5 → 0.0625, d = −3 → 2; mean 1.03125.
  EXPECT_FLOAT_EQ(huberLoss(pair(1.5f, 0), pair(1, 3), gradient, 2.0f), 1.03125f);
  EXPECT_FLOAT_EQ(gradient(0), 0.125f);
}

TEST(Loss, WeightedVariantsScaleEachColumn) {
  Matrix gradient;
  Vector weights(2);
  weights << 2.0f, 0.5f;
  // (2·1 + 0.5·9) / 2.
  EXPECT_FLOAT_EQ(weightedMseLoss(pair(2, 0), pair(1, 3), weights, gradient), 3.25f);
  EXPECT_EQ(gradient, pair(2, -1.5f));
  // (2·0.125 + 0.5·2.5) / 2.
  EXPECT_FLOAT_EQ(weightedHuberLoss(pair(1.5f, 0), pair(1, 3), weights, gradient), 0.75f);
  // Unit weights equal the plain losses.
  core::Rng rng(1);
  const Matrix p = randomMatrix(3, 4, rng), t = randomMatrix(3, 4, rng);
  const Vector ones = Vector::Ones(4);
  Matrix g1, g2;
  EXPECT_FLOAT_EQ(weightedMseLoss(p, t, ones, g1), mseLoss(p, t, g2));
  EXPECT_EQ(g1, g2);
}

TEST(Loss, GradientsMatchFiniteDifferences) {
  core::Rng rng(2);
  const Matrix prediction = randomMatrix(3, 5, rng, 2.0);
  const Matrix target = randomMatrix(3, 5, rng, 2.0);
  Vector weights = randomMatrix(5, 1, rng).array().abs() + 0.1f;
  const std::vector<std::pair<const char*, LossFunction>> losses = {
      {"mse", [&](const Matrix& p, Matrix& g) { return mseLoss(p, target, g); }},
      {"huber", [&](const Matrix& p, Matrix& g) { return huberLoss(p, target, g, 0.7f); }},
      {"weighted mse", [&](const Matrix& p, Matrix& g) { return weightedMseLoss(p, target, weights, g); }},
      {"weighted huber", [&](const Matrix& p, Matrix& g) { return weightedHuberLoss(p, target, weights, g, 0.7f); }},
  };
  for (const auto& [name, loss] : losses) EXPECT_LT(gradientError(loss, prediction), 1e-3) << name;
}

TEST(Loss, ShapeMismatchThrows) {
  Matrix gradient;
  EXPECT_THROW(mseLoss(Matrix::Zero(2, 3), Matrix::Zero(3, 2), gradient), std::invalid_argument);
  EXPECT_THROW(weightedMseLoss(Matrix::Zero(2, 3), Matrix::Zero(2, 3), Vector::Ones(2), gradient),
               std::invalid_argument);
  EXPECT_THROW(huberLoss(Matrix::Zero(1, 1), Matrix::Zero(1, 1), gradient, -1.0f), std::invalid_argument);
}

}  // namespace
}  // namespace dojo::nn
