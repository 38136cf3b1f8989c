#pragma once
// Session: one training run on a worker thread, driven by commands (start, pause, resume, step,
// step-until-update, stop) and live parameter edits, writing its run directory as it goes.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/base/external_push.h"
#include "core/base/rng.h"
#include "core/env/agent_batch_env.h"
#include "core/rl/common/algorithm.h"
#include "core/train/checkpoint.h"
#include "core/train/curriculum_schedule.h"
#include "core/train/divergence_guard.h"
#include "core/train/episode_recorder.h"
#include "core/train/evaluator.h"
#include "core/train/run_config.h"
#include "core/train/run_directory.h"
#include "core/train/run_lock.h"
#include "core/train/run_log_writer.h"
#include "core/train/session_callback.h"
#include "core/train/tensorboard_writer.h"

namespace dojo::core {

/// Owns a run: the AgentBatchEnv, one learner per behaviour, an evaluation env and the run folder.
/// Per env step it asks each behaviour's learner for actions, steps the env, shows each learner
/// the outcome and lets it update when it wants to; finished episodes, updates, evaluations and
/// checkpoints are logged and reported to the callbacks. All public methods are thread-safe;
/// commands take effect at the next safe point between env steps.
class Session {
 public:
  /// Prepares a new run of `config` in `runDir`, which must be missing or empty: builds the env
  /// and learners (InputError when they refuse the config), then creates the folder with
  /// config.yaml, the log headers and summary.json. Training starts with start(). The scene and
  /// algorithm come from `catalog`, which the session keeps a reference to (it must outlive it).
  Session(const Catalog& catalog, RunConfig config, const std::filesystem::path& runDir);

  /// Prepares to continue the run in `runDir` from its newest checkpoint that loads (older ones
  /// are tried when newer ones are corrupt): logs are rolled back to that checkpoint's line counts
  /// and a resume event is appended. `overrides` (such as trainer.steps) are applied to the
  /// checkpoint's config. Before reading anything it takes the folder's run.lock (RunLock): a live
  /// holder is refused with an InputError naming its pid and host, a dead one's stale lock taken
  /// over (staleLockTakenOver()). Throws InputError when the folder has no usable checkpoint. The
  /// session keeps a reference to `catalog`.
  static std::unique_ptr<Session> resumeRun(const Catalog& catalog, const std::filesystem::path& runDir,
                                            const std::vector<ConfigOverride>& overrides = {});

  /// Plays `policies` (one per behaviour of the scene, such as a model file's ModelPolicy) in
  /// `config`'s scene without learning and without a run folder: no config.yaml, logs, summary,
  /// checkpoints, evaluations, TensorBoard file or run.lock are written, and the run never ends by
  /// itself (trainer.steps is set to its maximum). With `recordDir` non-empty every episode of
  /// behaviour 0's agent 0 is kept as a replay in `recordDir`/replays once trainer.record_every_n
  /// is turned on (a Live edit; it starts at 0), the only files written; without `recordDir` none is.
  /// Callbacks see steps, episodes and events as in a run; commands and Live edits work as usual.
  /// Throws InputError when the policies do not match the scene's behaviours.
  static std::unique_ptr<Session> play(const Catalog& catalog, RunConfig config,
                                       std::vector<std::unique_ptr<rl::Algorithm>> policies,
                                       const std::filesystem::path& recordDir = {});

  /// Stops the worker (checkpointing like stop()) and waits for it.
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Registers a callback (not owned; must outlive the session). Call before start().
  void addCallback(SessionCallback* callback);

  /// Starts the worker thread, running or, with `paused`, waiting for commands. Once only.
  void start(bool paused = false);
  /// Pauses at the next safe point (recorded as a "pause" event).
  void pause();
  /// Continues after a pause (recorded as a "resume" event).
  void resume();
  /// Runs `envSteps` ≥ 1 more vectorized env steps (each advances every agent once), then pauses.
  void step(long long envSteps = 1);
  /// Runs until the next learner update completes, then pauses.
  void stepUpdate();
  /// Ends the run at the next safe point: a checkpoint is written and summary.json says
  /// "interrupted" (or "finished" when all steps were done).
  void stop();

  /// Waits up to `timeout` for the worker to finish; true when it has.
  bool waitFor(std::chrono::milliseconds timeout);
  /// Waits until the worker has finished.
  void wait();
  /// Where the run stands now.
  SessionState state() const;

