#pragma once
// EpisodeRecorder: keeps chosen episodes of a run as replay files in <run>/replays/, within a budget.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/env/agent_batch_env.h"
#include "core/params/param_set.h"
#include "core/train/background_file_writer.h"
#include "core/train/replay_file.h"
#include "core/train/session_callback.h"

namespace dojo::core {

/// Which episodes to keep and how much disk they may use (from the trainer section).
struct RecordingRules {
  /// Keep about one episode per this many episodes of the run (0: off).
  long long everyN = 0;
  /// Keep each episode whose return beats every earlier recorded one.
  bool best = true;
  /// Keep each episode whose return is below every earlier recorded one.
  bool worst = false;
  /// Keep the most recent episode (written at checkpoints and at the end of the run).
  bool latest = true;
  /// Keep the first episode of every evaluation (deterministic policy, evaluation seed).
  bool eval = false;
  /// Disk budget of the replays folder in MiB; the least valuable files go first. > 0.
  double budgetMb = 100.0;
  /// Store what the scene's cameras saw at every step (scenes without cameras store nothing).
  bool cameras = true;

  /// True when any rule keeps episodes.
  bool any() const { return everyN > 0 || best || worst || latest || eval; }
};

/// One file in the replays folder, as the recorder tracks it.
struct ReplayFileInfo {
  /// File name within the replays folder, such as "ep000123_best.dreplay".
  std::string name;
  /// Why it was kept: any of "best", "worst", "every", "latest", "eval".
  std::vector<std::string> reasons;
  /// Training or evaluation.
  ReplaySource source = ReplaySource::Training;
  /// Run episode index (0 for evaluations) and run step when it ended.
  long long episode = 0;
  long long step = 0;
  /// Its return and length in steps.
  double episodeReturn = 0.0;
  long long length = 0;
  /// File size in bytes.
  std::size_t bytes = 0;
};

/// Per-step buffers for one agent's episode, sized once (columns grow by doubling only when an
/// episode outlasts every earlier one), so capturing a step allocates nothing.
class EpisodeCapture {
 public:
  /// Sizes the buffers for `bodies` poses and the behaviour's spaces and terms; forgets any episode.
  void configure(int bodies, int observationSize, int actionSize, int termCount, int initialSteps = 1024);
  /// Forgets the captured steps (keeps the storage).
  void clear() {
    m_steps = 0;
    for (ReplayCameraTrack& track : m_cameras) track.steps = 0;
  }
  /// Whether beforeStep also captures the env's camera frames (on by default).
  void setCaptureCameras(bool on) { m_captureCameras = on; }
  /// Captures the state before a step: poses of `env`, observation and action of `agent` of `behaviour`.
  void beforeStep(AgentBatchEnv& env, int behaviour, int agent);
  /// Captures what the step earned (raw reward and unweighted terms) of the same agent.
  void afterStep(AgentBatchEnv& env, int behaviour, int agent);
  /// Steps captured so far (complete steps: beforeStep and afterStep both called).
  int steps() const { return m_steps; }
  /// Copies the captured steps into `episode`'s arrays (its header is left as it is).
  void copyTo(ReplayEpisode& episode) const;
  /// Exchanges contents with another capture in O(1).
  void swap(EpisodeCapture& other) noexcept;

 private:
  void grow();
  void captureCameras(const AgentBatchEnv& env);

  Eigen::MatrixXf m_poses, m_observations, m_actions;
  Eigen::VectorXf m_rewards;
  Eigen::MatrixXd m_terms;
  PoseSnapshot m_snapshot;
  int m_steps = 0;
  // Camera images: the env's frames of this step, and one track per camera (laid out at the first
  // frame of a camera, so scenes without cameras cost nothing).
  bool m_captureCameras = true;
  std::vector<CameraFrame> m_frames;
  std::vector<ReplayCameraTrack> m_cameras;
};

/// Records agent 0 of one behaviour (the agent whose world the env's poses show) every step while
/// any rule is on, and at the end of each of its episodes decides whether to keep it. Kept files
/// go to the replays folder, named after why they were kept (ep000123_best.dreplay,
/// ep000200_every.dreplay, ep000321_latest.dreplay, eval_step000004000.dreplay); each write and
/// deletion is appended to replays/index.jsonl. After every write the budget is enforced. Files
/// are encoded on the calling thread and written (with fsync) by a background writer; flush()
/// waits for it. Used by the Session's worker thread only.
class EpisodeRecorder {
 public:
  /// What every replay of the run shares.
  struct RunInfo {
    std::string sceneId, algorithmId, runId;
    std::uint64_t seed = 0;
    /// Simulated seconds per step; > 0.
    double timeStepSeconds = 0.02;
    /// Whether observations reach the learner normalized.
    bool observationsNormalized = false;
  };

