// REINFORCE on the L maze: learning better than random, exact resume.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/reinforce/reinforce_algorithm.h"
#include "tests/integration/rl/maze_learning.h"

namespace dojo::rl {
namespace {

using maze_testing::lMazeBehaviour;
using maze_testing::makeLMaze;
using maze_testing::trainAndCountReaches;

ReinforceConfig mazeConfig() {
  ReinforceConfig config;
  config.netArch = {32};
  config.learningRate = 3e-3;
  config.weightDecay = 0.0;
  config.gamma = 0.95;
  return config;
}

TEST(Reinforce, LearnsTheLMazeBetterThanRandom) {
  const long long randomReaches = maze_testing::randomLMazeReaches(5);
  auto env = makeLMaze(1);
  ReinforceAlgorithm algo(mazeConfig(), env->behaviour(0), 5);
  const long long reaches = trainAndCountReaches(*env, algo, 30000, 10000);
  EXPECT_GT(reaches, 8 * randomReaches) << "random " << randomReaches;
}

TEST(Reinforce, ResumesExactlyMidEpisode) {
  maze_testing::expectExactResume(
      [] { return std::make_unique<ReinforceAlgorithm>(mazeConfig(), lMazeBehaviour(2), 13); }, 2, 1500, 1500);
}

}  // namespace
}  // namespace dojo::rl
