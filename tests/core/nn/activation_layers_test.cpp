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
  expectGradients(tanh, 1);
  expectGradients(relu, 2);
  expectGradients(sigmoid, 3);
  expectGradients(identity, 4);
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
  for (Layer* layer : std::initializer_list<Layer*>{&tanh, &relu, &sigmoid, &identity}) {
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
}

}  // namespace
}  // namespace dojo::nn
