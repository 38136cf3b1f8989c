#include "app/studio/main_window.h"
#include "core/base/resource_dir.h"

#include <QAction>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFontDatabase>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTime>
#include <QTimer>
#include <QToolBar>

#include "app/app_catalog.h"
#include "app/studio/autoencoder_window.h"
#include "app/studio/export_controller.h"
#include "app/studio/maze_editor_widget.h"
#include "app/studio/model_play_controller.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/replay_window.h"
#include "app/studio/run_config_sections.h"
#include "app/studio/session_actions_controller.h"
#include "app/studio/session_status_controller.h"
#include "app/studio/studio_workspace.h"
#include "app/studio/study_window.h"
#include "app/studio/sweep_window.h"
#include "widgets/camera/camera_view_widget.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/params/param_panel.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::app {

namespace {

// Viewport refreshes per second.
constexpr int kPoseIntervalMs = 33;

}  // namespace

MainWindow::MainWindow(const QString& workspace, QWidget* parent) : QMainWindow(parent) {
  // The data, the session and the controllers over them; then the views laid out around them.
  setWindowTitle(tr("RoboDojo Studio"));
  m_model = new widgets::MetricSeriesModel(this);
  m_controller = new TrainingController(workspace, m_model, this);
  m_viewport = new widgets::ViewportWidget(this);
  m_sessionActions = new SessionActionsController(m_controller, this);
  buildCentralTabs();
  buildDocks();
  m_runActions = new RunActionsController(m_controller, m_model, m_runs, this);
  m_exports = new ExportController(m_controller, m_model, m_plots, m_runs, this);
  m_modelPlay = new ModelPlayController(m_controller, this, statusBar());
  buildToolbarAndMenus();
  m_status = new SessionStatusController(m_controller, statusBar());
  connectControllers();

  // The viewport takes the newest poses at 30 Hz.
  m_poseTimer = new QTimer(this);
  m_poseTimer->setInterval(kPoseIntervalMs);
  connect(m_poseTimer, &QTimer::timeout, this, [this] {
    core::PoseSnapshot poses;
    if (m_controller->takeLatestPoses(poses)) m_viewport->setPoses(poses);
    takeCameraFrames();
  });
  m_poseTimer->start();

  // The default session: the two-arm reach with CACLA, else the first scene with its default.
  try {
    setConfig(presetConfig("bimanual_reach", "cacla"));
  } catch (const std::exception& e) {
    appendLog(tr("Cannot load the bimanual_reach + CACLA preset: %1").arg(e.what()), true);
    for (const core::SceneEntry& scene : appCatalog().scenes.entries()) {
      try {
        setConfig(presetConfig(scene.id, ""));
        break;
      } catch (const std::exception&) {
      }
    }
  }
  m_params->setTrainingActive(m_controller->isSessionActive());
  appendLog(tr("Workspace: %1").arg(workspace), false);

  // The run browser lists <workspace>/runs; runs a crash interrupted are offered for resuming.
  m_runs->setFolder(workspaceRunsFolder(workspace));
  if (m_runActions->flagInterruptedRuns()) m_runsDock->raise();

  // The scene editor follows the session's scene file and offers a crash's unsaved edits.
  connectSceneEditor();
  connectDivergenceBanner();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildToolbarAndMenus() {
  // The session toolbar: new, the run commands, the speed.
  SessionActionsController* actions = m_sessionActions;
  auto* toolbar = addToolBar(tr("Session"));
  toolbar->setObjectName("sessionToolbar");
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->setMovable(false);
  toolbar->addAction(actions->newSessionAction());
  toolbar->addSeparator();
  for (QAction* action : {actions->trainAction(), actions->pauseAction(), actions->stepAction(),
                          actions->stepUpdateAction(), actions->stopAction()})
    toolbar->addAction(action);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr(" Speed "), this));
  toolbar->addWidget(actions->speedCombo());
  // While a model plays: play it again from the start, record its episodes.
  toolbar->addAction(m_modelPlay->restartAction());
  toolbar->addAction(m_modelPlay->recordAction());
  for (QAction* action : {m_modelPlay->restartAction(), m_modelPlay->recordAction()}) action->setVisible(false);

  // File: configs, replays (in a player window of their own), studies, quit.
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(actions->newSessionAction());
  file->addAction(actions->openConfigAction());
  // A policy-only model file (resources/models/, robodojo export) played in a scene, no training.
  file->addAction(m_modelPlay->openAction());
  file->addAction(tr("Open replay…"), this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open replay"), workspaceRunsFolder(m_controller->workspace()),
                                     tr("Replays (*.dreplay);;All files (*)"));
    if (!path.isEmpty()) showReplayWindow(path, this);
  });
  // A study folder (robodojo study --out DIR) opens its aggregate table and curves.
  file->addAction(tr("Open study…"), this, [this] { showStudyWindow(this); });
  // A sweep folder (robodojo sweep --out DIR): trials, history, scatter, importances; a trial opens as a run.
  const auto openTrialRun = [this](const QString& runDir) { openRunPlots({runDir}); };
  file->addAction(tr("Open sweep…"), this, [this, openTrialRun] { showSweepWindow(this, {}, openTrialRun); });
  file->addAction(tr("Start sweep…"), this,
                  [this, openTrialRun] { startSweepFromStudio(this, m_controller->workspace(), openTrialRun); });
  file->addSeparator();
  auto* quitAction = new QAction(tr("Quit"), this);
  quitAction->setShortcut(QKeySequence::Quit);
  connect(quitAction, &QAction::triggered, this, &QWidget::close);
  file->addAction(quitAction);

  // Session: the run commands again.
  QMenu* session = menuBar()->addMenu(tr("&Session"));
  for (QAction* action : {actions->trainAction(), actions->pauseAction(), actions->stepAction(),
                          actions->stepUpdateAction(), actions->stopAction()})
    session->addAction(action);

  // Tools with windows of their own: the maze editor (with value heatmaps) and steps-to-goal plots.
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("Maze editor…"), this, [this] { showMazeEditor(this); });
  tools->addAction(tr("Steps to goal of a maze run…"), this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Maze run folder"), workspaceRunsFolder(m_controller->workspace()));
    if (!dir.isEmpty()) showRunStepsToGoal(this, dir);
  });
  tools->addAction(tr("Autoencoder…"), this, [this] { showAutoencoderWindow(this); });

  // View: each dock on and off; Export: the export controller's actions.
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : {m_paramDock, m_plotDock, m_runsDock, m_logDock, m_cameraDock})
    view->addAction(dock->toggleViewAction());
  m_exports->populateMenu(menuBar()->addMenu(tr("E&xport")));
}

