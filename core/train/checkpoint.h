#pragma once
// Checkpoint files: everything needed to continue a run exactly, in a checksummed container.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/train/run_directory.h"
#include "core/train/session_callback.h"

namespace dojo::core {

/// The container magic of checkpoint files.
inline constexpr const char* kCheckpointMagic = "DOJOCKPT";
/// The checkpoint format version this build writes. Version 2 added the curriculum state; version 1
/// files (without it) are still read.
inline constexpr std::uint32_t kCheckpointVersion = 2;

/// The contents of one checkpoint.
struct CheckpointData {
  /// The resolved config in force at this moment (live edits included), as RunConfig::toYaml().
  std::string configYaml;
  /// Vectorized env steps taken (one per AgentBatchEnv::step call).
  long long envSteps = 0;
  /// Env steps summed over all agents (the run's step counter).
  long long steps = 0;
  /// Episodes logged so far.
  long long episodes = 0;
  /// Updates logged so far.
  long long updates = 0;
  /// Training wall time in seconds so far.
  double wallTime = 0.0;
  /// The session's own random stream.
  Rng::State rng;
  /// Complete lines of metrics.csv, train.csv, eval.csv and events.jsonl at this moment.
  LogLineCounts logLines{};
  /// Returns of the most recent episodes (at most 100), oldest first, for the summary's mean.
  std::vector<double> recentReturns;
  /// The latest evaluation, if any.
  std::optional<EvalResult> lastEval;
  /// The evaluation with the highest mean return so far, if any.
  std::optional<EvalResult> bestEval;
  /// Each behaviour's Algorithm::save() payload, in behaviour order.
  std::vector<std::string> algorithmStates;
  /// The AgentBatchEnv::save() payload (scene states, episode accumulators, normalizer statistics).
  std::string envState;
  /// The CurriculumSchedule::save() payload (λ and the success window); empty without a curriculum.
  std::string curriculumState;
};

/// Serializes a checkpoint as a DOJOCKPT container.
std::string encodeCheckpoint(const CheckpointData& data);
/// Writes a checkpoint file atomically.
void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data);
/// Reads and validates a checkpoint file; throws InputError naming the file when it is missing,
/// of another format or version, truncated, or corrupt.
CheckpointData readCheckpoint(const std::filesystem::path& path);

/// The newest periodic checkpoint of a run folder that reads back intact, with its path; older
/// ones are tried when newer ones are corrupt. Throws InputError naming the folder (and why each
/// candidate failed) when there is none.
std::pair<CheckpointData, std::filesystem::path> readNewestValidCheckpoint(const RunDirectory& run);

}  // namespace dojo::core
