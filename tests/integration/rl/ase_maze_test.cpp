// ASE and ASE-ACE on the L maze: learning better than random, exact resume, interval means.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/ase/ase_algorithm.h"
#include "tests/integration/rl/maze_learning.h"

namespace dojo::rl {
namespace {

using maze_testing::lMazeBehaviour;
using maze_testing::makeLMaze;
using maze_testing::trainAndCountReaches;

TEST(Ase, LearnsTheLMazeBetterThanRandom) {
  const long long randomReaches = maze_testing::randomLMazeReaches(3);
  AseConfig config;
  config.learningRate = 0.05;
  auto env = makeLMaze(1);
  AseAlgorithm ase(config, env->behaviour(0), 3);
  const long long aseReaches = trainAndCountReaches(*env, ase, 30000, 10000);
  EXPECT_GT(aseReaches, 3 * randomReaches) << "random " << randomReaches;
}

TEST(AseAce, LearnsTheLMazeBetterThanRandom) {
  const long long randomReaches = maze_testing::randomLMazeReaches(4);
  AseConfig config;
  config.learningRate = 0.05;
  config.adaptiveCritic = true;
  auto env = makeLMaze(1);
  AseAlgorithm ase(config, env->behaviour(0), 4);
  const long long aceReaches = trainAndCountReaches(*env, ase, 30000, 10000);
  EXPECT_GT(aceReaches, 5 * randomReaches) << "random " << randomReaches;
}

TEST(Ase, ResumesExactlyAndRefusesTruncatedState) {
  for (bool critic : {false, true}) {
    maze_testing::expectExactResume(
        [critic] {
          AseConfig config;
          config.learningRate = 0.05;
          config.adaptiveCritic = critic;
          return std::make_unique<AseAlgorithm>(config, lMazeBehaviour(2), 11);
        },
        2, 550, 500);
  }
}

TEST(Ase, ReportsIntervalMeansOfThePerStepStatistics) {
  // The same learner reporting every step and every 4 steps: learning is identical, and each
  // 4-step row holds the means of the four 1-step rows.
  AseConfig config;
  config.learningRate = 0.05;
  config.adaptiveCritic = true;
  config.logInterval = 1;
  AseAlgorithm every(config, lMazeBehaviour(2), 8);
  config.logInterval = 4;
  AseAlgorithm fourth(config, lMazeBehaviour(2), 8);
  auto envA = makeLMaze(2), envB = makeLMaze(2);
  double reinforcement = 0.0, value = 0.0;
  int rows = 0;
  for (long long s = 1; s <= 400; ++s) {
    every.act(envA->batch(0).observations, envA->batch(0).actions);
    fourth.act(envB->batch(0).observations, envB->batch(0).actions);
    ASSERT_EQ(envA->batch(0).actions, envB->batch(0).actions);
    envA->step();
    envB->step();
    every.observe(envA->batch(0), {s, 400});
    fourth.observe(envB->batch(0), {s, 400});
    ASSERT_TRUE(every.wantsUpdate());
    const UpdateStats one = every.update({s, 400});
    reinforcement += one[0].second;
    value += one[1].second;
    ASSERT_EQ(fourth.wantsUpdate(), s % 4 == 0) << s;
    if (s % 4 != 0) continue;
    const UpdateStats four = fourth.update({s, 400});
    EXPECT_NEAR(four[0].second, reinforcement / 4.0, 1e-9);
    EXPECT_NEAR(four[1].second, value / 4.0, 1e-9);
    EXPECT_EQ(four[2].second, one[2].second);  // weight norm now
    EXPECT_EQ(four[3].second, static_cast<double>(s));
    reinforcement = value = 0.0;
    ++rows;
  }
  EXPECT_EQ(rows, 100);
  EXPECT_EQ(every.weights(), fourth.weights());
}

}  // namespace
}  // namespace dojo::rl
