#include "core/train/model_policy.h"

#include "core/train/model_file_reader.h"
#include "core/train/run_env.h"

namespace dojo::core {

std::vector<rl::Algorithm*> OpenedModel::pointers() const {
  std::vector<rl::Algorithm*> out;
  for (const auto& p : policies) out.push_back(p.get());
  return out;
}

OpenedModel openModelForScene(const Catalog& catalog, const std::filesystem::path& file, const std::string& sceneId,
                              const std::filesystem::path& presetDir) {
  OpenedModel opened;
  opened.model = readModelFile(file);
  const PolicyModel& model = opened.model;

  // The scene's config: the preset of the model's algorithm when this build has it, observations raw.
  RunConfigSources sources;
  sources.sceneId = sceneId.empty() ? model.scene : sceneId;
  catalog.scene(sources.sceneId, {file.string(), 0, 0, "--scene"});
  sources.algorithmId = catalog.algorithms.contains(model.algorithm) ? model.algorithm : "random";
  sources.presetDir = presetDir;
  sources.overrides = {{"trainer.normalize_observation", "false", "--model"},
                       {"trainer.normalize_reward", "false", "--model"}};
  try {
    opened.config = resolveRunConfig(catalog, sources);
  } catch (const InputError&) {
    // The model's algorithm may not suit the chosen scene: its spaces are checked below instead.
    sources.algorithmId = "random";
    opened.config = resolveRunConfig(catalog, sources);
  }

  // Behaviours and spaces must be the scene's.
  const auto env = makeEvaluationEnv(catalog, opened.config);
  if (env->numBehaviours() != static_cast<int>(model.behaviours.size()))
    throw InputError({file.string(), 0, 0, "behaviours"},
                     "the model (trained on '" + model.scene + "') has " + std::to_string(model.behaviours.size()) +
                         " behaviours but scene '" + sources.sceneId + "' has " + std::to_string(env->numBehaviours()));
  for (int b = 0; b < env->numBehaviours(); ++b) {
    const BehaviourInfo& info = env->behaviour(b);
    requireModelFits(model, b, info.observationSpace, info.actionSpace, sources.sceneId, file.string());
    opened.policies.push_back(std::make_unique<ModelPolicy>(model.behaviours[static_cast<std::size_t>(b)]));
  }
  return opened;
}

}  // namespace dojo::core