  /// Edits one parameter of section "scene", "algorithm", "reward" or "trainer", with the value
  /// given as YAML text. It is validated now (InputError for an unknown key, a bad value or a
  /// Restart key) and applied at the next safe point: Live keys at once, NextEpisode scene keys as
  /// each agent starts its next episode. Every applied edit is recorded in events.jsonl.
  void submit(const std::string& section, const std::string& key, const std::string& valueText);
  /// As submit() with a typed value (as the GUI's editors produce).
  void submitValue(const std::string& section, const std::string& key, const ParamValue& value);

  /// Starts a push or moves its target: a spring on a drawable of agent 0 (or the shared world),
  /// turned into a force from the drawable's pose before every step until endPush() (the studio's
  /// Ctrl+drag). Thread-safe; takes effect at the next step.
  void setPush(const PushSpring& spring);
  /// Ends the push; the worker writes it to events.jsonl as a "push" event (body, force, start,
  /// duration). Thread-safe; a no-op without a push.
  void endPush();

  /// The config the run started with (or resumed from), before later edits.
  const RunConfig& initialConfig() const { return m_initialConfig; }
  /// The config with every edit submitted so far (applied or still queued), for editors to show.
  RunConfig currentConfig() const;
  /// The behaviours of the env (names, spaces, agent counts), fixed for the session's lifetime.
  const std::vector<BehaviourInfo>& behaviours() const { return m_behaviours; }
  /// The run folder (for a play() session: the recording folder, or empty).
  const RunDirectory& runDirectory() const { return m_run; }
  /// The dead process whose stale run.lock resumeRun() took over (kill -9, a crash), if any.
  std::optional<RunLockHolder> staleLockTakenOver() const {
    return m_runLock ? m_runLock->takenOver() : std::optional<RunLockHolder>();
  }
  /// True for a session made by play(): nothing but chosen replays is written.
  bool isPlaying() const { return m_playing; }
  /// The folder episode replays are kept in (<run>/replays, created at the first kept episode).
  std::filesystem::path replaysDir() const { return m_run.root() / "replays"; }

 private:
  struct ResumeTag {};
  struct PlayTag {};
  Session(PlayTag, const Catalog& catalog, RunConfig config, std::vector<std::unique_ptr<rl::Algorithm>> policies,
          const std::filesystem::path& recordDir);
  Session(ResumeTag, const Catalog& catalog, const CheckpointData& checkpoint,
          const std::filesystem::path& checkpointPath, const std::filesystem::path& runDir, const RunConfig& config);

  enum class CommandKind { Pause, Resume, Step, StepUpdate, Stop };
  struct Command {
    CommandKind kind;
    long long count = 0;
  };
  struct Edit {
    std::string section, key;
    ParamValue value;
  };

  // Construction shared by new and resumed runs (a resumed one passes its stored curriculum state).
  void buildRun(const std::string& curriculumState = {}, const std::string& stateSource = {});
  void validateEdit(const std::string& section, const std::string& key, const std::function<void(ParamSet&)>& set);

  // The worker.
  void workerMain();
  void applyEdits(const std::vector<Edit>& edits);
  bool stepOnce();
  void logEpisode(int behaviour, const EpisodeSummary& summary);
  // The curriculum: the scene parameters at the current λ, and a change of λ taken into the env and the log.
  ParamSet sceneParamsInForce() const;
  void applyCurriculumChange(const CurriculumChange& change, const char* reason);
  void runEvaluation();
  void recordEvaluationEpisode();
  RecordingRules recordingRules() const;
  Eigen::VectorXd recordedWeights() const;
  void writePeriodicCheckpoint();
  // The divergence guard (session_guard.cpp): a learner's report or parameters checked after an
  // update, every learner's parameters before a checkpoint, and the pause with its error event.
  void guardUpdate(int behaviour, const rl::UpdateStats& stats);
  bool refuseNonFiniteCheckpoint();
  void diverged(Divergence found);
  // A finished episode that a physics bound ended (EpisodeSummary::simUnstable) as a sim_unstable event.
  void logSimUnstable(int behaviour, const EpisodeSummary& summary);
  CheckpointData checkpointData() const;
  void finish(RunStatus status, std::string error = {});
  void publishState();
  void writeSummary(RunStatus status, const std::string& error = {});
  // Opens the TensorBoard event file when the trainer asks for one (resumedAtStep < 0: a fresh run).
  void openTensorBoard(long long resumedAtStep);
  void emitEvent(const std::string& type, const std::function<void(class JsonObject&)>& fields);
  rl::TrainingProgress progress(int behaviour) const;
  double wallTime() const;
  // Pushes (session_push.cpp): take the requested spring, apply it before the step, log it when it ends.
  void applyPush();
  void finishPush();

