#pragma once
// ModelPlayController: File ▸ Open model… — a policy-only model file (JSON or ONNX) played in a
// scene through the TrainingController's play mode, with Restart, Record and the episode read-out.

#include <memory>

#include <QObject>
#include <QString>

#include "core/train/episode_tally.h"
#include "core/train/policy_model.h"
#include "core/train/run_config.h"
#include "core/train/session.h"

class QAction;
class QLabel;
class QStatusBar;
class QTimer;
class QWidget;

namespace dojo::app {

class TrainingController;

/// Opens a model file for a scene (core::openModelForScene: the CLI's checks and messages), then
/// hands the TrainingController a factory of play sessions (core::playModel), so the toolbar's
/// Play, Pause, Step and Stop, the viewport, the plots and the status bar work as for a run. Adds
/// Restart (play again from the first episode), Record (keep every episode as a replay in
/// `<workspace>/recordings/<model>-<time>/replays`; nothing is written otherwise) and a status bar
/// label with the model, the episode, its steps and return so far, and the last episode's return.
/// Create it after the controller (it must outlive this object); GUI thread only.
class ModelPlayController : public QObject {
  Q_OBJECT

 public:
  /// The actions are parented to `host`; the read-out label goes into `bar`.
  ModelPlayController(TrainingController* controller, QWidget* host, QStatusBar* bar);
  ~ModelPlayController() override;

  /// Open model… (the file dialog in resources/models, then the scene dialog).
  QAction* openAction() const { return m_open; }
  /// Restart: play the model again from its first episode (enabled while playing).
  QAction* restartAction() const { return m_restart; }
  /// Record (checkable): keep every following episode as a replay (enabled while playing).
  QAction* recordAction() const { return m_record; }

  /// The file dialog, then ModelOpenDialog (model facts, scene choice), then openModel().
  void openModelInteractively();
  /// Opens `path` for `sceneId` (empty: the scene it was trained on) and enters play mode, paused.
  /// A file that cannot be read or a scene whose spaces differ emits problem() with the message
  /// `robodojo eval --model` prints, and nothing changes. True when it plays.
  bool openModel(const QString& path, const QString& sceneId = {});

  /// The model being played (empty when not playing).
  const QString& modelPath() const { return m_path; }
  /// The scene it plays in (empty when not playing).
  QString sceneId() const;
  /// The episode read-out of the current play session (zeros before it steps).
  core::EpisodeTallyState tally() const;
  /// The status bar label's text now.
  QString statusText() const;
  /// Where Record keeps this play's replays (`<folder>/replays`; created at the first one).
  const QString& recordingFolder() const { return m_recordingFolder; }

 signals:
  /// A problem to show in a message box: a title and a text naming the file and what is wrong.
  void problem(const QString& title, const QString& text);
  /// A line for the log.
  void logMessage(const QString& text, bool error);

 private:
  std::unique_ptr<core::Session> makeSession();
  void setRecording(bool on);
  void refresh();

  TrainingController* m_controller;
  QAction* m_open = nullptr;
  QAction* m_restart = nullptr;
  QAction* m_record = nullptr;
  QLabel* m_label = nullptr;
  QTimer* m_timer = nullptr;

  // The model being played, the config it plays in, and the tally of the current session (the
  // previous one is kept until its session is gone).
  QString m_path;
  core::PolicyModel m_model;
  core::RunConfig m_config;
  QString m_recordingFolder;
  std::shared_ptr<core::EpisodeTally> m_tally;
  std::shared_ptr<core::EpisodeTally> m_previousTally;
};

}  // namespace dojo::app
