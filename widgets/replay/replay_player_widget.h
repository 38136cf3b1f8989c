#pragma once
// ReplayPlayerWidget: plays a recorded episode (.dreplay) in a viewport with a timeline, a
// per-step overlay, a synced reward plot and a re-score panel.

#include <vector>

#include <QElapsedTimer>
#include <QString>
#include <QWidget>

#include "core/train/replay_file.h"
#include "core/train/replay_rescore.h"

class QCustomPlot;
class QCPItemStraightLine;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace dojo::widgets {

class CameraViewWidget;
class ViewportWidget;

/// Shows one replay: the recorded poses in a ViewportWidget with an overlay of the step's action,
/// reward and reward terms; play/pause, frame back/forward, a timeline slider and a 0.1×–10×
/// speed (1× is real time from the recorded time step); a plot of the reward and each weighted
/// term with a line at the current frame (a click there seeks); and a re-score panel with one
/// weight per term showing the old and the new return. Keys: Space, Left, Right, Home, End. Load errors are returned
/// and signalled, never shown here (the caller shows the dialog). GUI thread only.
class ReplayPlayerWidget : public QWidget {
  Q_OBJECT

 public:
  /// An empty player; openFile() or setEpisode() loads something to play.
  explicit ReplayPlayerWidget(QWidget* parent = nullptr);
  ~ReplayPlayerWidget() override;

  /// Loads a replay file and shows its first frame. On failure the current episode stays, `error`
  /// (optional) gets one line naming the file and the problem, loadFailed() is emitted, and false returned.
  bool openFile(const QString& path, QString* error = nullptr);
  /// Shows an episode already in memory (a test, a recorder); `sourceName` names it in the title.
  void setEpisode(core::ReplayEpisode episode, const QString& sourceName = {});
  /// True once an episode is loaded.
  bool hasEpisode() const { return m_loaded; }
  /// The loaded episode.
  const core::ReplayEpisode& episode() const { return m_episode; }
  /// The file last loaded (empty for setEpisode()).
  QString filePath() const { return m_path; }

  /// The frame shown, 0 ≤ frame < frameCount() (0 when empty).
  int currentFrame() const { return m_frame; }
  /// Number of recorded steps.
  int frameCount() const { return m_episode.steps(); }
  /// Shows frame `frame` (clamped to the episode).
  void setFrame(int frame);
  /// One frame forward / back (stops playback).
  void stepForward();
  void stepBackward();

  /// Starts playback from the current frame (from the start when at the end).
  void play();
  /// Stops playback.
  void pause();
  /// Play when paused, pause when playing.
  void togglePlay();
  /// True while playing.
  bool isPlaying() const { return m_playing; }
  /// Playback speed as a multiple of real time, clamped to [0.1, 10].
  void setSpeed(double speed);
  double speed() const { return m_speed; }
  /// Frames per second of wall time at the current speed.
  double framesPerSecond() const;

  /// Sets the re-score weight of term `key` (as editing its box does); false for an unknown key.
  bool setWeight(const QString& key, double weight);
  /// Puts every re-score weight back to the recorded one.
  void resetWeights();
  /// The return as recorded and under the re-score weights.
  double oldReturn() const { return m_rescore.oldReturn; }
  double newReturn() const { return m_rescore.newReturn; }

  /// The overlay text of the current frame (step, time, action, reward, terms).
  QString overlayText() const;
  /// The text of the "new return" label.
  QString newReturnText() const;

  /// Parts, for tests and embedding.
  ViewportWidget* viewport() const { return m_viewport; }
  /// The recorded camera images of the current frame (hidden for episodes without cameras).
  CameraViewWidget* cameraView() const { return m_cameraView; }
  QSlider* timeline() const { return m_timeline; }
  QDoubleSpinBox* speedBox() const { return m_speedBox; }
  QPushButton* playButton() const { return m_playButton; }
  QCustomPlot* plot() const { return m_plot; }
  /// The re-score box of term `key`, or nullptr.
  QDoubleSpinBox* weightBox(const QString& key) const;
  /// x position (frame) of the plot's current-frame line.
  double plotCursorFrame() const;

  /// 1100 × 700.
  QSize sizeHint() const override;

 signals:
  /// The frame shown changed.
  void frameChanged(int frame);
  /// Playback started or stopped.
  void playingChanged(bool playing);
  /// The re-score weights changed; returns under the recorded and the new weights.
  void rescored(double oldReturn, double newReturn);
  /// An episode was loaded (path empty for setEpisode()).
  void episodeLoaded(const QString& path);
  /// openFile() failed; `error` names the file and the problem (the caller shows a dialog).
  void loadFailed(const QString& error);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  /// Space plays/pauses, Left/Right step a frame, Home/End jump to the first/last frame.
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void buildUi();
  void rebuildTermPanel();
  void rebuildPlot();
  void fitValueAxis();
  void onTick();
  void onWeightEdited();
  void updateFrameViews();
  void updateRescoreLabels();
  void placeOverlay();

  core::ReplayEpisode m_episode;
  core::RescoreResult m_rescore;
  bool m_weightsEdited = false;
  core::PoseSnapshot m_snapshot;
  std::vector<core::CameraFrame> m_cameraFrames;
  QString m_path;
  bool m_loaded = false;
  int m_frame = 0;
  bool m_playing = false;
  double m_speed = 1.0;
  double m_pendingSeconds = 0.0;
  QElapsedTimer m_clock;

  ViewportWidget* m_viewport = nullptr;
  CameraViewWidget* m_cameraView = nullptr;
  QLabel* m_overlay = nullptr;
  QLabel* m_title = nullptr;
  QSlider* m_timeline = nullptr;
  QLabel* m_frameLabel = nullptr;
  QPushButton* m_playButton = nullptr;
  QPushButton* m_backButton = nullptr;
  QPushButton* m_forwardButton = nullptr;
  QPushButton* m_startButton = nullptr;
  QPushButton* m_endButton = nullptr;
  QDoubleSpinBox* m_speedBox = nullptr;
  QCustomPlot* m_plot = nullptr;
  QCPItemStraightLine* m_cursor = nullptr;
  QWidget* m_termPanel = nullptr;
  std::vector<QDoubleSpinBox*> m_weightBoxes;
  QLabel* m_oldReturnLabel = nullptr;
  QLabel* m_newReturnLabel = nullptr;
  QLabel* m_changeLabel = nullptr;
  QTimer* m_timer = nullptr;
};

}  // namespace dojo::widgets
