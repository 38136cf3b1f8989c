// The maze value map: random histories that the maze allows, observations as MazeEnv writes them,
// NaN walls, determinism by seed, a hand-set estimator, the learners' estimateValues(), and a
// briefly trained DQN that values the goal's neighbourhood above the far corner.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/base/binary_io.h"
#include "core/env/vec_env.h"
#include "core/rl/a2c/a2c_algorithm.h"
#include "core/rl/ase/ase_algorithm.h"
#include "core/rl/dqn/dqn_algorithm.h"
#include "scenes/maze/maze_env.h"
#include "scenes/maze/maze_value_map.h"

namespace dojo::scenes {
namespace {

// A 3 × 3 room: every free cell has its own 8-neighbour reading. S top left, G bottom right.
const char* kRoom =
    "#####\n"
    "#S..#\n"
    "#...#\n"
    "#..G#\n"
    "#####\n";

// An estimator whose value is the number of walls in the newest frame.
bool wallsAround(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  values = observations.topRows(MazeEnv::kFrameSize).colwise().sum().transpose();
  return true;
}

TEST(MazeValueMap, HistoriesAreWalksTheMazeAllows) {
  const MazeLayout maze = parseMaze(kRoom, "room");
  core::Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const auto history = randomMazeHistory(maze, {2, 2}, 6, rng);
    ASSERT_EQ(history.size(), 6u);
    EXPECT_EQ(history[0], (MazeCell{2, 2}));
    // Each step back is to a free 4-neighbour or stays put next to a wall.
    for (std::size_t j = 1; j < history.size(); ++j) {
      const MazeCell a = history[j - 1], b = history[j];
      EXPECT_FALSE(maze.isWall(b.row, b.col));
      const int distance = std::abs(a.row - b.row) + std::abs(a.col - b.col);
      EXPECT_LE(distance, 1);
    }
  }
}

TEST(MazeValueMap, ObservationMatchesTheEnvsAfterTheSameMoves) {
  // Walk the env right, right, down from S; the history (newest first) gives the same observation.
  MazeConfig config;
  config.frameStack = 4;
  config.task = MazeTask::Task1;
  const MazeLayout maze = parseMaze(kRoom, "room");
  MazeEnv env(config, maze);
  Eigen::VectorXf observation;
  env.reset(1, observation);
  core::StepResult result;
  for (int a : {3, 3, 1}) env.step(Eigen::VectorXf::Constant(1, static_cast<float>(a)), result);
  Eigen::VectorXf mine(8 * 4);
  mazeObservationOf(maze, {{2, 3}, {1, 3}, {1, 2}, {1, 1}}, mine.data());
  EXPECT_EQ(mine, result.observation);
}

TEST(MazeValueMap, WallsAreNanFreeCellsHoldTheMeanAndTheSeedFixesTheMap) {
  const MazeLayout maze = parseMaze(kRoom, "room");
  const auto map = computeMazeValueMap(maze, 3, wallsAround, {.visits = 8, .seed = 5});
  ASSERT_TRUE(map.has_value());
  ASSERT_EQ(map->height, 5);
  ASSERT_EQ(map->width, 5);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) EXPECT_EQ(std::isnan(map->at(r, c)), maze.isWall(r, c)) << r << "," << c;
  // The newest frame is the cell's own reading: corners see 5 walls, edges 3, the centre none.
  EXPECT_DOUBLE_EQ(map->at(1, 1), 5.0);
  EXPECT_DOUBLE_EQ(map->at(1, 2), 3.0);
  EXPECT_DOUBLE_EQ(map->at(2, 2), 0.0);

  // An estimator that reads the older frames: the same seed repeats the map, another changes it.
  const MazeValueEstimator oldest = [](const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
    values = observations.bottomRows(MazeEnv::kFrameSize).colwise().sum().transpose();
    return true;
  };
  const auto a = computeMazeValueMap(maze, 3, oldest, {.visits = 8, .seed = 5});
  const auto b = computeMazeValueMap(maze, 3, oldest, {.visits = 8, .seed = 5});
  const auto c = computeMazeValueMap(maze, 3, oldest, {.visits = 8, .seed = 6});
  ASSERT_TRUE(a && b && c);
  bool differs = false;
  for (std::size_t i = 0; i < a->values.size(); ++i) {
    if (std::isnan(a->values[i])) continue;
    EXPECT_EQ(a->values[i], b->values[i]);
    differs = differs || a->values[i] != c->values[i];
  }
  EXPECT_TRUE(differs);
}

