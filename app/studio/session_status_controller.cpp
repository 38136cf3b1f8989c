#include "app/studio/session_status_controller.h"

#include <cmath>

#include <QLabel>
#include <QStatusBar>

#include "app/studio/training_controller.h"

namespace dojo::app {

QString formatDuration(double seconds) {
  if (seconds < 0.0 || !std::isfinite(seconds)) return QString::fromUtf8("—");
  const long long total = static_cast<long long>(seconds + 0.5);
  if (total >= 3600)
    return SessionStatusController::tr("%1h %2m").arg(total / 3600).arg((total / 60) % 60, 2, 10, QChar('0'));
  if (total >= 60) return SessionStatusController::tr("%1m %2s").arg(total / 60).arg(total % 60, 2, 10, QChar('0'));
  return SessionStatusController::tr("%1s").arg(total);
}

SessionStatusController::SessionStatusController(TrainingController* controller, QStatusBar* bar)
    : QObject(bar), m_controller(controller) {
  m_phase = new QLabel(bar);
  m_step = new QLabel(bar);
  m_episode = new QLabel(bar);
  m_return = new QLabel(bar);
  m_speed = new QLabel(bar);
  m_eta = new QLabel(bar);
  m_curriculum = new QLabel(bar);
  // Each label is as wide as its longest usual text, so the bar does not jump or clip.
  const std::pair<QLabel*, QString> labels[] = {{m_phase, tr("Stopping…")},
                                                {m_step, tr("Step %L1 / %L2").arg(10000000).arg(10000000)},
                                                {m_episode, tr("Episode %L1").arg(100000)},
                                                {m_return, tr("Return %1").arg(-10000.0, 0, 'f', 1)},
                                                {m_speed, tr("%L1 steps/s").arg(100000)},
                                                {m_eta, tr("ETA %1").arg(formatDuration(36000.0))},
                                                {m_curriculum, tr("Level λ %1").arg(0.875, 0, 'f', 3)}};
  const QFontMetrics metrics(bar->font());
  for (const auto& [label, sample] : labels) {
    label->setContentsMargins(6, 0, 6, 0);
    label->setMinimumWidth(metrics.horizontalAdvance(sample) + 16);
    bar->addPermanentWidget(label);
  }

  // Follow the controller; a new config shows its own step total until its run reports.
  connect(controller, &TrainingController::phaseChanged, this, &SessionStatusController::showPhase);
  connect(controller, &TrainingController::playChanged, this, &SessionStatusController::showPhase);
  connect(controller, &TrainingController::stateUpdated, this, &SessionStatusController::showState);
  connect(controller, &TrainingController::configChanged, this, [this] {
    if (!m_controller->isSessionActive()) showState({});
  });
  showPhase();
  showState({});
}

QString SessionStatusController::phaseText() const {
  switch (m_controller->phase()) {
    case TrainingController::Phase::Ready:
      return tr("Ready");
    case TrainingController::Phase::Running:
      return m_controller->isPlaying() ? tr("Playing") : tr("Training");
    case TrainingController::Phase::Paused:
      return tr("Paused");
    case TrainingController::Phase::Stopping:
      return tr("Stopping…");
  }
  return {};
}

QString SessionStatusController::stepText() const { return m_step->text(); }

QString SessionStatusController::curriculumText() const { return m_curriculum->text(); }

void SessionStatusController::showPhase() { m_phase->setText(QString("<b>%1</b>").arg(phaseText().toHtmlEscaped())); }

void SessionStatusController::showState(const core::SessionState& state) {
  // Before the first run the total comes from the config.
  long long total = state.totalSteps;
  const core::ParamSet& trainer = m_controller->config().trainer;
  if (total <= 0 && trainer.has("steps")) total = static_cast<long long>(trainer.number("steps"));
  // A play has no step total.
  if (m_controller->isPlaying())
    m_step->setText(tr("Step %L1").arg(state.steps));
  else
    m_step->setText(tr("Step %L1 / %L2").arg(state.steps).arg(total));
  m_episode->setText(tr("Episode %L1").arg(state.episodes));
  m_return->setText(state.recentEpisodes > 0 ? tr("Return %1").arg(state.meanReturn, 0, 'f', 1) : tr("Return —"));
  m_speed->setText(tr("%L1 steps/s").arg(state.stepsPerSecond, 0, 'f', 0));
  const bool running = m_controller->phase() == TrainingController::Phase::Running;
  m_eta->setText(tr("ETA %1").arg(formatDuration(running && !m_controller->isPlaying() ? state.etaSeconds : -1.0)));
  // The curriculum level, only for runs that have one.
  m_curriculum->setText(state.curriculumEnabled ? tr("Level λ %1").arg(state.curriculumLevel, 0, 'f', 3) : QString());
  m_curriculum->setVisible(state.curriculumEnabled);
}

}  // namespace dojo::app
