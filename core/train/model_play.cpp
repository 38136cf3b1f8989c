#include "core/train/model_play.h"

#include "core/train/eval_scene_overrides.h"

namespace dojo::core {

RunConfig modelPlayConfig(const OpenedModel& opened) {
  // The evaluation's scene parameters baked in, one agent.
  RunConfig config = withEvalSceneOverrides(opened.config);
  config.trainer.set("eval_set", std::string());
  config.trainer.set("n_envs", 1LL);
  return config;
}

std::unique_ptr<Session> playModel(const Catalog& catalog, const PolicyModel& model, const RunConfig& config,
                                   const std::filesystem::path& recordDir) {
  // Each session gets its own copies of the networks (a policy keeps per-call buffers).
  std::vector<std::unique_ptr<rl::Algorithm>> policies;
  for (const BehaviourModel& behaviour : model.behaviours) policies.push_back(std::make_unique<ModelPolicy>(behaviour));
  return Session::play(catalog, config, std::move(policies), recordDir);
}

}  // namespace dojo::core
