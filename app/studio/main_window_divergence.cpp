// MainWindow: the divergence banner. When the session's state says the divergence guard paused
// the learner, the banner shows the guard's message (statistic, step, last good checkpoint) and
// offers a fork from that checkpoint through the run browser's fork dialog and mechanism.
#include <QDir>

#include "app/studio/main_window.h"
#include "app/studio/run_actions_controller.h"
#include "app/studio/training_controller.h"
#include "widgets/common/divergence_banner.h"

namespace dojo::app {

void MainWindow::connectDivergenceBanner() {
  // Show once per diverged run, with a log line; the run's folder and checkpoint are kept for the fork.
  connect(m_controller, &TrainingController::stateUpdated, this, [this](const core::SessionState& state) {
    if (!state.diverged) return;
    const QString run = m_controller->runDirectory();
    if (run.isEmpty() || run == m_divergedRun) return;
    m_divergedRun = run;
    m_divergedCheckpoint = state.lastGoodCheckpoint.empty()
                               ? QString()
                               : QDir(run).filePath(QString::fromStdString(state.lastGoodCheckpoint));
    const QString message = QString::fromStdString(state.divergenceMessage);
    m_divergenceBanner->showDivergence(message, !m_divergedCheckpoint.isEmpty());
    appendLog(tr("Training diverged: %1").arg(message), true);
  });
  connect(m_divergenceBanner, &widgets::DivergenceBanner::forkRequested, this,
          [this] { forkFromLastGoodCheckpoint(); });
  // A run adopted from the browser (a fork, a continue) is not the diverged one.
  connect(m_runActions, &RunActionsController::runAdopted, m_divergenceBanner, &QWidget::hide);
}

bool MainWindow::forkFromLastGoodCheckpoint() {
  if (m_divergedRun.isEmpty() || m_divergedCheckpoint.isEmpty()) return false;
  const bool forked = m_runActions->forkRunInteractively(m_divergedRun, m_divergedCheckpoint);
  if (forked) m_divergenceBanner->hide();
  return forked;
}

}  // namespace dojo::app