void MainWindow::buildDocks() {
  // Parameters down the left side; plots and log side by side under the view.
  m_params = new widgets::ParamPanel(this);
  m_paramDock = new QDockWidget(tr("Parameters"), this);
  m_paramDock->setObjectName("parametersDock");
  m_paramDock->setWidget(m_params);
  addDockWidget(Qt::LeftDockWidgetArea, m_paramDock);

  // The key list starts folded away so the plots get the width (the Keys button shows it).
  m_plots = new widgets::PlotPanel(m_model, this);
  m_plots->setColumns(2);
  m_plots->setKeyListVisible(false);
  m_plotDock = new QDockWidget(tr("Plots"), this);
  m_plotDock->setObjectName("plotsDock");
  m_plotDock->setWidget(m_plots);
  addDockWidget(Qt::BottomDockWidgetArea, m_plotDock);

  m_log = new QPlainTextEdit(this);
  m_log->setReadOnly(true);
  m_log->setMaximumBlockCount(5000);
  m_log->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  m_logDock = new QDockWidget(tr("Log"), this);
  m_logDock->setObjectName("logDock");
  m_logDock->setWidget(m_log);
  addDockWidget(Qt::BottomDockWidgetArea, m_logDock);
  splitDockWidget(m_plotDock, m_logDock, Qt::Horizontal);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);

  // The run browser shares the plots' place (a tab beside them).
  m_runs = new widgets::RunBrowserWidget(this);
  m_runsDock = new QDockWidget(tr("Runs"), this);
  m_runsDock->setObjectName("runsDock");
  m_runsDock->setWidget(m_runs);
  addDockWidget(Qt::BottomDockWidgetArea, m_runsDock);
  tabifyDockWidget(m_plotDock, m_runsDock);
  m_plotDock->raise();

  // The cameras on the right, hidden until a scene with cameras hands out frames.
  m_cameraView = new widgets::CameraViewWidget(this);
  m_cameraDock = new QDockWidget(tr("Cameras"), this);
  m_cameraDock->setObjectName("camerasDock");
  m_cameraDock->setWidget(m_cameraView);
  addDockWidget(Qt::RightDockWidgetArea, m_cameraDock);
  m_cameraDock->hide();
}

