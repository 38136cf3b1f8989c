#pragma once
// What a training session reports while it runs, and the callback interface that receives it.
// Callbacks run on the session's worker thread: the GUI copies what it needs and returns quickly.

#include <optional>
#include <string>
#include <vector>

#include "core/rl/common/algorithm.h"

namespace dojo::core {

/// One finished episode as logged to metrics.csv.
struct EpisodeRecord {
  /// Session step count (summed over all agents) at the step that ended the episode.
  long long step = 0;
  /// 1-based index of the episode among all episodes of the run.
  long long episode = 0;
  /// Behaviour index.
  int behaviour = 0;
  /// Behaviour name, as in the metrics.csv `behaviour` column.
  std::string behaviourName;
  /// The episode itself (agent, return, length, success, term sums).
  EpisodeSummary summary;
  /// Seconds of training wall time since the run began.
  double wallTime = 0.0;
  /// The curriculum level λ after this episode's success flag was counted (the metrics.csv
  /// `curriculum_level` column); empty when the run has no curriculum.
  std::optional<double> curriculumLevel;
};

/// One update of one behaviour's learner as logged to train.csv.
struct UpdateRecord {
  /// Session step count (summed over all agents) when the update ran.
  long long step = 0;
  /// 1-based index of the update among all updates of the run.
  long long update = 0;
  /// Behaviour index.
  int behaviour = 0;
  /// Behaviour name.
  std::string behaviourName;
  /// The learner's statistics, keys from updateStatKeys().
  rl::UpdateStats stats;
  /// Seconds of training wall time since the run began.
  double wallTime = 0.0;
};

/// The result of one evaluation with the deterministic policy, as logged to eval.csv.
struct EvalResult {
  /// Session step at which it ran.
  long long step = 0;
  /// Episodes evaluated.
  int episodes = 0;
  /// Mean undiscounted episode return.
  double meanReturn = 0.0;
  /// Population standard deviation of the episode return.
  double stdReturn = 0.0;
  /// Mean episode length in steps.
  double meanLength = 0.0;
  /// Whether the scene defines success (else successRate is meaningless).
  bool definesSuccess = false;
  /// Fraction of episodes that reached success, in [0, 1].
  double successRate = 0.0;
};

/// Something that happened to the run itself, as logged to events.jsonl (one JSON object per line).
struct SessionEvent {
  /// Session step when it happened.
  long long step = 0;
  /// "start", "pause", "resume", "stop", "finish", "param", "curriculum", "resume_from_checkpoint", "error",
  /// "sim_unstable", "push", "fork".
  std::string type;
  /// The whole JSON line, including step, type and wall_time.
  std::string json;
};

/// Run status as written to summary.json.
enum class RunStatus { Running, Finished, Interrupted, Failed };
/// "running", "finished", "interrupted", "failed".
const char* runStatusName(RunStatus status);

/// A snapshot of where a session stands, safe to read from any thread.
struct SessionState {
  /// Idle: not started; Running; Paused (waiting for commands); Finished: the worker has exited.
  enum class Phase { Idle, Running, Paused, Finished };
  /// Idle before start(), Finished after the worker has exited.
  Phase phase = Phase::Idle;
  /// Final status once finished (Running until then).
  RunStatus status = RunStatus::Running;
  /// Env steps so far, summed over agents.
  long long steps = 0;
  /// The configured total (trainer.steps).
  long long totalSteps = 0;
  /// Episodes finished so far.
  long long episodes = 0;
  /// Learner updates so far.
  long long updates = 0;
  /// Recent speed in env steps (summed over agents) per second of running time.
  double stepsPerSecond = 0.0;
  /// Estimated seconds to the end at the recent speed (negative when unknown).
  double etaSeconds = -1.0;
  /// Mean return of the last (up to) 100 episodes; valid when recentEpisodes > 0.
  double meanReturn = 0.0;
  /// Episodes in that mean (0..100).
  int recentEpisodes = 0;
  /// Training wall time so far in seconds.
  double wallTime = 0.0;
  /// The error that ended the run when status is Failed.
  std::string error;
  /// Whether the run trains on a curriculum (trainer.curriculum.enabled).
  bool curriculumEnabled = false;
  /// The curriculum level λ in [0, 1] now (0 without a curriculum).
  double curriculumLevel = 0.0;
  /// The divergence guard found a NaN or an infinity: the learner is paused for good (resume and
  /// step are ignored; stop ends the run as failed without writing a checkpoint).
  bool diverged = false;
  /// Then: the statistic that held it ("train/value_loss", "parameters/actor"), the one-line message,
  /// and the newest step checkpoint with finite weights relative to the run folder ("" when none).
  std::string divergedStatistic;
  std::string divergenceMessage;
  std::string lastGoodCheckpoint;
};

/// Receives a session's reports. Every method has an empty default; all run on the worker thread.
class SessionCallback {
 public:
  virtual ~SessionCallback() = default;
  /// After every env step, before learners observe it: the env's poses may be read (copy what is
  /// needed; the viewport throttles itself). Must be cheap: it runs on the hot path.
  virtual void onStep(const AgentBatchEnv& env, long long step) {}
  /// An episode ended (after it was appended to metrics.csv).
  virtual void onEpisode(const EpisodeRecord& record) {}
  /// A learner finished an update (after it was appended to train.csv).
  virtual void onUpdate(const UpdateRecord& record) {}
  /// An evaluation finished; `best` when it improved on every earlier one.
  virtual void onEvaluation(const EvalResult& result, bool best) {}
  /// A run event was recorded in events.jsonl.
  virtual void onEvent(const SessionEvent& event) {}
  /// A checkpoint file was written.
  virtual void onCheckpoint(const std::string& path, long long step) {}
  /// Progress, every trainer.log_every steps.
  virtual void onProgress(const SessionState& state) {}
  /// The worker is about to exit; `state.status` says how the run ended.
  virtual void onFinished(const SessionState& state) {}
};

}  // namespace dojo::core
