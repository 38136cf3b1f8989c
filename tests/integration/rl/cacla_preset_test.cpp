// CaclaAlgorithm with the preset resources/configs/pendulum/cacla.yaml on the real pendulum scene.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "core/env/env_factory.h"
#include "core/rl/cacla/cacla_algorithm.h"
#include "tests/core/rl/test_envs.h"
#include "tests/support/test_catalog.h"

namespace dojo::rl {
namespace {

// The preset resources/configs/pendulum/cacla.yaml loads with CACLA's specs and trains on the real
// scene with its normalization; the run stays finite (the preset does not claim to solve it).
double pendulumPresetReturn(long long steps, std::uint64_t seed) {
  const std::string file = std::string(DOJO_SOURCE_DIR) + "/resources/configs/pendulum/cacla.yaml";
  const YAML::Node root = YAML::LoadFile(file);
  EXPECT_EQ(root["algorithm"]["id"].as<std::string>(), "cacla");
  const auto& scene =
      core::testing::catalog().scenes.find(root["scene"]["id"].as<std::string>(), {.file = file}, "scene");
  core::ParamSet sceneParams(scene.paramSpecs());
  sceneParams.setFromYaml(root["scene"]["params"], file, "scene.params.");
  core::ParamSet params(core::testing::catalog().algorithms.find("cacla", {.file = file}, "algorithm").paramSpecs());
  params.setFromYaml(root["algorithm"]["params"], file, "algorithm.params.");
  const CaclaConfig config = core::configFrom<CaclaConfig>(params);
  core::NormalizeOptions normalize;
  normalize.observation = root["trainer"]["normalize_observation"].as<bool>();
  normalize.reward = root["trainer"]["normalize_reward"].as<bool>();
  normalize.gamma = config.gamma;
  const auto& weightsNode = root["reward"]["weights"];
  Eigen::VectorXd weights(3);
  weights << weightsNode["angle"].as<double>(), weightsNode["velocity"].as<double>(),
      weightsNode["torque"].as<double>();
  auto env = core::makeAgentBatchEnv(scene, sceneParams, weights, root["trainer"]["n_envs"].as<int>(), normalize);
  env->reset(seed);
  CaclaAlgorithm algo(config, env->behaviour(0), seed);
  // Train, then report the raw (unnormalized) return of the episodes of the last 2,000 steps.
  long long done = 0;
  testing::runTraining(*env, algo, steps - 2000, steps, done);
  const auto result = testing::runTraining(*env, algo, 2000, steps, done);
  EXPECT_GT(result.updates, 0);
  for (const auto& [key, value] : result.lastUpdate) EXPECT_TRUE(std::isfinite(value)) << key;
  EXPECT_TRUE(algo.actor().parameters().allFinite());
  EXPECT_TRUE(algo.critic().parameters().allFinite());
  EXPECT_EQ(result.episodes, 10);
  return result.meanReturn;
}

TEST(CaclaAlgorithm, PendulumPresetRuns) {
  const double meanReturn = pendulumPresetReturn(4000, 1);
  EXPECT_TRUE(std::isfinite(meanReturn));
  EXPECT_LT(meanReturn, 0.0);
}

// By hand: the preset's full 100,000 steps for three seeds, printing the final training returns.
TEST(CaclaAlgorithm, DISABLED_PendulumPresetFullRun) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    std::printf("[cacla pendulum] seed %llu: mean return of the last 10 training episodes %.1f\n",
                static_cast<unsigned long long>(seed), pendulumPresetReturn(100000, seed));
}

}  // namespace
}  // namespace dojo::rl
