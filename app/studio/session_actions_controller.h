#pragma once
// SessionActionsController: the session commands (new, open, train, pause, step, step update, stop,
// speed) as actions, wired to the TrainingController and enabled by its phase.

#include <QObject>

class QAction;
class QComboBox;
class QWidget;

namespace dojo::app {

class TrainingController;

/// Owns the session's actions and the speed combo. Train starts a run or resumes a paused one;
/// Pause, Step, Step update and Stop go straight to the controller; New and Open only emit their
/// triggered signal (the window shows its dialogs). Which actions are enabled follows the
/// controller's phase. The window places the actions in its toolbar and menus.
class SessionActionsController : public QObject {
  Q_OBJECT

 public:
  /// Creates the actions over `controller`; `host` parents the actions and the combo and gives
  /// them its style's icons.
  SessionActionsController(TrainingController* controller, QWidget* host);

  /// New session… (Ctrl+N).
  QAction* newSessionAction() const { return m_new; }
  /// Open config… (Ctrl+O).
  QAction* openConfigAction() const { return m_open; }
  /// Train: start or resume (F5).
  QAction* trainAction() const { return m_train; }
  /// Pause (F6).
  QAction* pauseAction() const { return m_pause; }
  /// One vectorized env step, then pause (F10).
  QAction* stepAction() const { return m_step; }
  /// Run until the next learner update, then pause.
  QAction* stepUpdateAction() const { return m_stepUpdate; }
  /// End the run with a checkpoint.
  QAction* stopAction() const { return m_stop; }
  /// The speed combo: real time, ×2, ×10, as fast as possible (index = TrainingSpeed).
  QComboBox* speedCombo() const { return m_speed; }

  /// Enables the actions that make sense in the controller's current phase.
  void updateEnabled();

 private:
  TrainingController* m_controller;
  QAction* m_new = nullptr;
  QAction* m_open = nullptr;
  QAction* m_train = nullptr;
  QAction* m_pause = nullptr;
  QAction* m_step = nullptr;
  QAction* m_stepUpdate = nullptr;
  QAction* m_stop = nullptr;
  QComboBox* m_speed = nullptr;
};

}  // namespace dojo::app
