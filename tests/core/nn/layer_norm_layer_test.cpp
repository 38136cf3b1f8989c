// LayerNormLayer: per-sample normalization, PyTorch's ε, finite-difference gradients.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nn/layer_norm_layer.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::BoundLayer;
using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

TEST(LayerNormLayer, NormalizesEachSampleOverItsFeatures) {
  core::Rng rng(1);
  LayerNormLayer layer(5);
  BoundLayer bound(layer, rng);
  layer.initialize(rng, Init::TorchDefault, 1.0f);
  EXPECT_TRUE(bound.parameters.head(5).isOnes());
  EXPECT_TRUE(bound.parameters.tail(5).isZero());
  const Matrix x = randomMatrix(5, 4, rng, 3.0).array() + 2.0f;
  const Matrix& y = layer.forward(x, false);
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(y.col(c).mean(), 0.0f, 1e-5f);
    const float variance = y.col(c).squaredNorm() / 5.0f;
    const double xVariance = (x.col(c).array() - x.col(c).mean()).square().mean();
    // Biased variance with ε = 1e-5 inside the root, as torch.nn.LayerNorm.
    EXPECT_NEAR(variance, xVariance / (xVariance + 1e-5), 1e-4);
  }
}

TEST(LayerNormLayer, KnownValuesWithGainAndBias) {
  LayerNormLayer layer(2);
  Vector parameters(4), gradients = Vector::Zero(4);
  parameters << 2.0f, 3.0f, 0.5f, -1.0f;  // gain, then bias
  layer.bindParameters(parameters.data(), gradients.data());
  Matrix x(2, 1);
  x << 1.0f, 3.0f;  // mean 2, biased variance 1
  const float scale = 1.0f / std::sqrt(1.0f + 1e-5f);
  const Matrix& y = layer.forward(x, false);
  EXPECT_NEAR(y(0), 2.0f * -scale + 0.5f, 1e-6f);
  EXPECT_NEAR(y(1), 3.0f * scale - 1.0f, 1e-6f);
}

TEST(LayerNormLayer, GradientsMatchFiniteDifferences) {
  core::Rng rng(2);
  LayerNormLayer layer(4);
  BoundLayer bound(layer, rng);
  const auto errors =
      checkGradients(layer, bound.parameters, bound.gradients, randomMatrix(4, 3, rng), true, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

}  // namespace
}  // namespace dojo::nn