  /// Prepares to record `behaviour` of `env` into `replaysDir` (created at the first write). Files
  /// already there (a resumed run) are read back so best, worst and latest keep their meaning;
  /// unreadable ones are ignored.
  EpisodeRecorder(std::filesystem::path replaysDir, RunInfo info, AgentBatchEnv& env, int behaviour = 0);

  /// Replaces the rules (Live); a rule turned on starts with the agent's next episode.
  void setRules(const RecordingRules& rules);
  /// The rules in force.
  const RecordingRules& rules() const { return m_rules; }
  /// True when some rule is on (else the hooks return at once).
  bool active() const { return m_rules.any(); }
  /// Sets the reward weights in force (one per term of the behaviour); marks the episode as edited.
  void setWeights(const Eigen::VectorXd& weights);
  /// Tells the recorder that the env was just reset, so the next step starts an episode.
  void markEpisodeStart() { m_atEpisodeStart = true; }

  /// Before env.step() (the learners have written their actions): captures the state and action.
  void beforeStep(AgentBatchEnv& env);
  /// After env.step(): captures the reward and terms and notes whether the episode ended.
  void afterStep(AgentBatchEnv& env);
  /// An episode was logged; for the recorded agent's episode this decides whether to keep it.
  void episodeFinished(const EpisodeRecord& record);
  /// Writes the latest episode if the latest rule wants it and it is not on disk yet, then waits
  /// until every queued file is on disk (at checkpoints and at the end of the run). Throws
  /// std::runtime_error when a write failed.
  void flush();

  /// The buffers evaluation recording captures into (separate from the training capture).
  EpisodeCapture& evalCapture() { return m_evalCapture; }
  /// Keeps the episode in evalCapture() as the evaluation at run step `step`.
  void keepEvaluation(long long step, const EpisodeSummary& summary);

  /// The behaviour and agent recorded.
  int behaviour() const { return m_behaviour; }
  /// The files the recorder tracks in the folder now.
  const std::vector<ReplayFileInfo>& files() const { return m_files; }
  /// The replays folder.
  const std::filesystem::path& folder() const { return m_folder; }

 private:
  ReplayHeader headerFor(ReplaySource source, long long episode, long long step, const EpisodeSummary& summary,
                         const std::vector<std::string>& reasons, const Eigen::VectorXd& weights,
                         bool weightsChanged) const;
  void write(const EpisodeCapture& capture, const ReplayHeader& header, const std::string& name,
             const std::vector<std::string>& reasons);
  void remove(std::size_t index);
  void enforceBudget();
  bool isProtected(const ReplayFileInfo& file) const;
  void appendIndex(const std::string& line);
  void setLatestOnDisk(const std::string& name);
  void loadExisting();

  std::filesystem::path m_folder;
  RunInfo m_info;
  int m_behaviour = 0;
  RecordingRules m_rules;
  RenderDescription m_render;
  std::vector<RewardTermSpec> m_terms;
  Eigen::VectorXd m_weights;

  // Training capture state.
  EpisodeCapture m_capture;
  bool m_atEpisodeStart = false;
  bool m_capturing = false;
  bool m_ended = false;
  bool m_weightsChanged = false;
  long long m_lastEpisode = 0;

  // The latest finished episode (kept in memory until a flush), and whether it is on disk already.
  EpisodeCapture m_latest;
  struct PendingLatest {
    long long episode = 0, step = 0;
    EpisodeSummary summary;
    std::vector<std::string> reasons;
    Eigen::VectorXd weights;
    bool weightsChanged = false;
  };
  // Only the facts are kept per episode; the header is built when the file is written.
  PendingLatest m_pendingLatest;
  bool m_hasLatest = false;
  std::string m_latestFile;

  EpisodeCapture m_evalCapture;

  // Files on disk and the current holders of the protected roles.
  std::vector<ReplayFileInfo> m_files;
  std::optional<double> m_bestReturn, m_worstReturn;
  std::string m_bestFile, m_worstFile, m_latestOnDisk, m_latestEvalFile;
  ReplayEpisode m_episode;
  // Replay files, deletions and index lines go to disk in order on a thread of their own.
  BackgroundFileWriter m_writer;
};

/// Seconds per step of a scene, read from its parameters ("dt", "tau", "time_step" or
/// "timestep"); 0.02 when it has none of them.
double sceneTimeStepSeconds(const ParamSet& sceneParams);

}  // namespace dojo::core