void MainWindow::takeCameraFrames() {
  // New frames: shown (the dock opens once per scene with cameras); none: the scene has no cameras.
  std::vector<core::CameraFrame> frames;
  if (!m_controller->takeLatestCameraFrames(frames)) return;
  if (frames.empty()) {
    m_cameraView->clear();
    m_cameraDock->hide();
    m_cameraDockShown = false;
    return;
  }
  m_cameraView->setFrames(frames);
  if (!m_cameraDockShown) {
    m_cameraDock->show();
    m_cameraDockShown = true;
  }
}

void MainWindow::connectControllers() {
  // Session actions: New and Open show their dialogs here; the rest the controller handles.
  connect(m_sessionActions->newSessionAction(), &QAction::triggered, this, &MainWindow::newSessionInteractively);
  connect(m_sessionActions->openConfigAction(), &QAction::triggered, this, &MainWindow::openConfigInteractively);

  // Viewport → session: Ctrl+drag pushes a body of the running session.
  m_viewport->setPushEnabled(true);
  connect(m_viewport, &widgets::ViewportWidget::pushMoved, m_controller, &TrainingController::push);
  connect(m_viewport, &widgets::ViewportWidget::pushReleased, m_controller, &TrainingController::endPush);

  // Controller → window: log lines, Restart locks, config and scene changes.
  connect(m_controller, &TrainingController::message, this, &MainWindow::appendLog);
  connect(m_controller, &TrainingController::phaseChanged, this,
          [this] { m_params->setTrainingActive(m_controller->isSessionActive()); });
  connect(m_controller, &TrainingController::configChanged, this, &MainWindow::rebuildParams);
  connect(m_controller, &TrainingController::sceneChanged, this, &MainWindow::showScene);

  // Parameters: the panel's section keys are the config's section names, both ways.
  connect(m_params, &widgets::ParamPanel::paramEdited, this, &MainWindow::onParamEdited);
  connect(m_controller, &TrainingController::paramChanged, this,
          [this](const QString& section, const QString& key, const core::ParamValue& value) {
            m_params->setValue(section, key, value);
          });

  // Run actions and exports report through the window's log and message hook.
  connect(m_runActions, &RunActionsController::problem, this, &MainWindow::showMessage);
  connect(m_runActions, &RunActionsController::logMessage, this, &MainWindow::appendLog);
  connect(m_runActions, &RunActionsController::plotsWanted, m_plotDock, &QDockWidget::raise);
  connect(m_runActions, &RunActionsController::runAdopted, this,
          [this](const QString& run) { setWindowTitle(tr("RoboDojo Studio — %1").arg(run)); });
  connect(m_runActions, &RunActionsController::openRecordingRequested, this, &MainWindow::openRecordingRequested);
  connect(m_exports, &ExportController::problem, this, &MainWindow::showMessage);
  connect(m_modelPlay, &ModelPlayController::problem, this, &MainWindow::showMessage);
  connect(m_modelPlay, &ModelPlayController::logMessage, this, &MainWindow::appendLog);
  // Playing a model: its actions show, the title names it, and it is watched at the scene's own pace.
  connect(m_controller, &TrainingController::playChanged, this, [this] {
    const bool playing = m_controller->isPlaying();
    for (QAction* action : {m_modelPlay->restartAction(), m_modelPlay->recordAction()}) action->setVisible(playing);
    if (!playing) return;
    setWindowTitle(tr("RoboDojo Studio — %1").arg(m_modelPlay->modelPath()));
    speedCombo()->setCurrentIndex(static_cast<int>(TrainingSpeed::RealTime));
  });
  connect(m_exports, &ExportController::logMessage, this, &MainWindow::appendLog);
}

