#include "core/train/restored_run.h"

#include "core/train/run_env.h"
#include "core/train/stored_config.h"

namespace dojo::core {

std::vector<rl::Algorithm*> RestoredRun::learnerPointers() const {
  std::vector<rl::Algorithm*> out;
  for (const auto& learner : learners) out.push_back(learner.get());
  return out;
}

RestoredRun restoreCheckpoint(const Catalog& catalog, const std::filesystem::path& checkpointPath) {
  // The container and its stored config first.
  RestoredRun run;
  run.checkpointPath = checkpointPath;
  run.checkpoint = readCheckpoint(checkpointPath);
  run.config = resolveStoredConfig(catalog, run.checkpoint, checkpointPath);

  // Then a fresh env and learners, overwritten with the stored states.
  run.env = makeRunEnv(catalog, run.config);
  BinaryReader envState(run.checkpoint.envState, checkpointPath.string());
  run.env->load(envState);
  if (static_cast<int>(run.checkpoint.algorithmStates.size()) != run.env->numBehaviours())
    throw InputError({checkpointPath.string()}, "checkpoint holds " +
                                                    std::to_string(run.checkpoint.algorithmStates.size()) +
                                                    " learner states but the scene has " +
                                                    std::to_string(run.env->numBehaviours()) + " behaviours");
  const rl::AlgorithmEntry& algorithm =
      catalog.algorithm(run.config.algorithmId, {checkpointPath.string(), 0, 0, "algorithm.id"});
  for (int b = 0; b < run.env->numBehaviours(); ++b) {
    run.learners.push_back(algorithm.create(run.config.algorithm, run.env->behaviour(b), 0));
    BinaryReader learnerState(run.checkpoint.algorithmStates[static_cast<std::size_t>(b)], checkpointPath.string());
    run.learners.back()->load(learnerState);
  }
  return run;
}

RestoredRun restoreRun(const Catalog& catalog, const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError({path.string()}, "no such file or run folder");
  if (!std::filesystem::is_directory(path, error)) return restoreCheckpoint(catalog, path);

  // A run folder: newest periodic checkpoint first, older ones when it does not load.
  const RunDirectory folder(path);
  std::string reasons;
  for (const auto& [step, file] : folder.stepCheckpoints()) {
    try {
      return restoreCheckpoint(catalog, file);
    } catch (const InputError& e) {
      reasons += (reasons.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (reasons.empty())
    throw InputError({path.string()}, "no checkpoints in this run folder (checkpoints/step_<N>.ckpt)");
  throw InputError({path.string()}, "no valid checkpoint in this run folder: " + reasons);
}

}  // namespace dojo::core
