#pragma once
// TrainingController: owns the studio's core::Session and carries its reports to the GUI thread.

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include "core/base/camera_frame.h"
#include "core/base/render_description.h"
#include "core/train/run_config.h"
#include "core/train/session.h"
#include "widgets/plots/metric_series_model.h"

namespace dojo::app {

class SessionBridge;

/// How fast the studio trains: paced to the scene's clock (×1, ×2, ×10) or unpaced.
enum class TrainingSpeed { RealTime, Times2, Times10, Fastest };

/// Holds the run config being edited and, once training begins, the Session running it in a run
/// folder under `<workspace>/runs`. A GUI-thread timer (30 Hz) moves the metric points, events and
/// log lines the worker collected into the MetricSeriesModel (one coalesced batch per tick),
/// reports the session state and, at paced speeds, issues step(n) commands matching the clock.
/// Use from the GUI thread only (publishPoses excepted).
class TrainingController : public QObject {
  Q_OBJECT

 public:
  /// Where the controller stands, as the toolbar shows it.
  enum class Phase {
    Ready,     ///< A config, no session started yet (or the last one finished).
    Running,   ///< Training (paced or unpaced).
    Paused,    ///< Started and waiting for commands.
    Stopping,  ///< Stop requested; the worker is checkpointing.
  };

  /// Creates a controller keeping runs under `workspace`, feeding `model` (which must outlive it).
  TrainingController(QString workspace, widgets::MetricSeriesModel* model, QObject* parent = nullptr);
  /// Stops a running session (checkpointing) and waits for its worker.
  ~TrainingController() override;

  /// Replaces the config; a session still running is stopped (checkpointed) first.
  void setConfig(const core::RunConfig& config);
  /// The config the next run starts with, including every edit made so far.
  const core::RunConfig& config() const { return m_config; }

  /// Takes over a prepared session (a continued or forked run, not started yet): a running session
  /// is stopped first, the run's logs so far are loaded into the plots, its config becomes the
  /// edited one and it starts paused (train() runs it). False (and an error message) on failure.
  bool adoptSession(std::unique_ptr<core::Session> session);

  /// Makes a play session (Session::play: policies that do not learn, no run folder), not started.
  using PlayFactory = std::function<std::unique_ptr<core::Session>()>;
  /// Enters play mode: a running session is stopped first, `factory` makes the play session, its
  /// config becomes the shown one (the viewport shows its scene) and it waits paused under
  /// `title` in the plots; train() then plays, pause() and stepOnce() work as for a run, and
  /// after stop() the next train() plays again from the start. setConfig() or adoptSession()
  /// leave play mode. False (and an error message) when the factory throws.
  bool play(PlayFactory factory, const QString& title);
  /// Plays again from the first episode (a fresh play session, paused). False when not playing.
  bool restartPlay();
  /// True in play mode.
  bool isPlaying() const { return static_cast<bool>(m_playFactory); }

  /// Starts (or resumes) training (in play mode: playing) at the current speed.
  void train();
  /// Pauses training.
  void pause();
  /// Runs one vectorized env step, then pauses.
  void stepOnce();
  /// Runs until the next learner update, then pauses.
  void stepUpdate();
  /// Ends the run: the session checkpoints and finishes; the next train() starts a new run.
  void stop();
  /// Stops like stop() and waits for the worker to finish (used when the window closes).
  void stopAndWait();
  /// Sets the pacing; takes effect at the next tick.
  void setSpeed(TrainingSpeed speed);
  /// The pacing.
  TrainingSpeed speed() const { return m_speed; }

  /// Applies a user edit of `key` in section "scene", "algorithm", "reward" or "trainer": to the
  /// running session (validated there) or, without one, to the config. False (and an error
  /// message) when it was refused.
  bool editParam(const QString& section, const QString& key, const core::ParamValue& value);
  /// Starts or moves a push on the running session (the viewport's Ctrl+drag); no-op without one.
  void push(const core::PushSpring& spring);
  /// Ends the push; the session records it in events.jsonl. No-op without a session.
  void endPush();