void MainWindow::setQuestionHook(QuestionHook hook) { m_runActions->setQuestionHook(std::move(hook)); }

void MainWindow::setForkEditHook(ForkEditHook hook) { m_runActions->setForkEditHook(std::move(hook)); }

void MainWindow::setConfig(const core::RunConfig& config) {
  m_controller->setConfig(config);
  setWindowTitle(tr("RoboDojo Studio — %1 / %2")
                     .arg(QString::fromStdString(config.sceneId), QString::fromStdString(config.algorithmId)));
}

void MainWindow::rebuildParams() {
  // One section per config section, from the controller's config (a played model has no algorithm to tune).
  showRunConfig(*m_params, m_controller->config(), !m_controller->isPlaying());
  m_params->setTrainingActive(m_controller->isSessionActive());
}

void MainWindow::showScene() {
  m_viewport->setRenderDescription(m_controller->renderDescription());
  core::PoseSnapshot poses;
  if (m_controller->takeLatestPoses(poses)) m_viewport->setPoses(poses);
  takeCameraFrames();
}

void MainWindow::onParamEdited(const QString& section, const QString& key, const core::ParamValue& newValue,
                               const core::ParamValue& oldValue) {
  // The section key names the config section; a refused edit goes back to the old value.
  if (!m_controller->editParam(section, key, newValue)) m_params->setValue(section, key, oldValue);
}

void MainWindow::appendLog(const QString& text, bool error) {
  const QString stamp = QTime::currentTime().toString("hh:mm:ss");
  if (error)
    m_log->appendHtml(QString("<span style='color:#c62828'>%1  %2</span>").arg(stamp, text.toHtmlEscaped()));
  else
    m_log->appendHtml(QString("<span>%1  %2</span>").arg(stamp, text.toHtmlEscaped()));
}

void MainWindow::showMessage(const QString& title, const QString& text) {
  appendLog(title + ": " + text, true);
  if (m_messageHook)
    m_messageHook(title, text);
  else
    QMessageBox::warning(this, title, text);
}

