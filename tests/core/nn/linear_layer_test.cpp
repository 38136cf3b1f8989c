// LinearLayer: known outputs, finite-difference gradients, accumulation and buffer reuse.
#include <gtest/gtest.h>

#include "core/nn/linear_layer.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::BoundLayer;
using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

TEST(LinearLayer, ComputesWeightsTimesInputPlusBias) {
  LinearLayer layer(2, 3);
  Vector parameters(9), gradients = Vector::Zero(9);
  // W = [[1, 2], [3, 4], [5, 6]] column-major, then b = (0.5, −1, 0).
  parameters << 1, 3, 5, 2, 4, 6, 0.5f, -1, 0;
  layer.bindParameters(parameters.data(), gradients.data());
  Matrix x(2, 2);
  x << 1, 0, -1, 2;
  const Matrix& y = layer.forward(x, false);
  Matrix expected(3, 2);
  expected << -0.5f, 4.5f, -2.0f, 7.0f, -1.0f, 12.0f;
  EXPECT_TRUE(y.isApprox(expected)) << y;
  EXPECT_EQ(layer.weight()(2, 1), 6.0f);
  EXPECT_EQ(layer.bias()(1), -1.0f);
}

TEST(LinearLayer, GradientsMatchFiniteDifferences) {
  core::Rng rng(3);
  LinearLayer layer(4, 3);
  BoundLayer bound(layer, rng);
  const auto errors =
      checkGradients(layer, bound.parameters, bound.gradients, randomMatrix(4, 5, rng), false, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(LinearLayer, BackwardAccumulatesParameterGradients) {
  core::Rng rng(4);
  LinearLayer layer(3, 2);
  BoundLayer bound(layer, rng);
  const Matrix x = randomMatrix(3, 4, rng);
  const Matrix g = randomMatrix(2, 4, rng);
  layer.forward(x, true);
  layer.backward(g);
  const Vector once = bound.gradients;
  layer.backward(g);
  EXPECT_TRUE(bound.gradients.isApprox(2.0f * once));
  // dW = g·xᵀ and db = Σ g, computed directly.
  const Matrix dW = g * x.transpose();
  EXPECT_TRUE(Eigen::Map<const Matrix>(once.data(), 2, 3).isApprox(dW));
  EXPECT_TRUE(once.tail(2).isApprox(g.rowwise().sum()));
}

TEST(LinearLayer, BuffersAreReusedWhileTheBatchSizeStays) {
  core::Rng rng(5);
  LinearLayer layer(3, 2);
  BoundLayer bound(layer, rng);
  const Matrix x = randomMatrix(3, 8, rng);
  const float* output = layer.forward(x, true).data();
  const float* gradInput = layer.backward(randomMatrix(2, 8, rng)).data();
  EXPECT_EQ(layer.forward(x, true).data(), output);
  EXPECT_EQ(layer.backward(randomMatrix(2, 8, rng)).data(), gradInput);
  // A different batch size still gives the right shape (the input must outlive backward).
  const Matrix single = randomMatrix(3, 1, rng);
  EXPECT_EQ(layer.forward(single, true).cols(), 1);
  EXPECT_EQ(layer.backward(randomMatrix(2, 1, rng)).rows(), 3);
}

TEST(LinearLayer, CloneHasTheSameShape) {
  LinearLayer layer(5, 7);
  const auto clone = layer.cloneShape();
  EXPECT_EQ(clone->kind(), "linear");
  EXPECT_EQ(clone->inputSize(), 5);
  EXPECT_EQ(clone->outputSize(), 7);
  EXPECT_EQ(clone->parameterCount(), 42);
  EXPECT_THROW(LinearLayer(0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace dojo::nn
