#pragma once
// The folder of one run: config.yaml, the append-only logs, checkpoints/ and summary.json.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/train/run_log_schema.h"

namespace dojo::core {

/// Complete lines in each log (header included), indexed by RunLog.
using LogLineCounts = std::array<std::uint64_t, kRunLogCount>;

/// Paths and logs of a run folder. Logs are appended a whole line at a time and their lines are
/// counted, so a checkpoint can record them and a resume can roll them back exactly.
class RunDirectory {
 public:
  /// A run folder at `root`, trailing separators dropped (nothing is created or opened yet).
  explicit RunDirectory(const std::filesystem::path& root);

  /// Throws InputError naming `root` and `flag` unless the folder is missing or empty.
  static void requireFreshFolder(const std::filesystem::path& root, const std::string& flag);

  /// Creates the folder and checkpoints/, and starts each log with its header line (none when empty).
  void create(const std::array<std::string, kRunLogCount>& headers);
  /// Rolls every log back to `counts` complete lines (dropping a torn tail) and opens them for appending.
  void reopen(const LogLineCounts& counts);
  /// Appends one line to a log.
  void append(RunLog log, std::string_view line);
  /// Lines written to each log so far.
  const LogLineCounts& lineCounts() const { return m_lines; }
  /// Flushes every log to disk (before a checkpoint records the counts).
  void sync();

  /// The run folder.
  const std::filesystem::path& root() const { return m_root; }
  /// config.yaml: the resolved config the run started with.
  std::filesystem::path configPath() const { return m_root / "config.yaml"; }
  /// summary.json.
  std::filesystem::path summaryPath() const { return m_root / "summary.json"; }
  /// checkpoints/.
  std::filesystem::path checkpointsDir() const { return m_root / "checkpoints"; }
  /// checkpoints/step_<step>.ckpt.
  std::filesystem::path stepCheckpointPath(long long step) const;
  /// checkpoints/best.ckpt.
  std::filesystem::path bestCheckpointPath() const { return checkpointsDir() / "best.ckpt"; }
  /// The file of a log: metrics.csv, train.csv, eval.csv or events.jsonl.
  std::filesystem::path logPath(RunLog log) const;

  /// The periodic checkpoints on disk as {step, path}, newest first.
  std::vector<std::pair<long long, std::filesystem::path>> stepCheckpoints() const;
  /// Deletes periodic checkpoints beyond the `keep` newest.
  void pruneCheckpoints(int keep) const;
  /// Deletes temporary files left by an atomic write that a crash interrupted.
  void removeStaleTemporaries() const;

 private:
  std::filesystem::path m_root;
  std::array<LineAppender, kRunLogCount> m_logs;
  LogLineCounts m_lines{};
};

}  // namespace dojo::core
