#include "core/train/run_env.h"

#include "core/train/eval_scene_overrides.h"

#include "core/base/input_error.h"
#include "core/env/curriculum_param.h"
#include "core/env/env_factory.h"
#include "core/train/encoder_observation.h"

namespace dojo::core {

NormalizeOptions normalizeOptionsOf(const RunConfig& config) {
  const TrainerConfig trainer = config.trainerConfig();
  NormalizeOptions options;
  options.observation = trainer.normalizeObservation;
  options.reward = trainer.normalizeReward;
  options.clipObs = trainer.clipObs;
  options.clipReward = trainer.clipReward;
  if (config.algorithm.has("gamma")) options.gamma = config.algorithm.number("gamma");
  return options;
}

std::unique_ptr<AgentBatchEnv> makeRunEnv(const Catalog& catalog, const RunConfig& config) {
  const SceneEntry& scene = catalog.scene(config.sceneId, {"", 0, 0, "scene.id"});
  const TrainerConfig trainer = config.trainerConfig();
  // observation: encoder wraps every copy of the scene in the frozen encoder.
  auto env =
      makeAgentBatchEnv(scene, config.scene, {}, trainer.nEnvs, normalizeOptionsOf(config), trainer.rewardEdits,
                        trainer.behaviourName, trainer.actionDiscretization, observationWrapper(trainer.observation));
  applyRewardWeights(*env, config.reward);
  return env;
}

RunConfig configAtCurriculumLevel(const Catalog& catalog, const RunConfig& config, double level) {
  // Without a curriculum the scene keeps its configured parameters.
  if (!config.trainerConfig().curriculum.enabled) return config;
  const SceneEntry& scene = catalog.scene(config.sceneId, {"", 0, 0, "scene.id"});
  if (scene.curriculum.empty())
    throw InputError({"", 0, 0, "trainer.curriculum.enabled"},
                     "scene '" + scene.id + "' declares no curriculum parameters; set it to false");
  checkCurriculumDeclaration(scene.id, scene.curriculum, config.scene);
  RunConfig out = config;
  out.scene = sceneParamsAtLevel(config.scene, scene.curriculum, level);
  return out;
}

std::unique_ptr<AgentBatchEnv> makeEvaluationEnv(const Catalog& catalog, const RunConfig& config) {
  // The full task, then the evaluation's own scene parameters (trainer.eval_set) on top.
  return makeRunEnv(catalog, withEvalSceneOverrides(configAtCurriculumLevel(catalog, config, 1.0)));
}

void applyRewardWeights(AgentBatchEnv& env, const ParamSet& reward) {
  // Each behaviour gets the weights of its own terms, in its own term order.
  for (int b = 0; b < env.numBehaviours(); ++b) {
    const auto& terms = env.behaviour(b).rewardTerms;
    Eigen::VectorXd weights(static_cast<Eigen::Index>(terms.size()));
    for (std::size_t k = 0; k < terms.size(); ++k)
      weights[static_cast<Eigen::Index>(k)] =
          reward.has(terms[k].key) ? reward.number(terms[k].key) : terms[k].defaultWeight;
    env.setRewardWeights(b, weights);
  }
}

}  // namespace dojo::core
