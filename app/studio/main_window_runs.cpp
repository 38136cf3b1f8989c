// MainWindow, part 3: run actions — opening runs' plots, continue, fork, interrupted runs.
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QMessageBox>

#include "app/app_catalog.h"
#include "app/studio/fork_run_dialog.h"
#include "app/studio/main_window.h"
#include "core/train/checkpoint.h"
#include "core/train/run_fork.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/runs/run_metrics_loader.h"
#include "widgets/runs/run_record.h"

namespace dojo::app {

QString MainWindow::runsFolder() const { return QDir(m_controller->workspace()).filePath("runs"); }

bool MainWindow::ask(const QString& title, const QString& text) {
  if (m_questionHook) return m_questionHook(title, text);
  return QMessageBox::question(this, title, text) == QMessageBox::Yes;
}

void MainWindow::flagInterruptedRuns() {
  // Crash recovery: name each interrupted run in the log and bring the browser forward.
  const std::vector<widgets::RunRecord> interrupted = m_runs->interruptedRuns();
  for (const widgets::RunRecord& run : interrupted)
    appendLog(
        QString("Run %1 was interrupted at step %2; select it under Runs and press Resume").arg(run.id).arg(run.steps),
        true);
  if (!interrupted.empty()) {
    m_runsDock->raise();
    m_runs->selectRuns({interrupted.front().path});
  }
}

bool MainWindow::openRunPlots(const QStringList& runDirs) {
  // Runs loaded before (not the session's own) make way for the new selection.
  const QString live = m_controller->runId();
  QStringList wanted;
  for (const QString& dir : runDirs) wanted << widgets::runDisplayName(dir);
  for (const QString& id : m_model->runIds())
    if (id != live && !wanted.contains(id)) m_model->removeRun(id);
  bool ok = true;
  for (const QString& dir : runDirs) {
    const QString id = widgets::runDisplayName(dir);
    if (id == live) {
      m_model->setRunVisible(id, true);
      continue;
    }
    QString error;
    if (!widgets::openRunInModel(*m_model, dir, id, &error)) {
      showMessage("Cannot open the run", error);
      ok = false;
    }
  }
  m_plotDock->raise();
  return ok;
}

bool MainWindow::continueRun(const QString& runDir, const QString& checkpoint) {
  const widgets::RunRecord record = widgets::readRunRecord(runDir);
  if (record.status == widgets::RunStatus::Unreadable) {
    showMessage("Cannot continue the run", QString("%1\n\n%2").arg(runDir, record.problem));
    return false;
  }
  if (record.status == widgets::RunStatus::Running) {
    showMessage("Cannot continue the run", QString("%1\n\nThe run is still running.").arg(runDir));
    return false;
  }
  // An older checkpoint gives up the newer ones; a finished run needs more steps to do.
  if (!checkpoint.isEmpty()) {
    long long chosenStep = 0;
    try {
      chosenStep = core::readCheckpoint(checkpoint.toStdString()).steps;
    } catch (const std::exception& e) {
      showMessage("Cannot continue the run", QString("%1\n\n%2").arg(checkpoint, QString::fromUtf8(e.what())));
      return false;
    }
    int newer = 0;
    for (const widgets::CheckpointEntry& c : record.checkpoints) newer += c.step > chosenStep;
    if (newer > 0 &&
        !ask("Continue from an older checkpoint",
             QString("Continuing %1 from %2 deletes its %3 newer checkpoint(s) and the log lines after it. "
                     "Fork instead to keep them. Continue?")
                 .arg(record.id, QFileInfo(checkpoint).fileName())
                 .arg(newer)))
      return false;
  }
  std::vector<core::ConfigOverride> overrides;
  if (record.status == widgets::RunStatus::Finished && record.totalSteps > 0)
    overrides.push_back({"trainer.steps", std::to_string(record.totalSteps * 2), "continue"});
  if (m_controller->isSessionActive() &&
      !ask("Stop the current run",
           "A run is in progress. Stop it (a checkpoint is written first) and continue " + record.id + "?"))
    return false;
  m_controller->stopAndWait();
  try {
    std::unique_ptr<core::Session> session =
        core::continueRun(appCatalog(), runDir.toStdString(), checkpoint.toStdString(), overrides);
    if (!m_controller->adoptSession(std::move(session))) return false;
  } catch (const std::exception& e) {
    showMessage("Cannot continue the run", QString("%1\n\n%2").arg(runDir, QString::fromUtf8(e.what())));
    return false;
  }
  setWindowTitle(QString("RoboDojo Studio — %1").arg(record.id));
  m_controller->train();
  m_runs->refresh();
  m_plotDock->raise();
  return true;
}

QString MainWindow::freshForkDirectory(const QString& parentDir) const {
  const QString stem = QFileInfo(parentDir).fileName() + "-fork";
  const QDir runs(runsFolder());
  QString candidate = runs.filePath(stem);
  for (int n = 2; QFileInfo::exists(candidate); ++n) candidate = runs.filePath(stem + "-" + QString::number(n));
  return candidate;
}

bool MainWindow::forkRunInteractively(const QString& runDir, const QString& checkpoint) {
  // The checkpoint's own config is the starting point of the edits.
  core::RunConfig base;
  try {
    base = core::checkpointConfig(appCatalog(), checkpoint.toStdString());
  } catch (const std::exception& e) {
    showMessage("Cannot fork the run", QString("%1\n\n%2").arg(checkpoint, QString::fromUtf8(e.what())));
    return false;
  }
  const QString title =
      QString("Fork of <b>%1</b> from <b>%2</b>").arg(QFileInfo(runDir).fileName(), QFileInfo(checkpoint).fileName());
  std::optional<core::RunConfig> edited;
  if (m_forkHook) {
    edited = m_forkHook(base, title);
  } else {
    ForkRunDialog dialog(base, title, this);
    if (dialog.exec() == QDialog::Accepted) edited = dialog.config();
  }
  return edited && forkRun(runDir, checkpoint, *edited);
}

bool MainWindow::forkRun(const QString& runDir, const QString& checkpoint, const core::RunConfig& config) {
  if (m_controller->isSessionActive() &&
      !ask("Stop the current run", "A run is in progress. Stop it (a checkpoint is written first) and start the fork?"))
    return false;
  m_controller->stopAndWait();
  const QString forkDir = freshForkDirectory(runDir);
  try {
    QDir().mkpath(runsFolder());
    std::unique_ptr<core::Session> session =
        core::forkRun(appCatalog(), runDir.toStdString(), checkpoint.toStdString(), config, forkDir.toStdString());
    if (!m_controller->adoptSession(std::move(session))) return false;
  } catch (const std::exception& e) {
    showMessage("Cannot fork the run", QString("%1\n\n%2").arg(checkpoint, QString::fromUtf8(e.what())));
    return false;
  }
  appendLog(
      QString("Forked %1 from %2 into %3").arg(QFileInfo(runDir).fileName(), QFileInfo(checkpoint).fileName(), forkDir),
      false);
  setWindowTitle(QString("RoboDojo Studio — %1").arg(QFileInfo(forkDir).fileName()));
  m_controller->train();
  m_runs->refresh();
  m_runs->selectRuns({QFileInfo(forkDir).absoluteFilePath()});
  m_plotDock->raise();
  return true;
}

}  // namespace dojo::app
