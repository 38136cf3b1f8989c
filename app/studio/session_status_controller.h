#pragma once
// SessionStatusController: the status bar's session read-out — phase, step, episode, return,
// steps/s, ETA and, for runs with a curriculum, its level — kept up to date from the TrainingController.

#include <QObject>

#include "core/train/session.h"

class QLabel;
class QStatusBar;

namespace dojo::app {

class TrainingController;

/// Adds seven permanent labels to a status bar and refreshes them on every state report, phase
/// change and new config (which shows its own step total until its run reports). The curriculum
/// label is shown only while the reported run has a curriculum.
class SessionStatusController : public QObject {
  Q_OBJECT

 public:
  /// Fills `bar` with the labels and follows `controller` (which must outlive this controller).
  SessionStatusController(TrainingController* controller, QStatusBar* bar);

  /// The phase label's text ("Ready", "Training", "Paused", "Stopping…").
  QString phaseText() const;
  /// The step label's text, e.g. "Step 2,048 / 100,000".
  QString stepText() const;
  /// The curriculum label's text, e.g. "Level λ 0.375" (empty while the run has no curriculum).
  QString curriculumText() const;

 private:
  void showPhase();
  void showState(const core::SessionState& state);

  TrainingController* m_controller;
  QLabel* m_phase = nullptr;
  QLabel* m_step = nullptr;
  QLabel* m_episode = nullptr;
  QLabel* m_return = nullptr;
  QLabel* m_speed = nullptr;
  QLabel* m_eta = nullptr;
  QLabel* m_curriculum = nullptr;
};

/// "1h 02m", "3m 20s", "45s", or "—" for a negative (unknown) number of seconds.
QString formatDuration(double seconds);

}  // namespace dojo::app
