#include "core/env/env_factory.h"

#include "core/env/discretized_action_env.h"
#include "core/env/pixel_preprocessing.h"
#include "core/env/reward_edit_env.h"
#include "core/env/time_limit_env.h"
#include "core/env/vec_env.h"

namespace dojo::core {

std::unique_ptr<Env> makeEnv(const SceneEntry& entry, const ParamSet& sceneParams, const EnvCopyWrapper& wrapCopy) {
  if (!entry.create) throw InputError({.key = "scene.id"}, "scene '" + entry.id + "' only runs as a batch env");
  auto env = entry.create(sceneParams);
  // A pixel scene's preprocessing wrappers (its PixelPreprocessing keys), inside the time limit.
  if (const auto preprocessing = pixelPreprocessingOf(sceneParams))
    env = applyPixelPreprocessing(std::move(env), *preprocessing);
  // The caller's wrapper (observation: encoder) sees the preprocessed observation.
  if (wrapCopy) env = wrapCopy(std::move(env));
  // The time limit lives in the pipeline, so scenes stay time-unaware.
  if (sceneParams.has("max_episode_steps")) {
    const auto limit = static_cast<long long>(sceneParams.number("max_episode_steps"));
    if (limit > 0) env = std::make_unique<TimeLimitEnv>(std::move(env), limit);
  }
  return env;
}

std::unique_ptr<AgentBatchEnv> makeAgentBatchEnv(const SceneEntry& entry, const ParamSet& sceneParams,
                                                 const Eigen::VectorXd& rewardWeights, int numEnvs,
                                                 const NormalizeOptions& normalize, const RewardEdits& edits,
                                                 const std::string& behaviourName,
                                                 const ActionDiscretization& discretization,
                                                 const EnvCopyWrapper& wrapCopy) {
  if (numEnvs < 1) throw InputError({.key = "trainer.n_envs"}, "must be at least 1, got " + std::to_string(numEnvs));

  // Copies of a single-agent scene, or the scene's own batch env.
  std::unique_ptr<AgentBatchEnv> env;
  if (entry.createBatch) {
    if (wrapCopy)
      throw InputError({.key = "trainer.observation"},
                       "scene '" + entry.id + "' builds its own batch env; its copies cannot be wrapped");
    env = entry.createBatch(sceneParams, numEnvs);
    // A scene's own batch env names its behaviours; a given name must be that one behaviour's.
    if (!behaviourName.empty() && (env->numBehaviours() != 1 || env->behaviour(0).name != behaviourName))
      throw InputError({.key = "trainer.behaviour_name"},
                       "scene '" + entry.id + "' names its own behaviours; leave behaviour_name empty");
  } else {
    std::vector<std::unique_ptr<Env>> copies;
    copies.reserve(static_cast<std::size_t>(numEnvs));
    for (int i = 0; i < numEnvs; ++i) copies.push_back(makeEnv(entry, sceneParams, wrapCopy));
    env = behaviourName.empty() ? std::make_unique<VecEnv>(std::move(copies))
                                : std::make_unique<VecEnv>(std::move(copies), behaviourName);
  }

  // The learner acts in discrete pads of the scene's Box actions when the run asks for it.
  if (discretization.active()) env = std::make_unique<DiscretizedActionEnv>(std::move(env), discretization);

  // The run's reward weights, on every behaviour.
  if (rewardWeights.size() > 0)
    for (int b = 0; b < env->numBehaviours(); ++b) env->setRewardWeights(b, rewardWeights);

  // Reward edits see the scene's weighted reward; the normalizer sees the edited one.
  if (edits.active()) env = std::make_unique<RewardEditEnv>(std::move(env), edits);
  if (normalize.observation || normalize.reward) env = std::make_unique<VecNormalize>(std::move(env), normalize);
  return env;
}

}  // namespace dojo::core
