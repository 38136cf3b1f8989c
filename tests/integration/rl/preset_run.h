#pragma once
// Preset runs of the off-policy learners on the real scenes: train a resources/configs preset with
// the minimal loop of offpolicy_test_envs.h and evaluate it on the way.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/env/env_factory.h"
#include "core/rl/common/algorithm.h"
#include "tests/support/test_catalog.h"

namespace dojo::rl::offpolicy_testing {

/// What a preset run on a real scene measured.
struct PresetRun {
  /// Mean deterministic return at each evaluation point, with the env steps it was taken at.
  std::vector<std::pair<long long, double>> evaluations;
  /// Wall-clock seconds of the training loop (evaluations excluded).
  double trainSeconds = 0.0;
  /// Update phases run.
  long long updates = 0;
};

/// Mean return of `episodes` episodes of predict() on one fresh env of the scene reset with `seed`.
inline double evaluateOnScene(const core::SceneEntry& scene, const core::ParamSet& sceneParams, Algorithm& algo,
                              int episodes, std::uint64_t seed) {
  auto env = core::makeAgentBatchEnv(scene, sceneParams, Eigen::VectorXd(), 1);
  env->reset(seed);
  core::AgentBatch& batch = env->batch(0);
  double total = 0.0;
  int done = 0;
  while (done < episodes) {
    algo.predict(batch.observations, batch.actions);
    env->step();
    for (const auto& episode : batch.finishedEpisodes)
      if (done < episodes) {
        total += episode.episodeReturn;
        ++done;
      }
  }
  return total / episodes;
}

/// Trains the preset resources/configs/<scene>/<algo>.yaml (scene and algorithm params, n_envs)
/// for `steps` env steps with `seed`, with `overrides` applied to the algorithm params, and
/// evaluates `evalEpisodes` deterministic episodes every `evalEvery` steps and at the end.
inline PresetRun runPreset(const std::string& sceneId, const std::string& algoId, std::uint64_t seed, long long steps,
                           long long evalEvery, int evalEpisodes,
                           const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  const std::string file = std::string(DOJO_SOURCE_DIR) + "/resources/configs/" + sceneId + "/" + algoId + ".yaml";
  const YAML::Node root = YAML::LoadFile(file);
  const auto& scene = core::testing::catalog().scenes.find(sceneId, {file}, "scene");
  const auto& entry = core::testing::catalog().algorithms.find(algoId, {file}, "algorithm");
  core::ParamSet sceneParams(scene.paramSpecs());
  sceneParams.setFromYaml(root["scene"]["params"], file, "scene.params.");
  core::ParamSet params(entry.paramSpecs());
  params.setFromYaml(root["algorithm"]["params"], file, "algorithm.params.");
  for (const auto& [key, value] : overrides) params.setFromText(key, value);
  const int numEnvs = root["trainer"]["n_envs"] ? root["trainer"]["n_envs"].as<int>() : 1;

  auto env = core::makeAgentBatchEnv(scene, sceneParams, Eigen::VectorXd(), numEnvs);
  env->reset(seed);
  auto algo = entry.create(params, env->behaviour(0), seed);
  core::AgentBatch& batch = env->batch(0);
  PresetRun run;
  TrainingProgress progress{0, steps};
  long long nextEval = evalEvery;
  double seconds = 0.0;
  while (progress.steps < steps) {
    const auto start = std::chrono::steady_clock::now();
    algo->act(batch.observations, batch.actions);
    env->step();
    progress.steps += numEnvs;
    algo->observe(batch, progress);
    if (algo->wantsUpdate()) {
      algo->update(progress);
      ++run.updates;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress.steps >= nextEval || progress.steps >= steps) {
      run.evaluations.emplace_back(progress.steps,
                                   evaluateOnScene(scene, sceneParams, *algo, evalEpisodes, 1000 + seed));
      nextEval += evalEvery;
    }
  }
  run.trainSeconds = seconds;
  return run;
}

/// The seeds a preset test runs: 1..N with N from the environment variable DOJO_PRESET_SEEDS
/// (default `defaultCount`), so the full multi-seed check can be run by hand.
inline std::vector<std::uint64_t> presetSeeds(int defaultCount) {
  int count = defaultCount;
  if (const char* text = std::getenv("DOJO_PRESET_SEEDS")) count = std::max(1, std::atoi(text));
  std::vector<std::uint64_t> seeds;
  for (int i = 1; i <= count; ++i) seeds.push_back(static_cast<std::uint64_t>(i));
  return seeds;
}

}  // namespace dojo::rl::offpolicy_testing
