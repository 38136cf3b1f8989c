#pragma once
// The env pipeline: scene copies → pixel preprocessing → time limit → VecEnv → reward edits →
// normalizer, as the trainer and evaluator use it.

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/env/action_discretization.h"
#include "core/env/agent_batch_env.h"
#include "core/env/reward_edits.h"
#include "core/env/scene_registry.h"
#include "core/env/vec_normalize.h"
#include "core/params/param_set.h"

namespace dojo::core {

/// Wraps one scene copy after its pixel preprocessing and inside its time limit (the frozen encoder
/// of `trainer.observation: encoder`, core/train/encoder_observation.h); empty: no wrapper.
using EnvCopyWrapper = std::function<std::unique_ptr<Env>(std::unique_ptr<Env>)>;

/// Builds what a run steps: `numEnvs` ≥ 1 copies from entry.create (each wrapped in a TimeLimitEnv
/// when `sceneParams` has `max_episode_steps` > 0) joined in a VecEnv, or entry.createBatch when
/// the scene provides it; then sets `rewardWeights` on every behaviour (empty: the scene's
/// defaults), adds a RewardEditEnv when `edits` change anything and a VecNormalize outermost when
/// `normalize` asks for observation or reward normalization. A non-empty `behaviourName` names the
/// VecEnv's behaviour (a scene with its own batch env names its behaviours itself, and then refuses
/// any other name than its single behaviour's). An active `discretization` puts a
/// DiscretizedActionEnv right over the scene's batch. `wrapCopy` wraps every copy (a scene with its
/// own batch env refuses it). Throws InputError for a bad count, weights, edits, name or discretization.
std::unique_ptr<AgentBatchEnv> makeAgentBatchEnv(const SceneEntry& entry, const ParamSet& sceneParams,
                                                 const Eigen::VectorXd& rewardWeights, int numEnvs,
                                                 const NormalizeOptions& normalize = {}, const RewardEdits& edits = {},
                                                 const std::string& behaviourName = "",
                                                 const ActionDiscretization& discretization = {},
                                                 const EnvCopyWrapper& wrapCopy = {});

/// One single-agent env of a scene with its pixel preprocessing (PixelPreprocessing keys among the
/// scene's parameters), then `wrapCopy` (when set), and its time limit applied (for tools that step
/// one copy).
std::unique_ptr<Env> makeEnv(const SceneEntry& entry, const ParamSet& sceneParams, const EnvCopyWrapper& wrapCopy = {});

}  // namespace dojo::core
