// PPO with its preset configs on the real scenes, driven by the test loop (not the session), for
// five seeds each; prints every seed's evaluation return and the training throughput.
//  - cartpole/ppo.yaml: mean evaluation return ≥ 475 over 20 episodes after 100,000 steps, for
//    at least 4 of 5 seeds (the RL Zoo's goal).
//  - pendulum/ppo.yaml: mean evaluation return ≥ −250 over 10 episodes after 100,000 steps, for
//    at least 4 of 5 seeds.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "core/env/env_factory.h"
#include "core/env/scene_registry.h"
#include "core/rl/ppo/ppo_algorithm.h"
#include "tests/core/rl/test_envs.h"
#include "tests/support/test_catalog.h"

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
  preset.scene = &core::testing::catalog().scenes.find(root["scene"]["id"].as<std::string>(), {.file = file}, "scene");
  preset.sceneParams = ParamSet(preset.scene->paramSpecs());
  preset.sceneParams.setFromYaml(root["scene"]["params"], file, "scene.params.");
  preset.algorithmParams =
      ParamSet(core::testing::catalog().algorithms.find("ppo", {.file = file}, "algorithm").paramSpecs());
  preset.algorithmParams.setFromYaml(root["algorithm"]["params"], file, "algorithm.params.");
  preset.steps = root["trainer"]["steps"].as<long long>();
  preset.nEnvs = root["trainer"]["n_envs"].as<int>();
  preset.evalEpisodes = root["trainer"]["eval_episodes"].as<int>();
  return preset;
}

// Trains one seed; returns the evaluation return and adds the training wall and CPU time.
double trainSeed(const Preset& preset, std::uint64_t seed, double& seconds, double& cpuSeconds) {
  auto env = core::makeAgentBatchEnv(*preset.scene, preset.sceneParams, {}, preset.nEnvs);
  env->reset(seed);
  PpoAlgorithm ppo(core::configFrom<PpoConfig>(preset.algorithmParams), env->behaviour(0), seed);
  long long done = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  testing::runTraining(*env, ppo, preset.steps / preset.nEnvs, preset.steps, done);
  cpuSeconds += static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto eval = core::makeAgentBatchEnv(*preset.scene, preset.sceneParams, {}, 1);
  eval->reset(seed + 12345);
  return testing::evaluate(*eval, ppo, preset.evalEpisodes);
}

// Trains five seeds of a preset; returns how many reached `goal`.
int solvedSeeds(const std::string& name, double goal) {
  const Preset preset = loadPreset(std::string(DOJO_SOURCE_DIR) + "/resources/configs/" + name + "/ppo.yaml");
  int solved = 0;
  double seconds = 0.0, cpuSeconds = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double meanReturn = trainSeed(preset, seed, seconds, cpuSeconds);
    std::printf("[ppo %s] seed %llu: mean eval return %.1f over %d episodes\n", name.c_str(),
                static_cast<unsigned long long>(seed), meanReturn, preset.evalEpisodes);
    solved += meanReturn >= goal ? 1 : 0;
  }
  const double steps = 5.0 * static_cast<double>(preset.steps);
  std::printf("[ppo %s] %d of 5 seeds reached %.0f; training %.0f env steps/s wall, %.0f per CPU second\n",
              name.c_str(), solved, goal, steps / seconds, steps / cpuSeconds);
  return solved;
}

TEST(PpoPresets, CartPoleReachesGoalSlow) { EXPECT_GE(solvedSeeds("cartpole", 475.0), 4); }

TEST(PpoPresets, PendulumReachesGoalSlow) { EXPECT_GE(solvedSeeds("pendulum", -250.0), 4); }

}  // namespace
}  // namespace dojo::rl
