#pragma once
// StudyRunner: runs a planned study's runs on worker threads, one Session per run, each in its own
// folder under <study>/runs/<cell>/seed<k>/; resumable (finished runs are skipped, interrupted ones
// continue from their newest checkpoint) and stoppable; progress is kept in <study>/study.json.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/train/study_plan.h"

namespace dojo::core {

/// How one run of a study ended in this invocation.
enum class StudyRunOutcome {
  /// Trained to its last step now.
  Finished,
  /// Had finished in an earlier invocation; left alone.
  Skipped,
  /// Stopped by stop() before its last step; it resumes from its newest checkpoint next time.
  Interrupted,
  /// Ended with an error (see StudyRunReport::error).
  Failed,
};

/// "finished", "skipped", "interrupted", "failed".
const char* studyRunOutcomeName(StudyRunOutcome outcome);

/// What the runner reports after each run.
struct StudyRunReport {
  /// Index into StudyPlan::runs.
  int run = 0;
  /// The run's cell name.
  std::string cell;
  /// The run's trainer.seed.
  long long seed = 0;
  /// The run folder (absolute or as given under the study folder).
  std::filesystem::path folder;
  /// How it ended.
  StudyRunOutcome outcome = StudyRunOutcome::Finished;
  /// True when it continued from a checkpoint of an earlier invocation.
  bool resumed = false;
  /// Training wall time of the run in seconds (over all invocations).
  double wallTime = 0.0;
  /// Runs done (finished now or earlier) so far, this one included.
  int done = 0;
  /// Runs in the study.
  int total = 0;
  /// The error, for Failed.
  std::string error;
};

/// Counts of a study's runs after run() or wait().
struct StudyProgress {
  /// Runs in the plan.
  int total = 0;
  /// Finished runs (now or earlier).
  int finished = 0;
  /// Runs that failed in this invocation.
  int failed = 0;
  /// Runs left unfinished because of a stop.
  int interrupted = 0;
};

/// Runs a study. The study folder holds study.yaml (a copy of the study file), study.json
/// (progress), runs/ and, once writeStudyResults runs, the aggregate files.
class StudyRunner {
 public:
  /// Prepares `plan` in `studyDir` with `jobs` worker threads (0: the machine's hardware threads).
  /// Checks the existing run folders first: one whose config.yaml differs from the plan's config
  /// for it is an InputError (the study file changed), so nothing is overwritten by accident.
  /// The runs' sessions use `catalog`, which must outlive the runner.
  StudyRunner(const Catalog& catalog, StudyPlan plan, std::filesystem::path studyDir, int jobs);
  /// Stops and joins the workers.
  ~StudyRunner();
  StudyRunner(const StudyRunner&) = delete;
  StudyRunner& operator=(const StudyRunner&) = delete;

  /// Called after each run from a worker thread, one call at a time. Set before start().
  void setRunCallback(std::function<void(const StudyRunReport&)> callback) { m_callback = std::move(callback); }
  /// Creates the study folder and starts the workers. Once only.
  void start();
  /// Asks every running session to stop at its next safe point (checkpointing) and starts no new run.
  void stop();
  /// Waits up to `timeout` for all workers; true when they have finished.
  bool waitFor(std::chrono::milliseconds timeout);
  /// Waits for all workers.
  void wait();
  /// The counts so far.
  StudyProgress progress() const;
  /// The worker count in use.
  int jobs() const { return m_jobs; }
  /// The plan.
  const StudyPlan& plan() const { return m_plan; }

 private:
  void workerMain();
  StudyRunReport runOne(int index);
  void writeStudyJson();

  const Catalog& m_catalog;
  StudyPlan m_plan;
  std::filesystem::path m_studyDir;
  int m_jobs = 1;
  std::function<void(const StudyRunReport&)> m_callback;

  // Shared by the workers, under m_mutex: the next run to take, each run's status and the counts.
  mutable std::mutex m_mutex;
  std::condition_variable m_doneSignal;
  std::size_t m_next = 0;
  int m_activeWorkers = 0;
  std::vector<std::string> m_status;
  std::vector<double> m_wallTimes;
  StudyProgress m_progress;
  std::atomic<bool> m_stop{false};
  bool m_started = false;
  std::vector<std::thread> m_workers;
};

}  // namespace dojo::core
