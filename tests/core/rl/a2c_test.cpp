// A2C with an online critic: critic and actor steps against hand-computed values, learning the
// L maze, exact resume.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/a2c/a2c_algorithm.h"
#include "tests/core/rl/maze_learning.h"

namespace dojo::rl {
namespace {

using maze_testing::lMazeBehaviour;
using maze_testing::makeLMaze;
using maze_testing::stepBatch;
using maze_testing::tinyBehaviour;
using maze_testing::trainAndCountReaches;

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

A2cConfig mazeConfig() {
  A2cConfig config;
  config.netArch = {32};
  config.learningRate = 3e-3;
  config.weightDecay = 0.0;
  config.gamma = 0.95;
  config.valueLoss = ValueLoss::Mse;
  return config;
}

TEST(A2c, LearnsTheLMazeBetterThanRandom) {
  const long long randomReaches = maze_testing::randomLMazeReaches(6);
  auto env = makeLMaze(1);
  A2cAlgorithm algo(mazeConfig(), env->behaviour(0), 6);
  const long long reaches = trainAndCountReaches(*env, algo, 30000, 10000);
  EXPECT_GT(reaches, 8 * randomReaches) << "random " << randomReaches;
}

TEST(A2c, ResumesExactlyMidEpisode) {
  maze_testing::expectExactResume([] { return std::make_unique<A2cAlgorithm>(mazeConfig(), lMazeBehaviour(2), 17); }, 2,
                                  730, 700);
}

TEST(A2c, ReportsIntervalMeansOfThePerStepStatistics) {
  // The same learner reporting every step and every 5 steps: learning is identical, and each
  // 5-step row holds the means of the five 1-step rows (policy loss over the actor steps in it).
  A2cConfig config = mazeConfig();
  config.logInterval = 1;
  A2cAlgorithm every(config, lMazeBehaviour(2), 9);
  config.logInterval = 5;
  A2cAlgorithm fifth(config, lMazeBehaviour(2), 9);
  auto envA = makeLMaze(2), envB = makeLMaze(2);
  double valueLoss = 0.0, delta = 0.0, policyLoss = 0.0;
  int actorSteps = 0, rows = 0, rowsWithActorSteps = 0;
  for (long long s = 1; s <= 1000; ++s) {
    every.act(envA->batch(0).observations, envA->batch(0).actions);
    fifth.act(envB->batch(0).observations, envB->batch(0).actions);
    ASSERT_EQ(envA->batch(0).actions, envB->batch(0).actions);
    envA->step();
    envB->step();
    every.observe(envA->batch(0), {s, 1000});
    fifth.observe(envB->batch(0), {s, 1000});
    const UpdateStats one = every.update({s, 1000});
    valueLoss += one[0].second;
    delta += one[1].second;
    if (envA->batch(0).terminated[0] || envA->batch(0).truncated[0]) {
      policyLoss += one[2].second;
      ++actorSteps;
    }
    ASSERT_EQ(fifth.wantsUpdate(), s % 5 == 0) << s;
    if (s % 5 != 0) continue;
    const UpdateStats five = fifth.update({s, 1000});
    EXPECT_NEAR(five[0].second, valueLoss / 5.0, 1e-6);
    EXPECT_NEAR(five[1].second, delta / 5.0, 1e-6);
    if (actorSteps > 0) {
      EXPECT_NEAR(five[2].second, policyLoss / actorSteps, 1e-6);
      ++rowsWithActorSteps;
    }
    EXPECT_EQ(five[4].second, static_cast<double>(s));
    valueLoss = delta = policyLoss = 0.0;
    actorSteps = 0;
    ++rows;
  }
  EXPECT_EQ(rows, 200);
  EXPECT_GT(rowsWithActorSteps, 0);
  EXPECT_EQ(every.critic().parameters(), fifth.critic().parameters());
}

TEST(A2c, RegisteredWithThePapersDefaults) {
  const auto& entry = algorithmRegistry().find("a2c", {}, "algorithm");
  const ParamSet params(entry.paramSpecs());
  EXPECT_DOUBLE_EQ(params.number("learning_rate"), 1e-3);
  EXPECT_EQ(std::get<std::string>(params.value("value_loss")), "l1");
  EXPECT_DOUBLE_EQ(params.number("log_interval"), 100);
  for (const auto& spec : entry.paramSpecs()) EXPECT_FALSE(spec.help.empty()) << spec.key;
}

}  // namespace
}  // namespace dojo::rl
