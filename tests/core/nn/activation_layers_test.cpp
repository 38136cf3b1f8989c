// Element-wise activations: known values and finite-difference input gradients.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nn/activation_layers.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

// Inputs whose entries stay at least 0.1 from zero, so a ±1e-2 step never crosses ReLU's kink.
Matrix awayFromZero(core::Rng& rng) {
  Matrix x = randomMatrix(4, 6, rng, 2.0);
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (std::abs(x.data()[i]) < 0.1f) x.data()[i] = x.data()[i] < 0 ? -0.1f - x.data()[i] : 0.1f + x.data()[i];
  return x;
}

void expectGradients(Layer& layer, std::uint64_t seed) {
  core::Rng rng(seed);
  Vector none, noneGrad;
  const auto errors = checkGradients(layer, none, noneGrad, awayFromZero(rng), true, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance) << layer.kind();
}

TEST(ActivationLayers, GradientsMatchFiniteDifferences) {
  TanhLayer tanh(4);
  ReluLayer relu(4);
  SigmoidLayer sigmoid(4);
  IdentityLayer identity(4);
  SwishLayer swish(4);
  expectGradients(tanh, 1);
  expectGradients(relu, 2);
  expectGradients(sigmoid, 3);
  expectGradients(identity, 4);
  expectGradients(swish, 5);
}

// Swish's derivative crosses zero near x = −1.28 and is 0.5 at x = 0: the check covers both regions.
TEST(ActivationLayers, SwishValuesAndDerivative) {
  Matrix x(5, 1);
  x << -4.0f, -1.278f, 0.0f, 0.5f, 3.0f;
  SwishLayer swish(5);
  const Matrix y = swish.forward(x, false);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(y(i), x(i) / (1.0f + std::exp(-x(i))), 1e-6f);
  EXPECT_EQ(y(2), 0.0f);
  const Matrix g = swish.backward(Matrix::Ones(5, 1));
  EXPECT_NEAR(g(2), 0.5f, 1e-7f);
  EXPECT_NEAR(g(1), 0.0f, 1e-3f);
  EXPECT_LT(g(0), 0.0f);
  EXPECT_GT(g(4), 1.0f);  // above 1 for large x, unlike tanh and sigmoid
  // Finite differences on a wide range, kink-free so no input needs moving.
  core::Rng rng(7);
  Vector none, noneGrad;
  SwishLayer wide(6);
  const auto errors = checkGradients(wide, none, noneGrad, randomMatrix(6, 8, rng, 4.0), true, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
}

TEST(ActivationLayers, KnownValues) {
  Matrix x(3, 1);
  x << -2.0f, 0.0f, 1.5f;
  TanhLayer tanh(3);
  ReluLayer relu(3);
  SigmoidLayer sigmoid(3);
  IdentityLayer identity(3);
  const Matrix t = tanh.forward(x, false);
  const Matrix r = relu.forward(x, false);
  const Matrix s = sigmoid.forward(x, false);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t(i), std::tanh(x(i)), 1e-6f);
    EXPECT_EQ(r(i), std::max(0.0f, x(i)));
    EXPECT_NEAR(s(i), 1.0f / (1.0f + std::exp(-x(i))), 1e-6f);
  }
  EXPECT_EQ(identity.forward(x, false), x);
  // ReLU passes no gradient at exactly zero, as PyTorch.
  const Matrix g = Matrix::Ones(3, 1);
  EXPECT_EQ(relu.backward(g)(1), 0.0f);
  EXPECT_EQ(relu.backward(g)(2), 1.0f);
}

TEST(ActivationLayers, KindsAndClones) {
  TanhLayer tanh(2);
  ReluLayer relu(2);
  SigmoidLayer sigmoid(2);
  IdentityLayer identity(2);
  SwishLayer swish(2);
  for (Layer* layer : std::initializer_list<Layer*>{&tanh, &relu, &sigmoid, &identity, &swish}) {
    const auto clone = layer->cloneShape();
    EXPECT_EQ(clone->kind(), layer->kind());
    EXPECT_EQ(clone->inputSize(), 2);
    EXPECT_EQ(clone->outputSize(), 2);
    EXPECT_EQ(clone->parameterCount(), 0);
  }
  EXPECT_EQ(tanh.kind(), "tanh");
  EXPECT_EQ(relu.kind(), "relu");
  EXPECT_EQ(sigmoid.kind(), "sigmoid");
  EXPECT_EQ(identity.kind(), "identity");
  EXPECT_EQ(swish.kind(), "swish");
}

}  // namespace
}  // namespace dojo::nn
