#pragma once
// The scene registry type: the list of scenes the CLI, dialogs and tests enumerate.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/registry.h"
#include "core/env/agent_batch_env.h"
#include "core/env/curriculum_param.h"
#include "core/env/env.h"

namespace dojo::core {

/// One registered scene.
struct SceneEntry {
  /// Stable snake_case id, as in `--scene cartpole`.
  std::string id;
  /// Human name.
  std::string displayName;
  /// One or two sentences: what the scene is and what it reproduces.
  std::string description;
  /// The scene's parameters (including `max_episode_steps` when it has a time limit).
  std::function<std::vector<ParamSpec>()> paramSpecs;
  /// Creates one single-agent env (the time limit is applied by the env pipeline, not here).
  std::function<std::unique_ptr<Env>(const ParamSet& params)> create;
  /// Optional: scenes with several behaviours or a shared world create their batch env directly.
  std::function<std::unique_ptr<AgentBatchEnv>(const ParamSet& params, int numAgents)> createBatch;
  /// Algorithm id of the preset used when none is given.
  std::string defaultAlgorithm;
  /// False when every seed gives the same first observation by design (the maze's fixed start);
  /// the contract test then skips its "different seeds differ" checks.
  bool resetDependsOnSeed = true;
  /// Optional: the scene parameters a curriculum moves from λ = 0 to λ = 1 (core/env/curriculum_param.h);
  /// with `trainer.curriculum.enabled` the trainer raises λ as the agents succeed.
  std::vector<CurriculumParam> curriculum;
};

/// The scenes a program offers; app/ and the tests fill one with scenes::registerAll
/// (scenes/all_scenes.h) and pass it down inside a core::Catalog (core/train/catalog.h).
using SceneRegistry = Registry<SceneEntry>;

}  // namespace dojo::core
