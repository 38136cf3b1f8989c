#include "app/studio/run_actions_controller.h"
#include "app/app_catalog.h"

#include <QDir>
#include <QFileInfo>
#include <QMessageBox>

#include "app/studio/fork_run_dialog.h"
#include "app/studio/replay_window.h"
#include "app/studio/studio_workspace.h"
#include "app/studio/training_controller.h"
#include "core/train/checkpoint.h"
#include "core/train/run_fork.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/runs/run_metrics_loader.h"
#include "widgets/runs/run_record.h"

namespace dojo::app {

RunActionsController::RunActionsController(TrainingController* controller, widgets::MetricSeriesModel* model,
                                           widgets::RunBrowserWidget* browser, QWidget* dialogParent)
    : QObject(dialogParent),
      m_controller(controller),
      m_model(model),
      m_browser(browser),
      m_dialogParent(dialogParent) {
  // The browser's requests, one slot each.
  connect(browser, &widgets::RunBrowserWidget::openPlotsRequested, this, &RunActionsController::openRunPlots);
  connect(browser, &widgets::RunBrowserWidget::continueRequested, this,
          [this](const QString& runDir, const QString& checkpoint) { continueRun(runDir, checkpoint); });
  connect(browser, &widgets::RunBrowserWidget::forkRequested, this, &RunActionsController::forkRunInteractively);
  connect(browser, &widgets::RunBrowserWidget::problemFound, this, &RunActionsController::problem);
  connect(browser, &widgets::RunBrowserWidget::openRecordingRequested, this, &RunActionsController::playRecording);
}

QString RunActionsController::runsFolder() const { return workspaceRunsFolder(m_controller->workspace()); }

bool RunActionsController::ask(const QString& title, const QString& text) {
  if (m_questionHook) return m_questionHook(title, text);
  return QMessageBox::question(m_dialogParent, title, text) == QMessageBox::Yes;
}

bool RunActionsController::flagInterruptedRuns() {
  // Crash recovery: name each interrupted run in the log and select the first.
  const std::vector<widgets::RunRecord> interrupted = m_browser->interruptedRuns();
  for (const widgets::RunRecord& run : interrupted)
    emit logMessage(
        tr("Run %1 was interrupted at step %2; select it under Runs and press Resume").arg(run.id).arg(run.steps),
        true);
  if (interrupted.empty()) return false;
  m_browser->selectRuns({interrupted.front().path});
  return true;
}

bool RunActionsController::openRunPlots(const QStringList& runDirs) {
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
      emit problem(tr("Cannot open the run"), error);
      ok = false;
    }
  }
  emit plotsWanted();
  return ok;
}

bool RunActionsController::continueRun(const QString& runDir, const QString& checkpoint) {
  const QString cannot = tr("Cannot continue the run");
  const widgets::RunRecord record = widgets::readRunRecord(runDir);
  if (record.status == widgets::RunStatus::Unreadable) {
    emit problem(cannot, QString("%1\n\n%2").arg(runDir, record.problem));
    return false;
  }
  if (record.status == widgets::RunStatus::Running) {
    emit problem(cannot, tr("%1\n\nThe run is still running.").arg(runDir));
    return false;
  }
  // An older checkpoint gives up the newer ones; a finished run needs more steps to do.
  if (!checkpoint.isEmpty()) {
    long long chosenStep = 0;
    try {
      chosenStep = core::readCheckpoint(checkpoint.toStdString()).steps;
    } catch (const std::exception& e) {
      emit problem(cannot, QString("%1\n\n%2").arg(checkpoint, QString::fromUtf8(e.what())));
      return false;
    }
    int newer = 0;
    for (const widgets::CheckpointEntry& c : record.checkpoints) newer += c.step > chosenStep;
    if (newer > 0 && !ask(tr("Continue from an older checkpoint"),
                          tr("Continuing %1 from %2 deletes its %3 newer checkpoint(s) and the log lines after it. "
                             "Fork instead to keep them. Continue?")
                              .arg(record.id, QFileInfo(checkpoint).fileName())
                              .arg(newer)))
      return false;
  }
  std::vector<core::ConfigOverride> overrides;
  if (record.status == widgets::RunStatus::Finished && record.totalSteps > 0)
    overrides.push_back({"trainer.steps", std::to_string(record.totalSteps * 2), "continue"});
  if (m_controller->isSessionActive() &&
      !ask(tr("Stop the current run"),
           tr("A run is in progress. Stop it (a checkpoint is written first) and continue %1?").arg(record.id)))
    return false;
  m_controller->stopAndWait();
  try {
    std::unique_ptr<core::Session> session =
        core::continueRun(appCatalog(), runDir.toStdString(), checkpoint.toStdString(), overrides);
    if (!m_controller->adoptSession(std::move(session))) return false;
  } catch (const std::exception& e) {
    emit problem(cannot, QString("%1\n\n%2").arg(runDir, QString::fromUtf8(e.what())));
    return false;
  }
  emit runAdopted(record.id);
  m_controller->train();
  m_browser->refresh();
  emit plotsWanted();
  return true;
}

