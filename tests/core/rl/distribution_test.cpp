// Categorical, MultiCategorical and DiagGaussian: known values, sampling frequencies, and the
// gradients of log-probability and entropy against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/rl/common/distributions.h"

namespace dojo::rl {
namespace {

// Σ_j (wLogProb_j · log π(a_j) + wEntropy_j · H_j), the scalar whose gradient backward() returns.
double weightedObjective(ActionDistribution& d, const Eigen::MatrixXf& params, const Eigen::VectorXf& free,
                         const Eigen::MatrixXf& actions, const Eigen::VectorXf& wLogProb,
                         const Eigen::VectorXf& wEntropy) {
  d.setParameters(params, free);
  Eigen::VectorXf logProb, entropy;
  d.logProb(actions, logProb);
  d.entropy(entropy);
  return static_cast<double>(wLogProb.dot(logProb)) + static_cast<double>(wEntropy.dot(entropy));
}

// Compares backward() with central differences in every network output and free parameter.
void expectGradientsMatch(ActionDistribution& d, Eigen::MatrixXf params, Eigen::VectorXf free,
                          const Eigen::MatrixXf& actions) {
  const Eigen::Index batch = params.cols();
  Eigen::VectorXf wLogProb = Eigen::VectorXf::LinSpaced(batch, 0.5f, -1.5f);
  Eigen::VectorXf wEntropy = Eigen::VectorXf::LinSpaced(batch, -0.3f, 0.8f);
  d.setParameters(params, free);
  Eigen::MatrixXf gradOut;
  Eigen::VectorXf gradFree = Eigen::VectorXf::Zero(free.size());
  d.backward(actions, wLogProb, wEntropy, gradOut, gradFree);
  ASSERT_EQ(gradOut.rows(), params.rows());
  ASSERT_EQ(gradOut.cols(), batch);

  const float h = 1e-2f;
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    const float saved = params(k);
    params(k) = saved + h;
    const double plus = weightedObjective(d, params, free, actions, wLogProb, wEntropy);
    params(k) = saved - h;
    const double minus = weightedObjective(d, params, free, actions, wLogProb, wEntropy);
    params(k) = saved;
    EXPECT_NEAR(gradOut(k), (plus - minus) / (2 * h), 2e-3 + 2e-3 * std::abs(gradOut(k))) << "output " << k;
  }
  for (Eigen::Index k = 0; k < free.size(); ++k) {
    const float saved = free(k);
    free(k) = saved + h;
    const double plus = weightedObjective(d, params, free, actions, wLogProb, wEntropy);
    free(k) = saved - h;
    const double minus = weightedObjective(d, params, free, actions, wLogProb, wEntropy);
    free(k) = saved;
    EXPECT_NEAR(gradFree(k), (plus - minus) / (2 * h), 2e-3 + 2e-3 * std::abs(gradFree(k))) << "free " << k;
  }
}

TEST(CategoricalDistribution, KnownLogProbEntropyAndMode) {
  CategoricalDistribution d(3);
  Eigen::MatrixXf logits(3, 1);
  logits << std::log(0.2f), std::log(0.3f), std::log(0.5f);
  d.setParameters(logits.array() + 4.0f, {});  // a shift changes nothing
  Eigen::MatrixXf actions(1, 1);
  actions << 1;
  Eigen::VectorXf logProb, entropy;
  d.logProb(actions, logProb);
  d.entropy(entropy);
  EXPECT_NEAR(logProb(0), std::log(0.3f), 1e-6f);
  EXPECT_NEAR(entropy(0), -(0.2 * std::log(0.2) + 0.3 * std::log(0.3) + 0.5 * std::log(0.5)), 1e-6);
  Eigen::MatrixXf mode;
  d.mode(mode);
  EXPECT_EQ(mode(0, 0), 2.0f);
}

TEST(CategoricalDistribution, SamplesFollowProbabilities) {
  CategoricalDistribution d(3);
  const int n = 20000;
  Eigen::MatrixXf logits(3, n);
  logits.colwise() = Eigen::Vector3f(std::log(0.1f), std::log(0.6f), std::log(0.3f));
  d.setParameters(logits, {});
  core::Rng rng(7);
  Eigen::MatrixXf actions;
  d.sample(rng, actions);
  Eigen::Vector3d counts = Eigen::Vector3d::Zero();
  for (int j = 0; j < n; ++j) counts(static_cast<int>(actions(0, j))) += 1.0;
  counts /= n;
  EXPECT_NEAR(counts(0), 0.1, 0.01);
  EXPECT_NEAR(counts(1), 0.6, 0.015);
  EXPECT_NEAR(counts(2), 0.3, 0.015);
}

TEST(CategoricalDistribution, GradientsMatchFiniteDifferences) {
  CategoricalDistribution d(4);
  Eigen::MatrixXf logits(4, 3);
  logits << 0.3f, -1.0f, 2.0f, 0.0f, 0.5f, -0.2f, -0.7f, 1.1f, 0.4f, 1.5f, 0.1f, -0.9f;
  Eigen::MatrixXf actions(1, 3);
  actions << 0, 3, 2;
  expectGradientsMatch(d, logits, {}, actions);
}

TEST(MultiCategoricalDistribution, SumsBranchesAndGradientsMatch) {
  MultiCategoricalDistribution d({2, 3});
  Eigen::MatrixXf logits(5, 2);
  logits << 0.1f, -0.4f, 0.9f, 0.2f, -0.3f, 1.2f, 0.0f, 0.7f, 1.0f, -1.0f;
  Eigen::MatrixXf actions(2, 2);
  actions << 1, 0, 2, 1;
  d.setParameters(logits, {});
  Eigen::VectorXf logProb, entropy;
  d.logProb(actions, logProb);
  d.entropy(entropy);
  CategoricalDistribution first(2), second(3);
  first.setParameters(logits.topRows(2), {});
  second.setParameters(logits.bottomRows(3), {});
  Eigen::VectorXf lp1, lp2, h1, h2;
  first.logProb(actions.row(0), lp1);
  second.logProb(actions.row(1), lp2);
  first.entropy(h1);
  second.entropy(h2);
  EXPECT_TRUE(logProb.isApprox(lp1 + lp2));
  EXPECT_TRUE(entropy.isApprox(h1 + h2));
  expectGradientsMatch(d, logits, {}, actions);
}

TEST(DiagGaussianDistribution, KnownLogProbEntropyAndMode) {
  DiagGaussianDistribution d(2);
  Eigen::MatrixXf mean(2, 1);
  mean << 0.5f, -1.0f;
  const Eigen::VectorXf logStd = Eigen::Vector2f(0.0f, std::log(2.0f));
  d.setParameters(mean, logStd);
  Eigen::MatrixXf actions(2, 1);
  actions << 1.5f, 0.0f;
  Eigen::VectorXf logProb, entropy;
  d.logProb(actions, logProb);
  d.entropy(entropy);
  const double halfLog2Pi = 0.5 * std::log(2.0 * M_PI);
  EXPECT_NEAR(logProb(0), (-0.5 - halfLog2Pi) + (-0.5 * 0.25 - std::log(2.0) - halfLog2Pi), 1e-5);
  EXPECT_NEAR(entropy(0), 2 * (0.5 + halfLog2Pi) + std::log(2.0), 1e-5);
  Eigen::MatrixXf mode;
  d.mode(mode);
  EXPECT_EQ(mode, mean);
}

TEST(DiagGaussianDistribution, SamplesHaveMeanAndStd) {
  DiagGaussianDistribution d(1);
  const int n = 20000;
  d.setParameters(Eigen::MatrixXf::Constant(1, n, 3.0f), Eigen::VectorXf::Constant(1, std::log(0.5f)));
  core::Rng rng(3);
  Eigen::MatrixXf actions;
  d.sample(rng, actions);
  const double mean = actions.mean();
  const double variance = (actions.array() - mean).square().mean();
  EXPECT_NEAR(mean, 3.0, 0.02);
  EXPECT_NEAR(std::sqrt(variance), 0.5, 0.01);
}

TEST(DiagGaussianDistribution, GradientsMatchFiniteDifferences) {
  DiagGaussianDistribution d(2);
  Eigen::MatrixXf mean(2, 3);
  mean << 0.1f, -0.5f, 0.9f, 1.2f, 0.0f, -0.3f;
  Eigen::MatrixXf actions(2, 3);
  actions << 0.4f, -1.5f, 1.0f, 0.2f, 0.8f, -0.1f;
  expectGradientsMatch(d, mean, Eigen::Vector2f(-0.4f, 0.3f), actions);
}

TEST(Distributions, FactoryFollowsActionSpace) {
  EXPECT_EQ(makeDistribution(core::Space::discrete(5))->networkOutputSize(), 5);
  const auto multi = makeDistribution(core::Space::multiDiscrete({2, 3}));
  EXPECT_EQ(multi->actionSize(), 2);
  EXPECT_EQ(multi->networkOutputSize(), 5);
  const auto gaussian = makeDistribution(core::Space::box(Eigen::VectorXf::Zero(3), Eigen::VectorXf::Ones(3)));
  EXPECT_EQ(gaussian->freeParameterCount(), 3);
}

}  // namespace
}  // namespace dojo::rl
