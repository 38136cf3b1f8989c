#include "core/train/run_env.h"

#include "core/env/env_factory.h"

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
  auto env = makeAgentBatchEnv(scene, config.scene, {}, trainer.nEnvs, normalizeOptionsOf(config), trainer.rewardEdits,
                               trainer.behaviourName);
  applyRewardWeights(*env, config.reward);
  return env;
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
