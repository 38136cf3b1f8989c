// BatchNormLayer: batch statistics, PyTorch's running-statistics update, evaluation mode, state round trip,
// and finite-difference gradients in both modes.
#include <gtest/gtest.h>

#include "core/nn/batch_norm_layer.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::BoundLayer;
using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

// One feature over four samples: mean 2.5, biased variance 1.25, unbiased 5/3.
Matrix fourSamples() {
  Matrix x(1, 4);
  x << 1.0f, 2.0f, 3.0f, 4.0f;
  return x;
}

TEST(BatchNormLayer, TrainingUsesBatchStatisticsAndUpdatesRunningOnes) {
  core::Rng rng(1);
  BatchNormLayer layer(1);
  BoundLayer bound(layer, rng);
  layer.initialize(rng, Init::TorchDefault, 1.0f);
  const Matrix& y = layer.forward(fourSamples(), true);
  const float inverseStd = 1.0f / std::sqrt(1.25f + 1e-5f);
  EXPECT_NEAR(y(0), -1.5f * inverseStd, 1e-6f);
  EXPECT_NEAR(y(3), 1.5f * inverseStd, 1e-6f);
  // PyTorch: running = 0.9·running + 0.1·batch, with the unbiased variance.
  EXPECT_NEAR(layer.runningMean()(0), 0.25f, 1e-6f);
  EXPECT_NEAR(layer.runningVariance()(0), 0.9f + 0.1f * 5.0f / 3.0f, 1e-6f);
}

TEST(BatchNormLayer, EvaluationUsesRunningStatistics) {
  core::Rng rng(2);
  BatchNormLayer layer(1);
  BoundLayer bound(layer, rng);
  layer.initialize(rng, Init::TorchDefault, 1.0f);
  bound.parameters << 2.0f, 0.5f;  // γ, β
  layer.forward(fourSamples(), true);
  const float mean = layer.runningMean()(0);
  const float variance = layer.runningVariance()(0);
  const Matrix& y = layer.forward(fourSamples(), false);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(y(c), 2.0f * (c + 1 - mean) / std::sqrt(variance + 1e-5f) + 0.5f, 1e-5f);
  // Evaluation leaves the running statistics alone.
  EXPECT_EQ(layer.runningMean()(0), mean);
}

TEST(BatchNormLayer, GradientsMatchFiniteDifferencesInTraining) {
  core::Rng rng(3);
  BatchNormLayer layer(3);
  BoundLayer bound(layer, rng);
  const auto errors =
      checkGradients(layer, bound.parameters, bound.gradients, randomMatrix(3, 6, rng), true, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(BatchNormLayer, GradientsMatchFiniteDifferencesInEvaluation) {
  core::Rng rng(4);
  BatchNormLayer layer(3);
  BoundLayer bound(layer, rng);
  layer.forward(randomMatrix(3, 6, rng, 2.0), true);  // non-trivial running statistics
  const auto errors =
      checkGradients(layer, bound.parameters, bound.gradients, randomMatrix(3, 5, rng), false, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(BatchNormLayer, StateRoundTripCopyAndBlend) {
  core::Rng rng(5);
  BatchNormLayer layer(2);
  BoundLayer bound(layer, rng);
  layer.forward(randomMatrix(2, 5, rng, 3.0), true);

  core::BinaryWriter out;
  layer.saveState(out);
  BatchNormLayer loaded(2);
  core::BinaryReader in(out.bytes(), "state");
  loaded.loadState(in);
  EXPECT_TRUE(in.atEnd());
  EXPECT_EQ(loaded.runningMean(), layer.runningMean());
  EXPECT_EQ(loaded.runningVariance(), layer.runningVariance());

  BatchNormLayer other(2);
  other.blendStateFrom(layer, 0.25f);
  EXPECT_TRUE(other.runningMean().isApprox(0.25f * layer.runningMean()));
  EXPECT_TRUE(other.runningVariance().isApprox(Vector::Constant(2, 0.75f) + 0.25f * layer.runningVariance()));
  other.copyStateFrom(layer);
  EXPECT_EQ(other.runningVariance(), layer.runningVariance());
  EXPECT_THROW(BatchNormLayer(3).copyStateFrom(layer), std::invalid_argument);

  // A wrong feature count or a negative variance is rejected as bad input.
  BatchNormLayer wide(3);
  core::BinaryReader wrongShape(out.bytes(), "state");
  EXPECT_THROW(wide.loadState(wrongShape), core::InputError);
  core::BinaryWriter negative;
  negative.writeMatrix(Vector(Vector::Zero(2)));
  negative.writeMatrix(Vector(Vector::Constant(2, -1.0f)));
  negative.write<float>(0.1f);
  core::BinaryReader negativeIn(negative.bytes(), "state");
  EXPECT_THROW(loaded.loadState(negativeIn), core::InputError);
}

}  // namespace
}  // namespace dojo::nn
