// DQN in the maze experiment's configurations: BatchNorm + AdamW 2-layer, the linear 1-layer
// variant, the ε ramp over a fixed number of steps, learning the L maze, and the maze presets.
#include <gtest/gtest.h>

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/env/env_factory.h"
#include "core/rl/dqn/dqn_algorithm.h"
#include "core/rl/random/random_algorithm.h"
#include "tests/integration/rl/maze_learning.h"
#include "tests/support/test_catalog.h"

namespace dojo::rl {
namespace {

using maze_testing::lMazeBehaviour;
using maze_testing::makeLMaze;
using maze_testing::trainAndCountReaches;

DqnConfig mazeConfig() {
  DqnConfig config;
  config.learningRate = 1e-3;
  config.weightDecay = 0.01;
  config.optimizer = nn::OptimizerOptions::Kind::AdamW;
  config.netArch = {32};
  config.normalization = nn::Normalization::BatchNorm;
  config.bufferSize = 5000;
  config.batchSize = 32;
  config.learningStarts = 64;
  config.trainFreq = 1;
  config.targetUpdateInterval = 1;
  config.explorationSteps = 4000;
  config.maxGradNorm = 0.0;
  config.gamma = 0.95;
  return config;
}

TEST(DqnMaze, ExplorationStepsSetTheRampIndependentlyOfTheRunLength) {
  DqnConfig config = mazeConfig();
  config.explorationSteps = 100;
  auto env = makeLMaze(1);
  DqnAlgorithm algo(config, env->behaviour(0), 1);
  core::AgentBatch& batch = env->batch(0);
  for (long long s = 1; s <= 150; ++s) {
    algo.act(batch.observations, batch.actions);
    env->step();
    algo.observe(batch, {s, 1000000});
    if (s == 50) {
      EXPECT_NEAR(algo.explorationRate(), 1.0 - 0.5 * 0.95, 1e-9);
    }
    if (algo.wantsUpdate()) algo.update({s, 1000000});
  }
  EXPECT_NEAR(algo.explorationRate(), 0.05, 1e-12);
}

TEST(DqnMaze, OneLayerVariantIsALinearQFunction) {
  DqnConfig config = mazeConfig();
  config.netArch = {};
  config.normalization = nn::Normalization::None;
  DqnAlgorithm algo(config, lMazeBehaviour(20), 1);
  // 160 inputs × 4 actions + 4 biases.
  EXPECT_EQ(algo.qNetwork().parameters().size(), 160 * 4 + 4);
  auto env = makeLMaze(20);
  trainAndCountReaches(*env, algo, 300, 0);
  EXPECT_GT(algo.scheduleValues().size(), 0u);
}

TEST(DqnMaze, TwoLayerBatchNormLearnsTheLMazeBetterThanTheWallHeuristic) {
  auto heuristicEnv = makeLMaze(2);
  RandomWallAwareAlgorithm heuristic(RandomWallAwareConfig{}, heuristicEnv->behaviour(0), 8);
  const long long heuristicReaches = trainAndCountReaches(*heuristicEnv, heuristic, 12000, 4000);
  auto env = makeLMaze(2);
  DqnAlgorithm algo(mazeConfig(), env->behaviour(0), 8);
  const long long reaches = trainAndCountReaches(*env, algo, 12000, 4000);
  EXPECT_GT(reaches, 4 * heuristicReaches) << "heuristic " << heuristicReaches;
}

TEST(DqnMaze, ResumesExactly) {
  maze_testing::expectExactResume([] { return std::make_unique<DqnAlgorithm>(mazeConfig(), lMazeBehaviour(2), 3); }, 2,
                                  400, 300);
}

// Every maze preset loads with its scene's and algorithm's specs and runs a few hundred steps.
TEST(MazePresets, LoadAndRun) {
  const std::filesystem::path dir = std::filesystem::path(DOJO_SOURCE_DIR) / "resources/configs/maze";
  int presets = 0;
  for (const char* name : {"dqn", "dqn_1layer", "reinforce", "reinforce_1layer", "a2c", "a2c_1layer", "ase", "ase_ace",
                           "ase_original_code", "ase_ace_original_code", "random", "random_wall_aware"}) {
    const std::string file = (dir / (std::string(name) + ".yaml")).string();
    const YAML::Node root = YAML::LoadFile(file);
    const auto& scene = core::testing::catalog().scenes.find(root["scene"]["id"].as<std::string>(), {file}, "scene");
    const auto& entry =
        core::testing::catalog().algorithms.find(root["algorithm"]["id"].as<std::string>(), {file}, "algorithm");
    core::ParamSet sceneParams(scene.paramSpecs());
    sceneParams.setFromYaml(root["scene"]["params"], file, "scene.params.");
    // Maze paths are relative to the repository root.
    sceneParams.set("maze_file",
                    std::string(DOJO_SOURCE_DIR) + "/" + std::get<std::string>(sceneParams.value("maze_file")));
    core::ParamSet params(entry.paramSpecs());
    params.setFromYaml(root["algorithm"]["params"], file, "algorithm.params.");
    EXPECT_EQ(root["trainer"]["steps"].as<long long>(), 300000) << name;
    auto env = core::makeAgentBatchEnv(scene, sceneParams, Eigen::VectorXd(), 1);
    env->reset(1);
    auto algo = entry.create(params, env->behaviour(0), 1);
    trainAndCountReaches(*env, *algo, 300, 0, 300000);
    ++presets;
  }
  EXPECT_EQ(presets, 12);
}

}  // namespace
}  // namespace dojo::rl
