#pragma once
// A run's env and learners brought back from a checkpoint, for evaluation, rollouts and export.

#include <filesystem>
#include <memory>
#include <vector>

#include "core/env/agent_batch_env.h"
#include "core/rl/common/algorithm.h"
#include "core/train/checkpoint.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// Everything a checkpoint restores: its config, the training env with its saved state (so its
/// normalizer statistics) and one learner per behaviour with its saved state.
struct RestoredRun {
  /// The checkpoint file that was loaded.
  std::filesystem::path checkpointPath;
  /// Its contents (counters, evaluations, raw states).
  CheckpointData checkpoint;
  /// The config stored in it.
  RunConfig config;
  /// The training env as it was at the checkpoint.
  std::unique_ptr<AgentBatchEnv> env;
  /// The learners, in behaviour order.
  std::vector<std::unique_ptr<rl::Algorithm>> learners;

  /// Non-owning pointers to the learners, as the Evaluator takes them.
  std::vector<rl::Algorithm*> learnerPointers() const;
};

/// Restores one checkpoint file; throws InputError naming it when it is unreadable or does not fit
/// `catalog` (unknown scene or algorithm, mismatched states).
RestoredRun restoreCheckpoint(const Catalog& catalog, const std::filesystem::path& checkpointPath);

/// Restores `path`: a checkpoint file, or a run folder (its newest periodic checkpoint that loads,
/// falling back to older ones). Throws InputError naming the path when nothing loads.
RestoredRun restoreRun(const Catalog& catalog, const std::filesystem::path& path);

}  // namespace dojo::core
