#pragma once
// Builds the env a run steps, from its config: scene copies, time limit, normalizer, reward weights.

#include <memory>

#include "core/env/agent_batch_env.h"
#include "core/env/vec_normalize.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// The normalizer settings of a run (trainer section); the return discount is the algorithm's
/// `gamma` when it has one, as the RL Zoo does, else 0.99.
NormalizeOptions normalizeOptionsOf(const RunConfig& config);

/// A fresh env for `config`: trainer.n_envs copies of the scene through the env pipeline, with the
/// run's normalization and reward weights, the scene taken from `catalog`. Not reset yet. Throws
/// InputError when the scene is unknown or refuses.
std::unique_ptr<AgentBatchEnv> makeRunEnv(const Catalog& catalog, const RunConfig& config);

/// `config` with the scene's curriculum parameters at level `level` when trainer.curriculum.enabled
/// (unchanged otherwise). Throws InputError naming trainer.curriculum.enabled when the scene declares
/// no curriculum.
RunConfig configAtCurriculumLevel(const Catalog& catalog, const RunConfig& config, double level);

/// The env evaluations use: as makeRunEnv, with the curriculum (when enabled) at λ = 1, the full task,
/// and trainer.eval_set's scene parameters over the training ones.
std::unique_ptr<AgentBatchEnv> makeEvaluationEnv(const Catalog& catalog, const RunConfig& config);

/// Sets each behaviour's weights from a `reward` section (terms it lacks keep their default weight).
void applyRewardWeights(AgentBatchEnv& env, const ParamSet& reward);

}  // namespace dojo::core
