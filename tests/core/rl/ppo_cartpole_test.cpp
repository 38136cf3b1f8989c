// PPO with the CartPole preset (resources/configs/cartpole/ppo.yaml) on the real scene, driven
// by the test loop: the RL Zoo's goal is a mean evaluation return ≥ 475 over 20 episodes within
// 100,000 steps, for at least 4 of 5 seeds. Prints the returns and the training throughput.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>

#include "core/env/env_factory.h"
#include "core/env/scene_registry.h"
#include "core/rl/ppo/ppo_algorithm.h"
#include "tests/core/rl/test_envs.h"

namespace dojo::rl {
namespace {

struct Preset {
  const core::SceneEntry* scene = nullptr;
  ParamSet sceneParams;
  ParamSet algorithmParams;
  long long steps = 0;
  int nEnvs = 1;
  int evalEpisodes = 20;
};

Preset loadPreset(const std::string& file) {
  const YAML::Node root = YAML::LoadFile(file);
  Preset preset;
  preset.scene = &core::sceneRegistry().find(root["scene"]["id"].as<std::string>(), {.file = file}, "scene");
  preset.sceneParams = ParamSet(preset.scene->paramSpecs());
  preset.sceneParams.setFromYaml(root["scene"]["params"], file, "scene.params.");
  preset.algorithmParams = ParamSet(algorithmRegistry().find("ppo", {.file = file}, "algorithm").paramSpecs());
  preset.algorithmParams.setFromYaml(root["algorithm"]["params"], file, "algorithm.params.");
  preset.steps = root["trainer"]["steps"].as<long long>();
  preset.nEnvs = root["trainer"]["n_envs"].as<int>();
  preset.evalEpisodes = root["trainer"]["eval_episodes"].as<int>();
  return preset;
}

// Trains one seed; returns the evaluation return and adds the training time.
double trainSeed(const Preset& preset, std::uint64_t seed, double& seconds) {
  auto env = core::makeAgentBatchEnv(*preset.scene, preset.sceneParams, {}, preset.nEnvs);
  env->reset(seed);
  PpoAlgorithm ppo(core::configFrom<PpoConfig>(preset.algorithmParams), env->behaviour(0), seed);
  long long done = 0;
  const auto start = std::chrono::steady_clock::now();
  testing::runTraining(*env, ppo, preset.steps / preset.nEnvs, preset.steps, done);
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto eval = core::makeAgentBatchEnv(*preset.scene, preset.sceneParams, {}, 1);
  eval->reset(seed + 12345);
  return testing::evaluate(*eval, ppo, preset.evalEpisodes);
}

TEST(PpoCartPole, PresetReachesGoalSlow) {
  const Preset preset = loadPreset(std::string(DOJO_SOURCE_DIR) + "/resources/configs/cartpole/ppo.yaml");
  int solved = 0;
  double seconds = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double meanReturn = trainSeed(preset, seed, seconds);
    std::printf("[ppo cartpole] seed %llu: mean eval return %.1f over %d episodes\n",
                static_cast<unsigned long long>(seed), meanReturn, preset.evalEpisodes);
    solved += meanReturn >= 475.0 ? 1 : 0;
  }
  std::printf("[ppo cartpole] %d of 5 seeds solved; training throughput %.0f env steps/s\n", solved,
              5.0 * static_cast<double>(preset.steps) / seconds);
  EXPECT_GE(solved, 4);
}

}  // namespace
}  // namespace dojo::rl