bool MainWindow::openConfig(const QString& path) {
  // Resolve with the presets underneath; any problem is shown and the current session stays.
  core::RunConfigSources sources;
  sources.file = path.toStdString();
  sources.presetDir = (core::resourceDir() / "configs").string();
  try {
    core::RunConfig config = core::resolveRunConfig(appCatalog(), sources);
    setConfig(config);
    appendLog(tr("Opened %1").arg(path), false);
    return true;
  } catch (const std::exception& e) {
    showMessage(tr("Cannot open config"), QString("%1\n\n%2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
}

void MainWindow::openConfigInteractively() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open run config"),
                                                    QString::fromStdString((core::resourceDir() / "configs").string()),
                                                    tr("Run configs (*.yaml *.yml);;All files (*)"));
  if (!path.isEmpty()) openConfig(path);
}

void MainWindow::newSessionInteractively() {
  NewSessionDialog dialog(QString::fromStdString(m_controller->config().sceneId),
                          QString::fromStdString(m_controller->config().algorithmId), this);
  if (dialog.exec() != QDialog::Accepted) return;
  try {
    if (auto config = dialog.config()) setConfig(*config);
  } catch (const std::exception& e) {
    showMessage(tr("Cannot create the session"), QString::fromUtf8(e.what()));
  }
}

// The controllers' operations, kept on the window for callers that hold only the window.
bool MainWindow::openRunPlots(const QStringList& runDirs) { return m_runActions->openRunPlots(runDirs); }
bool MainWindow::continueRun(const QString& runDir, const QString& checkpoint) {
  return m_runActions->continueRun(runDir, checkpoint);
}
bool MainWindow::forkRun(const QString& runDir, const QString& checkpoint, const core::RunConfig& config) {
  return m_runActions->forkRun(runDir, checkpoint, config);
}
bool MainWindow::forkRunInteractively(const QString& runDir, const QString& checkpoint) {
  return m_runActions->forkRunInteractively(runDir, checkpoint);
}
QString MainWindow::subjectRunDirectory() const { return m_exports->subjectRunDirectory(); }
bool MainWindow::exportCurrentPlot(const QString& path, widgets::ImageFormat format) {
  return m_exports->exportCurrentPlot(path, format);
}
bool MainWindow::exportCurrentPlotCsv(const QString& path) { return m_exports->exportCurrentPlotCsv(path); }
bool MainWindow::exportAllPlots(const QString& folder) { return m_exports->exportAllPlots(folder); }
bool MainWindow::exportReport(const QString& folder) { return m_exports->exportReport(folder); }
bool MainWindow::exportModel(const QString& source, const QString& path) {
  return m_exports->exportModel(source, path);
}
bool MainWindow::exportCheckpoint(const QString& source, const QString& path) {
  return m_exports->exportCheckpoint(source, path);
}
QComboBox* MainWindow::speedCombo() const { return m_sessionActions->speedCombo(); }
QAction* MainWindow::newSessionAction() const { return m_sessionActions->newSessionAction(); }
QAction* MainWindow::trainAction() const { return m_sessionActions->trainAction(); }
QAction* MainWindow::pauseAction() const { return m_sessionActions->pauseAction(); }
QAction* MainWindow::stepAction() const { return m_sessionActions->stepAction(); }
QAction* MainWindow::stepUpdateAction() const { return m_sessionActions->stepUpdateAction(); }
QAction* MainWindow::stopAction() const { return m_sessionActions->stopAction(); }

void MainWindow::showEvent(QShowEvent* event) {
  // On the first show the docks take their share of the real window width; the view gets the rest.
  QMainWindow::showEvent(event);
  if (m_docksSized) return;
  m_docksSized = true;
  const int side = std::max(340, width() * 27 / 100);
  const int rest = width() - side;
  resizeDocks({m_paramDock, m_plotDock, m_logDock}, {side, rest * 66 / 100, rest * 34 / 100}, Qt::Horizontal);
  resizeDocks({m_plotDock}, {height() * 46 / 100}, Qt::Vertical);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Unsaved scene edits: save, discard or keep the window open.
  if (!m_sceneEditor->confirmClose()) {
    event->ignore();
    return;
  }
  // During a run: stop (checkpointing first) and close, or cancel the close.
  if (m_controller->isSessionActive()) {
    bool stop = false;
    if (m_closeHook) {
      stop = m_closeHook();
    } else {
      QMessageBox box(QMessageBox::Question, tr("Training in progress"),
                      tr("A run is in progress. Stop it (a checkpoint is written first) and close?"),
                      QMessageBox::NoButton, this);
      QPushButton* stopButton = box.addButton(tr("Stop and close"), QMessageBox::AcceptRole);
      box.addButton(QMessageBox::Cancel);
      box.exec();
      stop = box.clickedButton() == stopButton;
    }
    if (!stop) {
      event->ignore();
      return;
    }
    m_controller->stopAndWait();
  }
  event->accept();
}

}  // namespace dojo::app
