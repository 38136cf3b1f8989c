#pragma once
// The catalog of the core/train tests: a tiny test scene instead of scenes/, and every algorithm,
// so test_core_train links nothing but core libraries.

#include <memory>

#include "core/rl/register_algorithms.h"
#include "core/train/catalog.h"
#include "tests/core/env/test_envs.h"
#include "tests/core/train/camera_test_scene.h"
#include "tests/core/train/curriculum_test_scene.h"

namespace dojo::core::testing {

/// Registers "counting": one CountingEnv (Box observations and actions, episodes of
/// `episode_length` steps, reward terms `action` and `one`), default algorithm PPO.
inline void registerCountingScene(SceneRegistry& registry) {
  registry.add({.id = "counting",
                .displayName = "Counting (test)",
                .description = "A tiny deterministic test env: it counts steps and rewards the action.",
                .paramSpecs = [] { return CountingEnv::specs(); },
                .create = [](const ParamSet& params) -> std::unique_ptr<Env> {
                  return std::make_unique<CountingEnv>(static_cast<int>(params.number("episode_length")));
                },
                .createBatch = {},
                .defaultAlgorithm = "ppo"});
}

/// The test scenes (counting, curriculum_counting, camera_counting) and every algorithm, filled on first use and kept
/// for the whole test program.
inline const Catalog& testSceneCatalog() {
  static const Catalog filled = [] {
    Catalog c;
    registerCountingScene(c.scenes);
    registerCurriculumCountingScene(c.scenes);
    registerCameraCountingScene(c.scenes);
    rl::registerAll(c.algorithms);
    return c;
  }();
  return filled;
}

}  // namespace dojo::core::testing
