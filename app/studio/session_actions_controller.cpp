#include "app/studio/session_actions_controller.h"

#include <QAction>
#include <QComboBox>
#include <QStyle>
#include <QWidget>

#include "app/studio/training_controller.h"

namespace dojo::app {

SessionActionsController::SessionActionsController(TrainingController* controller, QWidget* host)
    : QObject(host), m_controller(controller) {
  // The actions with their icons, shortcuts and tooltips.
  QStyle* s = host->style();
  m_new = new QAction(s->standardIcon(QStyle::SP_FileIcon), tr("New session…"), host);
  m_new->setShortcut(QKeySequence::New);
  m_open = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("Open config…"), host);
  m_open->setShortcut(QKeySequence::Open);
  m_train = new QAction(s->standardIcon(QStyle::SP_MediaPlay), tr("Train"), host);
  m_train->setToolTip(tr("Start or continue training (Space)"));
  m_train->setShortcut(Qt::Key_F5);
  m_pause = new QAction(s->standardIcon(QStyle::SP_MediaPause), tr("Pause"), host);
  m_pause->setShortcut(Qt::Key_F6);
  m_step = new QAction(s->standardIcon(QStyle::SP_MediaSkipForward), tr("Step"), host);
  m_step->setToolTip(tr("Run one env step (every agent once), then pause"));
  m_step->setShortcut(Qt::Key_F10);
  m_stepUpdate = new QAction(s->standardIcon(QStyle::SP_MediaSeekForward), tr("Step update"), host);
  m_stepUpdate->setToolTip(tr("Run until the next learner update, then pause"));
  m_stop = new QAction(s->standardIcon(QStyle::SP_MediaStop), tr("Stop"), host);
  m_stop->setToolTip(tr("End the run (a checkpoint is written)"));

  // The run commands go straight to the controller.
  connect(m_train, &QAction::triggered, controller, &TrainingController::train);
  connect(m_pause, &QAction::triggered, controller, &TrainingController::pause);
  connect(m_step, &QAction::triggered, controller, &TrainingController::stepOnce);
  connect(m_stepUpdate, &QAction::triggered, controller, &TrainingController::stepUpdate);
  connect(m_stop, &QAction::triggered, controller, &TrainingController::stop);

  // The speed combo: index order matches TrainingSpeed.
  m_speed = new QComboBox(host);
  m_speed->addItems({tr("Real time"), tr("×2"), tr("×10"), tr("As fast as possible")});
  m_speed->setCurrentIndex(static_cast<int>(TrainingSpeed::Fastest));
  m_speed->setToolTip(tr("Training speed relative to the scene's clock"));
  connect(m_speed, &QComboBox::currentIndexChanged, controller,
          [controller](int index) { controller->setSpeed(static_cast<TrainingSpeed>(index)); });

  connect(controller, &TrainingController::phaseChanged, this, &SessionActionsController::updateEnabled);
  connect(controller, &TrainingController::playChanged, this, &SessionActionsController::updateEnabled);
  updateEnabled();
}

void SessionActionsController::updateEnabled() {
  // Which commands make sense in each phase; nothing but waiting while the worker checkpoints.
  const TrainingController::Phase phase = m_controller->phase();
  const bool stopping = phase == TrainingController::Phase::Stopping;
  m_train->setEnabled(phase != TrainingController::Phase::Running && !stopping);
  m_pause->setEnabled(phase == TrainingController::Phase::Running);
  m_step->setEnabled(!stopping);
  m_stepUpdate->setEnabled(!stopping);
  m_stop->setEnabled(m_controller->isSessionActive() && !stopping);
  m_new->setEnabled(!stopping);
  m_open->setEnabled(!stopping);

  // Playing a model: Train plays, no learner ever updates, and Stop writes nothing.
  const bool playing = m_controller->isPlaying();
  m_train->setText(playing ? tr("Play") : tr("Train"));
  m_train->setToolTip(playing ? tr("Play the model (deterministic actions, nothing is learned)")
                              : tr("Start or continue training (Space)"));
  m_stop->setToolTip(playing ? tr("End the play (nothing is written)") : tr("End the run (a checkpoint is written)"));
  if (playing) m_stepUpdate->setEnabled(false);
}

}  // namespace dojo::app
