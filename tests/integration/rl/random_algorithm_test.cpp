// The control learners: uniform random actions, the wall heuristic, their parameters and state.
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "core/rl/random/random_algorithm.h"
#include "tests/integration/rl/maze_learning.h"
#include "tests/support/test_catalog.h"

namespace dojo::rl {
namespace {

using maze_testing::lMazeBehaviour;
using maze_testing::makeLMaze;
using maze_testing::trainAndCountReaches;

TEST(RandomAlgorithm, DrawsEveryActionUniformly) {
  RandomAlgorithm random(lMazeBehaviour(1), 3);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(8, 1), actions;
  std::array<int, 4> counts{};
  for (int i = 0; i < 8000; ++i) {
    random.act(obs, actions);
    ++counts[static_cast<std::size_t>(actions(0, 0))];
  }
  for (int c : counts) EXPECT_NEAR(c, 2000, 200);
  EXPECT_FALSE(random.wantsUpdate());
}

TEST(RandomWallAware, PicksOnlyOpenActions) {
  RandomWallAwareAlgorithm heuristic(RandomWallAwareConfig{}, lMazeBehaviour(1), 1);
  // Frame 0: up (1) and left (3) blocked, down (6) and right (4) open.
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(8, 2), actions;
  obs(1, 0) = 1.0f;
  obs(3, 0) = 1.0f;
  // Second agent: everything blocked, so any action may come.
  obs.col(1).setOnes();
  std::array<int, 4> counts{}, blockedCounts{};
  for (int i = 0; i < 4000; ++i) {
    heuristic.act(obs, actions);
    ++counts[static_cast<std::size_t>(actions(0, 0))];
    ++blockedCounts[static_cast<std::size_t>(actions(0, 1))];
  }
  EXPECT_EQ(counts[0], 0);  // up
  EXPECT_EQ(counts[2], 0);  // left
  EXPECT_NEAR(counts[1], 2000, 200);
  EXPECT_NEAR(counts[3], 2000, 200);
  for (int c : blockedCounts) EXPECT_GT(c, 800);
}

TEST(RandomWallAware, NeverBumpsIntoAWallOfTheMaze) {
  scenes::MazeEnv env({.frameStack = 3});
  RandomWallAwareAlgorithm heuristic(RandomWallAwareConfig{}, maze_testing::lMazeBehaviour(3), 4);
  Eigen::VectorXf obs;
  env.reset(1, obs);
  core::StepResult r;
  Eigen::MatrixXf actions;
  for (int i = 0; i < 5000; ++i) {
    const scenes::MazeCell before = env.robot();
    heuristic.act(obs, actions);
    env.step(actions.col(0), r);
    ASSERT_FALSE(env.robot() == before) << "bumped at step " << i;
    obs = r.observation;
    if (r.terminated) env.reset(std::nullopt, obs);
  }
}

TEST(RandomWallAware, RefusesIndicesThatDoNotFit) {
  RandomWallAwareConfig config;
  config.blockedIndex = {1, 6, 3};
  EXPECT_THROW(RandomWallAwareAlgorithm(config, lMazeBehaviour(1), 1), core::InputError);
  config.blockedIndex = {1, 6, 3, 8};
  EXPECT_THROW(RandomWallAwareAlgorithm(config, lMazeBehaviour(1), 1), core::InputError);
  EXPECT_NO_THROW(RandomWallAwareAlgorithm(config, lMazeBehaviour(2), 1));
}

TEST(RandomWallAware, ReachesTheGoalMoreOftenThanRandom) {
  auto envA = makeLMaze(1), envB = makeLMaze(1);
  RandomAlgorithm random(envA->behaviour(0), 2);
  RandomWallAwareAlgorithm heuristic(RandomWallAwareConfig{}, envB->behaviour(0), 2);
  const long long randomReaches = trainAndCountReaches(*envA, random, 40000, 40000);
  const long long heuristicReaches = trainAndCountReaches(*envB, heuristic, 40000, 40000);
  EXPECT_GT(randomReaches, 50);
  EXPECT_GT(heuristicReaches, randomReaches * 3 / 2) << randomReaches;
}

TEST(RandomControls, ResumeExactly) {
  maze_testing::expectExactResume([] { return std::make_unique<RandomAlgorithm>(lMazeBehaviour(2), 7); }, 2, 300, 300);
  maze_testing::expectExactResume(
      [] { return std::make_unique<RandomWallAwareAlgorithm>(RandomWallAwareConfig{}, lMazeBehaviour(2), 7); }, 2, 300,
      300);
}

TEST(RandomControls, Registered) {
  for (const char* id : {"random", "random_wall_aware"}) {
    const auto& entry = core::testing::catalog().algorithms.find(id, {}, "algorithm");
    auto algo = entry.create(ParamSet(entry.paramSpecs()), lMazeBehaviour(1), 1);
    EXPECT_TRUE(algo != nullptr) << id;
  }
}

}  // namespace
}  // namespace dojo::rl