  // Configuration: the initial one, the worker's current one, and the one edits are validated against.
  const Catalog& m_catalog;
  RunConfig m_initialConfig;
  RunConfig m_config;
  TrainerConfig m_trainer;
  RunDirectory m_run;
  const rl::AlgorithmEntry* m_algorithmEntry = nullptr;
  // A play() session: the given policies act instead of new learners, and no run folder is written.
  bool m_playing = false;
  std::vector<std::unique_ptr<rl::Algorithm>> m_playPolicies;

  // What is stepped and who learns.
  std::unique_ptr<AgentBatchEnv> m_env;
  std::vector<std::unique_ptr<rl::Algorithm>> m_learners;
  std::vector<rl::Algorithm*> m_learnerPointers;
  std::vector<BehaviourInfo> m_behaviours;
  std::unique_ptr<Evaluator> m_evaluator;
  // Keeps chosen episodes of behaviour 0's agent 0 as replay files.
  std::unique_ptr<EpisodeRecorder> m_recorder;
  // run.lock while the worker owns the run, so browsers tell a live run from a crashed one.
  std::unique_ptr<RunLock> m_runLock;
  Rng m_rng;
  int m_totalAgents = 0;
  // The lines of metrics.csv, train.csv and eval.csv (the schema fixed by the env and learners).
  std::unique_ptr<RunLogWriter> m_logWriter;
  // The TensorBoard event file when trainer.tensorboard (else null).
  std::unique_ptr<TensorBoardWriter> m_tensorboard;
  // λ and its success window when trainer.curriculum.enabled (else null), and the scene's declaration.
  std::unique_ptr<CurriculumSchedule> m_curriculum;
  std::vector<CurriculumParam> m_curriculumParams;

  // Counters and results, owned by the worker.
  long long m_envSteps = 0;
  long long m_steps = 0;
  long long m_episodes = 0;
  long long m_updates = 0;
  std::deque<double> m_recentReturns;
  double m_recentReturnSum = 0.0;
  std::optional<EvalResult> m_lastEval;
  std::optional<EvalResult> m_bestEval;
  bool m_updatedThisStep = false;
  // Set once the divergence guard found a NaN or an infinity: the learner stays paused.
  std::optional<Divergence> m_divergence;

  // Time: wall time before this process took over, and where this process started counting.
  double m_wallTimeBase = 0.0;
  std::chrono::steady_clock::time_point m_startTime;
  double m_runningSeconds = 0.0;
  long long m_stepsAtStart = 0;

  // Shared between the worker and callers, under m_mutex.
  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::condition_variable m_finishedSignal;
  std::vector<Command> m_commands;
  std::vector<Edit> m_edits;
  RunConfig m_pendingConfig;
  SessionState m_state;
  bool m_started = false;
  bool m_finished = false;
  bool m_stopRequested = false;

  // What the worker took from the queues at the last safe point (kept to reuse their storage).
  std::vector<Command> m_takenCommands;
  std::vector<Edit> m_takenEdits;

  // The worker's run mode (touched by the worker only; read under m_mutex by its wait).
  bool m_running = false;
  long long m_stepBudget = -1;
  bool m_untilUpdate = false;

  // The push the caller asked for (under m_mutex), a flag for "changed", and the worker's copy.
  std::optional<PushSpring> m_requestedPush;
  std::atomic<bool> m_pushChanged{false};
  struct ActivePush {
    PushSpring spring;
    std::string bodyName;
    long long startStep = 0;
    double startWall = 0.0;
    long long steps = 0;
    double peakForce = 0.0;
    Eigen::Vector3d forceSum = Eigen::Vector3d::Zero();
    bool applied = false;
  };
  std::optional<ActivePush> m_push;
  PoseSnapshot m_pushPoses;

  std::vector<SessionCallback*> m_callbacks;
  std::thread m_worker;
};

}  // namespace dojo::core
