// A2C with an online critic on the L maze: learning better than random, exact resume, interval means.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/a2c/a2c_algorithm.h"
#include "tests/integration/rl/maze_learning.h"

namespace dojo::rl {
namespace {

using maze_testing::lMazeBehaviour;
using maze_testing::makeLMaze;
using maze_testing::trainAndCountReaches;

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

}  // namespace
}  // namespace dojo::rl