  /// Where the controller stands.
  Phase phase() const { return m_phase; }
  /// True while a session has been started and has not finished (Restart fields stay locked).
  bool isSessionActive() const;
  /// The current session (nullptr before the first run).
  core::Session* session() const { return m_session.get(); }
  /// The run folder of the current session (empty before the first run).
  QString runDirectory() const;
  /// The id of the current run in the plot model (its folder name; empty before the first run).
  QString runId() const { return m_runId; }
  /// The latest session state (default before the first run).
  const core::SessionState& lastState() const { return m_lastState; }
  /// The workspace folder.
  const QString& workspace() const { return m_workspace; }

  /// The scene's look, from a preview env built from the config (empty when it cannot be built).
  const core::RenderDescription& renderDescription() const { return m_renderDescription; }
  /// Copies the newest pose snapshot into `out` when it changed since the last call; thread-safe.
  bool takeLatestPoses(core::PoseSnapshot& out);
  /// Publishes poses for the viewport; thread-safe, callable from the worker.
  void publishPoses(const core::PoseSnapshot& snapshot);
  /// Copies the newest camera frames into `out` when they changed since the last call (a new scene
  /// without cameras changes them to none); thread-safe.
  bool takeLatestCameraFrames(std::vector<core::CameraFrame>& out);
  /// Publishes camera frames for the camera dock; thread-safe, callable from the worker.
  void publishCameraFrames(const std::vector<core::CameraFrame>& frames);

  /// Moves what the worker collected to the model and refreshes the state (the timer calls it).
  void flush();

 signals:
  /// A line for the log panel; `error` for refusals and failures.
  void message(const QString& text, bool error);
  /// phase() or isSessionActive() changed.
  void phaseChanged();
  /// Play mode began or ended (isPlaying()).
  void playChanged();
  /// A new config was set (editors should be rebuilt).
  void configChanged();
  /// The scene to show changed (a new config).
  void sceneChanged();
  /// An edit was accepted (by editParam, whoever called it), so editors can show the value.
  void paramChanged(const QString& section, const QString& key, const dojo::core::ParamValue& value);
  /// The session state after a tick.
  void stateUpdated(const dojo::core::SessionState& state);

 private:
  bool ensureSession();
  void attachSession(std::unique_ptr<core::Session> session, const QString& runId = {});
  bool startPlaySession();
  void leavePlay();
  void setPhase(Phase phase);
  void buildPreview();
  void pace();

  QString m_workspace;
  widgets::MetricSeriesModel* m_model = nullptr;
  core::RunConfig m_config;
  std::unique_ptr<SessionBridge> m_bridge;
  std::unique_ptr<core::Session> m_session;
  // run.lock in the active run's folder, so browsers see the run as live (released when it ends).
  QString m_runId;
  // Play mode: what makes its sessions, and the name its episodes have in the plots.
  PlayFactory m_playFactory;
  QString m_playTitle;
  Phase m_phase = Phase::Ready;
  bool m_sessionActive = false;
  core::SessionState m_lastState;
  TrainingSpeed m_speed = TrainingSpeed::Fastest;
  QTimer m_tick;

  // Paced training: the clock since the last tick and the fraction of a step not yet issued.
  QElapsedTimer m_paceClock;
  double m_paceCarry = 0.0;

  // The viewport's data: the look, and the newest poses under a mutex with a change counter.
  core::RenderDescription m_renderDescription;
  std::mutex m_poseMutex;
  core::PoseSnapshot m_poses;
  long long m_poseVersion = 0;
  long long m_poseVersionTaken = 0;
  // The camera dock's data: the newest frames, with their own change counter.
  std::mutex m_frameMutex;
  std::vector<core::CameraFrame> m_frames;
  long long m_frameVersion = 0;
  long long m_frameVersionTaken = 0;
};

/// Seconds of simulated time per env step used for real-time pacing (no scene reports its own yet).
inline constexpr double kDefaultControlPeriod = 0.02;

/// The marker for an applied parameter edit (an events.jsonl line of type "param"): label = key,
/// tooltip "key old → new"; nothing for other events or malformed lines.
std::optional<widgets::EventMarker> paramEventMarker(const std::string& json);

/// The marker for a curriculum advance (an events.jsonl line of type "curriculum" with reason
/// "advance"): label "λ new", tooltip with the old level and the window's success rate; nothing otherwise.
std::optional<widgets::EventMarker> curriculumEventMarker(const std::string& json);
/// The plot marker of a "push" event line (the body and the peak force), or nothing.
std::optional<widgets::EventMarker> pushEventMarker(const std::string& json);

}  // namespace dojo::app
