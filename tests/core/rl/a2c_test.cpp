// A2C with an online critic: critic and actor steps against hand-computed values, the
// registered defaults (the L-maze learning and resume checks are in tests/integration/rl/).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/a2c/a2c_algorithm.h"
#include "tests/core/rl/test_algorithms.h"
#include "tests/core/rl/tiny_behaviour.h"

namespace dojo::rl {
namespace {

using tiny_testing::stepBatch;
using tiny_testing::tinyBehaviour;

float firstAdamWStep(float lr, float grad) { return -lr * grad / (std::abs(grad) + 1e-8f); }

TEST(A2c, CriticAndActorStepsMatchHandComputedValues) {
  A2cConfig config;
  config.netArch = {};
  config.normalization = nn::Normalization::None;
  config.learningRate = 0.1;
  config.weightDecay = 0.0;
  config.gamma = 0.5;
  config.logInterval = 1;
  A2cAlgorithm algo(config, tinyBehaviour(), 2);
  algo.actor().network().parameters().setZero();
  algo.critic().parameters().setZero();

  // Step 1: V(s) = V(s′) = 0, r = 1, so δ₁ = 1 and the L1 gradient ∂|δ|/∂V(s) = −1.
  Eigen::MatrixXf x1(2, 1), x2(2, 1), a1, a2;
  x1 << 1.0f, 0.0f;
  x2 << 0.0f, 1.0f;
  algo.act(x1, a1);
  algo.observe(stepBatch(1.0f, false, x2.col(0)), {1, 10});
  ASSERT_TRUE(algo.wantsUpdate());
  UpdateStats stats = algo.update({1, 10});
  EXPECT_NEAR(stats[0].second, 1.0, 1e-6);  // value loss |δ|
  EXPECT_NEAR(stats[1].second, 1.0, 1e-6);  // δ
  // Critic parameters (w₀, w₁, b): gradients (−1, 0, −1), so one AdamW step gives (0.1, 0, 0.1).
  const Eigen::VectorXf& c = algo.critic().parameters();
  EXPECT_NEAR(c[0], 0.1f, 1e-5f);
  EXPECT_NEAR(c[1], 0.0f, 1e-5f);
  EXPECT_NEAR(c[2], 0.1f, 1e-5f);
  EXPECT_EQ(algo.actor().network().parameters().norm(), 0.0f);  // the actor waits for the episode's end

  // Step 2 ends the episode with r = 0: V(x₂) = 0.1, no bootstrap, δ₂ = −0.1.
  algo.act(x2, a2);
  algo.observe(stepBatch(0.0f, true, Eigen::Vector2f(1.0f, 1.0f)), {2, 10});
  stats = algo.update({2, 10});
  EXPECT_NEAR(stats[1].second, -0.1, 1e-5);
  // Actor: ∂L/∂z_t = δ_t (p − onehot(a_t)) with p = (½, ½); x_t = e_t.
  const float delta[2] = {1.0f, -0.1f};
  const int a[2] = {static_cast<int>(a1(0, 0)), static_cast<int>(a2(0, 0))};
  Eigen::Matrix2f gradW = Eigen::Matrix2f::Zero();
  Eigen::Vector2f gradB = Eigen::Vector2f::Zero();
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 2; ++k) {
      const float dz = delta[t] * (0.5f - (k == a[t] ? 1.0f : 0.0f));
      gradW(k, t) += dz;
      gradB[k] += dz;
    }
  const Eigen::VectorXf& p = algo.actor().network().parameters();
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(p[i * 2 + k], firstAdamWStep(0.1f, gradW(k, i)), 1e-5f);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(p[4 + k], firstAdamWStep(0.1f, gradB[k]), 1e-5f);
  EXPECT_NEAR(stats[2].second, -(1.0 - 0.1) * std::log(0.5), 1e-5);  // policy loss −Σ δ log ½
}

TEST(A2c, RegisteredWithThePapersDefaults) {
  const auto& entry = testAlgorithms().find("a2c", {}, "algorithm");
  const ParamSet params(entry.paramSpecs());
  EXPECT_DOUBLE_EQ(params.number("learning_rate"), 1e-3);
  EXPECT_EQ(std::get<std::string>(params.value("value_loss")), "l1");
  EXPECT_DOUBLE_EQ(params.number("log_interval"), 100);
  for (const auto& spec : entry.paramSpecs()) EXPECT_FALSE(spec.help.empty()) << spec.key;
}

}  // namespace
}  // namespace dojo::rl
