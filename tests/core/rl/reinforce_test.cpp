// REINFORCE: one policy step against hand-computed values, standardized returns, the registered
// defaults (the L-maze learning and resume checks are in tests/integration/rl/).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/reinforce/reinforce_algorithm.h"
#include "tests/core/rl/test_algorithms.h"

namespace dojo::rl {
namespace {

BehaviourInfo tinyBehaviour() {
  BehaviourInfo info;
  info.observationSpace = core::Space::box(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2));
  info.actionSpace = core::Space::discrete(2);
  return info;
}

core::AgentBatch stepBatch(float reward, bool terminated) {
  core::AgentBatch batch;
  batch.observations = Eigen::Vector2f::Zero();
  batch.finalObservations = Eigen::Vector2f::Zero();
  batch.rewards = Eigen::VectorXf::Constant(1, reward);
  batch.terminated = {static_cast<std::uint8_t>(terminated)};
  batch.truncated = {0};
  return batch;
}

TEST(Reinforce, OneEpisodeStepMatchesHandComputedGradient) {
  ReinforceConfig config;
  config.netArch = {};
  config.normalization = nn::Normalization::None;
  config.learningRate = 0.1;
  config.weightDecay = 0.0;
  config.gamma = 0.5;
  config.normalizeReturns = false;  // the bare equation 34
  ReinforceAlgorithm algo(config, tinyBehaviour(), 3);
  algo.policy().network().parameters().setZero();  // π uniform: p = (½, ½)

  // Two steps: x₁ = (1, 0) with r = 0, then x₂ = (0, 1) with r = 1 and the episode ends.
  Eigen::MatrixXf x1(2, 1), x2(2, 1), a1, a2;
  x1 << 1.0f, 0.0f;
  x2 << 0.0f, 1.0f;
  algo.act(x1, a1);
  algo.observe(stepBatch(0.0f, false), {1, 10});
  EXPECT_FALSE(algo.wantsUpdate());
  algo.act(x2, a2);
  algo.observe(stepBatch(1.0f, true), {2, 10});
  ASSERT_TRUE(algo.wantsUpdate());
  const UpdateStats stats = algo.update({2, 10});

  // G = (0.5, 1); L = −Σ G_t log ½ = 1.5 log 2.
  EXPECT_NEAR(stats[0].second, 1.5 * std::log(2.0), 1e-5);
  EXPECT_NEAR(stats[1].second, std::log(2.0), 1e-5);  // entropy of a uniform pair
  // ∂L/∂z_t = G_t (p − onehot(a_t)); ∂L/∂W = Σ_t ∂L/∂z_t x_tᵀ, ∂L/∂b = Σ_t ∂L/∂z_t.
  const float g[2] = {0.5f, 1.0f};
  const int a[2] = {static_cast<int>(a1(0, 0)), static_cast<int>(a2(0, 0))};
  Eigen::Matrix2f gradW = Eigen::Matrix2f::Zero();
  Eigen::Vector2f gradB = Eigen::Vector2f::Zero();
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 2; ++k) {
      const float dz = g[t] * (0.5f - (k == a[t] ? 1.0f : 0.0f));
      gradW(k, t) += dz;  // x_t is the unit vector e_t
      gradB[k] += dz;
    }
  // The first AdamW step from zero moves each parameter by −lr · g / (|g| + ε).
  auto expected = [](float grad) { return -0.1f * grad / (std::abs(grad) + 1e-8f); };
  const Eigen::VectorXf& p = algo.policy().network().parameters();
  ASSERT_EQ(p.size(), 6);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(p[i * 2 + k], expected(gradW(k, i)), 1e-5f) << k << "," << i;
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(p[4 + k], expected(gradB[k]), 1e-5f);
  EXPECT_FALSE(algo.wantsUpdate());
}

TEST(Reinforce, MeanReductionDividesTheEpisodeLossByItsLength) {
  // The gym study's DPG: bare returns (no baseline), loss averaged over the episode.
  ReinforceConfig config;
  config.netArch = {};
  config.normalization = nn::Normalization::None;
  config.gamma = 0.5;
  config.normalizeReturns = false;
  config.lossReduction = EpisodeLossReduction::Mean;
  ReinforceAlgorithm algo(config, tinyBehaviour(), 3);
  algo.policy().network().parameters().setZero();
  Eigen::MatrixXf x(2, 1), a;
  x << 1.0f, 0.0f;
  algo.act(x, a);
  algo.observe(stepBatch(0.0f, false), {1, 10});
  algo.act(x, a);
  algo.observe(stepBatch(1.0f, true), {2, 10});
  // G = (0.5, 1); L = −(1/2) Σ G_t log ½ = 0.75 log 2.
  EXPECT_NEAR(algo.update({2, 10})[0].second, 0.75 * std::log(2.0), 1e-5);
}

TEST(Reinforce, StandardizedReturnsCenterTheEpisode) {
  ReinforceConfig config;
  config.netArch = {};
  config.normalization = nn::Normalization::None;
  config.gamma = 0.5;
  ReinforceAlgorithm algo(config, tinyBehaviour(), 3);
  algo.policy().network().parameters().setZero();
  Eigen::MatrixXf x(2, 1), a;
  x << 1.0f, 0.0f;
  algo.act(x, a);
  algo.observe(stepBatch(0.0f, false), {1, 10});
  algo.act(x, a);
  algo.observe(stepBatch(1.0f, true), {2, 10});
  // G = (0.5, 1) standardizes to (−1/√2, 1/√2) (sample std), so −Σ Ĝ_t log ½ = 0.
  EXPECT_NEAR(algo.update({2, 10})[0].second, 0.0, 1e-5);
  // The second step's action gains probability: both steps saw x, Ĝ₂ > 0 > Ĝ₁.
  EXPECT_GT(algo.policy().network().parameters().norm(), 0.0f);
}

TEST(Reinforce, RegisteredWithThePapersDefaults) {
  const auto& entry = testAlgorithms().find("reinforce", {}, "algorithm");
  const ParamSet params(entry.paramSpecs());
  EXPECT_DOUBLE_EQ(params.number("learning_rate"), 1e-3);
  EXPECT_DOUBLE_EQ(params.number("weight_decay"), 0.01);
  EXPECT_EQ(std::get<std::string>(params.value("normalization")), "layer_norm");
  EXPECT_EQ(std::get<std::vector<long long>>(params.value("net_arch")), std::vector<long long>{100});
  for (const auto& spec : entry.paramSpecs()) EXPECT_FALSE(spec.help.empty()) << spec.key;
}

}  // namespace
}  // namespace dojo::rl