TEST(MazeValueMap, NoEstimateGivesNoMap) {
  const MazeLayout maze = parseMaze(kRoom, "room");
  const MazeValueEstimator none = [](const Eigen::MatrixXf&, Eigen::VectorXf&) { return false; };
  EXPECT_FALSE(computeMazeValueMap(maze, 2, none).has_value());
}

// One agent in the room running task 1 for good.
std::unique_ptr<core::VecEnv> roomEnv(int frameStack) {
  MazeConfig config;
  config.frameStack = frameStack;
  config.task = MazeTask::Task1;
  std::vector<std::unique_ptr<core::Env>> envs;
  envs.push_back(std::make_unique<MazeEnv>(config, parseMaze(kRoom, "room")));
  auto vec = std::make_unique<core::VecEnv>(std::move(envs));
  vec->reset(1);
  return vec;
}

std::string stateOf(const rl::Algorithm& learner) {
  core::BinaryWriter out;
  learner.save(out);
  return out.bytes();
}

TEST(MazeValueMap, LearnersEstimateWithoutChangingTheirState) {
  auto env = roomEnv(2);
  const core::BehaviourInfo& behaviour = env->behaviour(0);
  const Eigen::MatrixXf observations = env->batch(0).observations.replicate(1, 3);
  Eigen::VectorXf values;

  // DQN: max over the Q-values.
  rl::DqnConfig dqnConfig;
  dqnConfig.bufferSize = 100;
  rl::DqnAlgorithm dqn(dqnConfig, behaviour, 2);
  const std::string before = stateOf(dqn);
  ASSERT_TRUE(dqn.estimateValues(observations, values));
  nn::Network q = dqn.qNetwork();
  EXPECT_NEAR(values[0], q.forward(observations.col(0)).maxCoeff(), 1e-5);
  EXPECT_EQ(values.size(), 3);
  EXPECT_EQ(stateOf(dqn), before);

  // A2C: the critic.
  rl::A2cAlgorithm a2c({}, behaviour, 2);
  const std::string a2cBefore = stateOf(a2c);
  ASSERT_TRUE(a2c.estimateValues(observations, values));
  EXPECT_NEAR(values[1], a2c.critic().forward(observations.col(1))(0, 0), 1e-5);
  EXPECT_EQ(stateOf(a2c), a2cBefore);

  // ASE: only with the adaptive critic, r = W_ACE·x.
  rl::AseAlgorithm ase({}, behaviour, 2);
  EXPECT_FALSE(ase.estimateValues(observations, values));
  rl::AseConfig aceConfig;
  aceConfig.adaptiveCritic = true;
  rl::AseAlgorithm ace(aceConfig, behaviour, 2);
  ASSERT_TRUE(ace.estimateValues(observations, values));
  EXPECT_NEAR(values[2], ace.criticWeights().dot(observations.col(2)), 1e-6);
}

TEST(MazeValueMap, TrainedDqnValuesTheGoalsNeighboursAboveTheFarCorner) {
  // A short DQN run in the room (reward 1 at G, γ = 0.9).
  auto env = roomEnv(2);
  rl::DqnConfig config;
  config.learningRate = 1e-3;
  config.netArch = {32};
  config.bufferSize = 5000;
  config.learningStarts = 100;
  config.trainFreq = 1;
  config.targetUpdateInterval = 100;
  config.explorationSteps = 1500;
  config.gamma = 0.9;
  rl::DqnAlgorithm dqn(config, env->behaviour(0), 7);
  core::AgentBatch& batch = env->batch(0);
  const long long steps = 3000;
  for (long long s = 1; s <= steps; ++s) {
    dqn.act(batch.observations, batch.actions);
    env->step();
    dqn.observe(batch, {s, steps});
    if (dqn.wantsUpdate()) dqn.update({s, steps});
  }

  const MazeLayout maze = parseMaze(kRoom, "room");
  const MazeValueEstimator estimate = [&](const Eigen::MatrixXf& o, Eigen::VectorXf& v) {
    return dqn.estimateValues(o, v);
  };
  const auto map = computeMazeValueMap(maze, 2, estimate, {.visits = 16, .seed = 1});
  ASSERT_TRUE(map.has_value());
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 3; ++c) EXPECT_TRUE(std::isfinite(map->at(r, c)));
  // G is at (3, 3); its neighbours are one move away, S four.
  SCOPED_TRACE("V(2,3) " + std::to_string(map->at(2, 3)) + " V(3,2) " + std::to_string(map->at(3, 2)) + " V(1,1) " +
               std::to_string(map->at(1, 1)));
  EXPECT_GT(map->at(2, 3), map->at(1, 1));
  EXPECT_GT(map->at(3, 2), map->at(1, 1));
}

}  // namespace
}  // namespace dojo::scenes
