// Initializers: PyTorch's bounds, orthogonality with gain, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nn/initializers.h"

namespace dojo::nn {
namespace {

TEST(Initializers, OrthogonalRowsOrColumnsAreOrthonormalTimesGain) {
  core::Rng rng(1);
  // Wide: W·Wᵀ = gain²·I.
  Matrix wide(4, 9);
  initializeOrthogonal(wide, 1.5f, rng);
  EXPECT_TRUE((wide * wide.transpose()).isApprox(2.25f * Matrix::Identity(4, 4), 1e-5f));
  // Tall: Wᵀ·W = gain²·I.
  Matrix tall(9, 4);
  initializeOrthogonal(tall, 0.5f, rng);
  EXPECT_TRUE((tall.transpose() * tall).isApprox(0.25f * Matrix::Identity(4, 4), 1e-5f));
  // Square: both.
  Matrix square(6, 6);
  initializeOrthogonal(square, std::sqrt(2.0f), rng);
  EXPECT_TRUE((square * square.transpose()).isApprox(2.0f * Matrix::Identity(6, 6), 1e-5f));
  EXPECT_TRUE((square.transpose() * square).isApprox(2.0f * Matrix::Identity(6, 6), 1e-5f));
}

TEST(Initializers, TorchDefaultBoundsWeightsAndBiasesByOneOverRootFanIn) {
  core::Rng rng(2);
  Matrix weights(30, 16);
  Vector bias(30);
  initializeAffine(weights, bias, 16, 30, Init::TorchDefault, 123.0f, rng);  // the gain is ignored
  EXPECT_LE(weights.cwiseAbs().maxCoeff(), 0.25f);
  EXPECT_LE(bias.cwiseAbs().maxCoeff(), 0.25f);
  // Spread fills the range: the largest entry is close to the bound.
  EXPECT_GT(weights.cwiseAbs().maxCoeff(), 0.24f);
  EXPECT_GT(bias.cwiseAbs().maxCoeff(), 0.2f);
}

TEST(Initializers, XavierUniformBoundAndZeroBias) {
  core::Rng rng(3);
  Matrix weights(20, 4);
  Vector bias = Vector::Ones(20);
  initializeAffine(weights, bias, 4, 20, Init::XavierUniform, 1.0f, rng);
  const float bound = std::sqrt(6.0f / 24.0f);
  EXPECT_LE(weights.cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(weights.cwiseAbs().maxCoeff(), 0.9f * bound);
  EXPECT_TRUE(bias.isZero());
}

TEST(Initializers, SameSeedSameValues) {
  Matrix a(5, 7), b(5, 7);
  Vector biasA(5), biasB(5);
  core::Rng first(4), second(4);
  initializeAffine(a, biasA, 7, 5, Init::Orthogonal, 1.0f, first);
  initializeAffine(b, biasB, 7, 5, Init::Orthogonal, 1.0f, second);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(biasA.isZero());
}

}  // namespace
}  // namespace dojo::nn