QString RunActionsController::freshForkDirectory(const QString& parentDir) const {
  const QString stem = QFileInfo(parentDir).fileName() + "-fork";
  const QDir runs(runsFolder());
  QString candidate = runs.filePath(stem);
  for (int n = 2; QFileInfo::exists(candidate); ++n) candidate = runs.filePath(stem + "-" + QString::number(n));
  return candidate;
}

bool RunActionsController::forkRunInteractively(const QString& runDir, const QString& checkpoint) {
  // The checkpoint's own config is the starting point of the edits.
  core::RunConfig base;
  try {
    base = core::checkpointConfig(appCatalog(), checkpoint.toStdString());
  } catch (const std::exception& e) {
    emit problem(tr("Cannot fork the run"), QString("%1\n\n%2").arg(checkpoint, QString::fromUtf8(e.what())));
    return false;
  }
  const QString title =
      tr("Fork of <b>%1</b> from <b>%2</b>").arg(QFileInfo(runDir).fileName(), QFileInfo(checkpoint).fileName());
  std::optional<core::RunConfig> edited;
  if (m_forkHook) {
    edited = m_forkHook(base, title);
  } else {
    ForkRunDialog dialog(base, title, m_dialogParent);
    if (dialog.exec() == QDialog::Accepted) edited = dialog.config();
  }
  return edited && forkRun(runDir, checkpoint, *edited);
}

bool RunActionsController::forkRun(const QString& runDir, const QString& checkpoint, const core::RunConfig& config) {
  if (m_controller->isSessionActive() &&
      !ask(tr("Stop the current run"),
           tr("A run is in progress. Stop it (a checkpoint is written first) and start the fork?")))
    return false;
  m_controller->stopAndWait();
  const QString forkDir = freshForkDirectory(runDir);
  try {
    QDir().mkpath(runsFolder());
    std::unique_ptr<core::Session> session =
        core::forkRun(appCatalog(), runDir.toStdString(), checkpoint.toStdString(), config, forkDir.toStdString());
    if (!m_controller->adoptSession(std::move(session))) return false;
  } catch (const std::exception& e) {
    emit problem(tr("Cannot fork the run"), QString("%1\n\n%2").arg(checkpoint, QString::fromUtf8(e.what())));
    return false;
  }
  emit logMessage(
      tr("Forked %1 from %2 into %3").arg(QFileInfo(runDir).fileName(), QFileInfo(checkpoint).fileName(), forkDir),
      false);
  emit runAdopted(QFileInfo(forkDir).fileName());
  m_controller->train();
  m_browser->refresh();
  m_browser->selectRuns({QFileInfo(forkDir).absoluteFilePath()});
  emit plotsWanted();
  return true;
}

void RunActionsController::playRecording(const QString& path) {
  // Whoever owns a replay player hears of it; the studio opens one window of its own as well.
  emit logMessage(tr("Play recording %1").arg(path), false);
  emit openRecordingRequested(path);
  if (!showReplayWindow(path, m_dialogParent)) emit logMessage(tr("Cannot open the recording %1").arg(path), true);
}

}  // namespace dojo::app
