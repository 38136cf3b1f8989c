#pragma once
// RunRecord: what the run browser knows about one run folder, read from its files without ever
// throwing (a bad file makes the run "unreadable" with the reason).

#include <optional>
#include <vector>

#include <QDateTime>
#include <QString>
#include <QStringList>

namespace dojo::widgets {

/// Where a run stands, as the browser shows it.
enum class RunStatus {
  Running,      ///< A live process owns it (run.lock), or its logs changed in the last minute.
  Finished,     ///< summary.json says finished: every step was done.
  Stopped,      ///< summary.json says interrupted: stopped by the user (a checkpoint was written).
  Interrupted,  ///< The process died: summary says running without a live owner, or there is no summary.
  Failed,       ///< summary.json says failed.
  Unreadable,   ///< A file could not be read or parsed; RunRecord::problem says which and why.
};

/// One checkpoint file of a run.
struct CheckpointEntry {
  QString path;         ///< Absolute path.
  QString name;         ///< File name, e.g. "step_20000.ckpt" or "best.ckpt".
  long long step = -1;  ///< Step from the name (−1 for best.ckpt).
  qint64 bytes = 0;     ///< File size.
  QDateTime modified;   ///< Last write.
};

/// The browser's view of one run folder.
struct RunRecord {
  QString path;       ///< Absolute path of the run folder.
  QString id;         ///< Folder name (the run id in plots).
  QString scene;      ///< Scene id ("" when unknown).
  QString algorithm;  ///< Algorithm id ("" when unknown).
  RunStatus status = RunStatus::Unreadable;
  QString problem;                           ///< Why the run is unreadable or failed ("" otherwise).
  long long steps = -1;                      ///< Steps done (−1 when unknown).
  long long totalSteps = -1;                 ///< Steps planned (−1 when unknown).
  std::optional<double> bestEval;            ///< Best evaluation mean return.
  std::optional<double> lastEval;            ///< Latest evaluation mean return.
  QDateTime created;                         ///< When the run (or fork) was created.
  std::vector<CheckpointEntry> checkpoints;  ///< Periodic checkpoints newest first, then best.ckpt.
  QStringList recordings;                    ///< Absolute paths of replays/*.dreplay, sorted by name.
  QString parentRun;                         ///< For a fork: the parent's folder name (from parent.json).
  QString parentCheckpoint;                  ///< For a fork: the parent's checkpoint, relative to its folder.
  bool ownedByThisProcess = false;           ///< True when run.lock names this process.
  qint64 fingerprint = 0;                    ///< Changes whenever the run's files change (for cheap refreshes).

  /// True when the run can be continued: it has a periodic checkpoint and is not running.
  bool resumable() const;
  /// The status as a short text: "running", "interrupted, resumable", "unreadable: <reason>", ...
  QString statusText() const;
};

/// Reads one run folder; never throws.
RunRecord readRunRecord(const QString& runDir);

/// The run folders inside `folder`, sorted by name: every subfolder that holds run files, and the
/// runs nested up to two levels below the others (a study's runs/<cell>/seed<k>); a subfolder
/// with neither is listed itself (so an empty or broken run shows as unreadable).
QStringList findRunFolders(const QString& folder);

/// The name a run is shown by: its folder name, prefixed with the cell's name for a study's seed
/// folder ("n75/seed2").
QString runDisplayName(const QString& runDir);

/// True when <runDir>/run.lock names a process of this host that is still alive (see
/// core/train/run_lock.h for the format); `self` is set when that process is this one.
bool runLockHeld(const QString& runDir, bool* self = nullptr);

}  // namespace dojo::widgets
