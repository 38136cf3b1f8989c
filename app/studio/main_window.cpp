#include "app/studio/main_window.h"

#include <cmath>
#include <filesystem>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QStyle>
#include <QTime>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>

#include "app/app_catalog.h"
#include "app/studio/maze_editor_widget.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/replay_window.h"
#include "app/studio/study_window.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/params/param_panel.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::app {

namespace {

// Panel section titles and the config sections they edit, in display order.
const std::vector<std::pair<QString, std::string>> kSections = {
    {"Scene", "scene"}, {"Algorithm", "algorithm"}, {"Reward", "reward"}, {"Trainer", "trainer"}};

// Viewport refreshes per second.
constexpr int kPoseIntervalMs = 33;

}  // namespace

QString formatDuration(double seconds) {
  if (seconds < 0.0 || !std::isfinite(seconds)) return QString::fromUtf8("—");
  const long long total = static_cast<long long>(seconds + 0.5);
  if (total >= 3600) return QString("%1h %2m").arg(total / 3600).arg((total / 60) % 60, 2, 10, QChar('0'));
  if (total >= 60) return QString("%1m %2s").arg(total / 60).arg(total % 60, 2, 10, QChar('0'));
  return QString("%1s").arg(total);
}

MainWindow::MainWindow(const QString& workspace, QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("RoboDojo Studio");
  m_model = new widgets::MetricSeriesModel(this);
  m_controller = new TrainingController(workspace, m_model, this);
  m_viewport = new widgets::ViewportWidget(this);
  buildCentralTabs();
  buildActions();
  buildDocks();
  buildExportMenu();
  buildStatusBar();

  // Controller → window: log lines, phase, config and scene changes, state.
  connect(m_controller, &TrainingController::message, this, &MainWindow::appendLog);
  connect(m_controller, &TrainingController::phaseChanged, this, &MainWindow::updateActions);
  connect(m_controller, &TrainingController::configChanged, this, &MainWindow::rebuildParams);
  // A new config shows its own step total until its run reports.
  connect(m_controller, &TrainingController::configChanged, this, [this] {
    if (!m_controller->isSessionActive()) updateStatus({});
  });
  connect(m_controller, &TrainingController::sceneChanged, this, &MainWindow::showScene);
  connect(m_controller, &TrainingController::stateUpdated, this, &MainWindow::updateStatus);
  connect(m_params, &widgets::ParamPanel::paramEdited, this, &MainWindow::onParamEdited);
  connect(m_controller, &TrainingController::paramChanged, this,
          [this](const QString& section, const QString& key, const core::ParamValue& value) {
            for (const auto& [title, sectionName] : kSections)
              if (section.toStdString() == sectionName) m_params->setValue(title, key, value);
          });

  // The viewport takes the newest poses at 30 Hz.
  m_poseTimer = new QTimer(this);
  m_poseTimer->setInterval(kPoseIntervalMs);
  connect(m_poseTimer, &QTimer::timeout, this, [this] {
    core::PoseSnapshot poses;
    if (m_controller->takeLatestPoses(poses)) m_viewport->setPoses(poses);
  });
  m_poseTimer->start();

  // The default session: the two-arm reach with CACLA, else the first scene with its default.
  try {
    setConfig(presetConfig("bimanual_reach", "cacla"));
  } catch (const std::exception& e) {
    appendLog(QString("Cannot load the bimanual_reach + CACLA preset: %1").arg(e.what()), true);
    for (const core::SceneEntry& scene : appCatalog().scenes.entries()) {
      try {
        setConfig(presetConfig(scene.id, ""));
        break;
      } catch (const std::exception&) {
      }
    }
  }
  updateActions();
  appendLog(QString("Workspace: %1").arg(workspace), false);

  // The run browser lists <workspace>/runs; runs a crash interrupted are offered for resuming.
  m_runs->setFolder(runsFolder());
  flagInterruptedRuns();

  // The scene editor follows the session's scene file and offers a crash's unsaved edits.
  connectSceneEditor();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildActions() {
  QStyle* s = style();
  m_newAction = new QAction(s->standardIcon(QStyle::SP_FileIcon), "New session…", this);
  m_newAction->setShortcut(QKeySequence::New);
  m_openAction = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), "Open config…", this);
  m_openAction->setShortcut(QKeySequence::Open);
  m_trainAction = new QAction(s->standardIcon(QStyle::SP_MediaPlay), "Train", this);
  m_trainAction->setToolTip("Start or continue training (Space)");
  m_trainAction->setShortcut(Qt::Key_F5);
  m_pauseAction = new QAction(s->standardIcon(QStyle::SP_MediaPause), "Pause", this);
  m_pauseAction->setShortcut(Qt::Key_F6);
  m_stepAction = new QAction(s->standardIcon(QStyle::SP_MediaSkipForward), "Step", this);
  m_stepAction->setToolTip("Run one env step (every agent once), then pause");
  m_stepAction->setShortcut(Qt::Key_F10);
  m_stepUpdateAction = new QAction(s->standardIcon(QStyle::SP_MediaSeekForward), "Step update", this);
  m_stepUpdateAction->setToolTip("Run until the next learner update, then pause");
  m_stopAction = new QAction(s->standardIcon(QStyle::SP_MediaStop), "Stop", this);
  m_stopAction->setToolTip("End the run (a checkpoint is written)");

  connect(m_newAction, &QAction::triggered, this, &MainWindow::newSessionInteractively);
  connect(m_openAction, &QAction::triggered, this, &MainWindow::openConfigInteractively);
  connect(m_trainAction, &QAction::triggered, m_controller, &TrainingController::train);
  connect(m_pauseAction, &QAction::triggered, m_controller, &TrainingController::pause);
  connect(m_stepAction, &QAction::triggered, m_controller, &TrainingController::stepOnce);
  connect(m_stepUpdateAction, &QAction::triggered, m_controller, &TrainingController::stepUpdate);
  connect(m_stopAction, &QAction::triggered, m_controller, &TrainingController::stop);

  // The speed combo: index order matches TrainingSpeed.
  m_speed = new QComboBox(this);
  m_speed->addItems({"Real time", QString::fromUtf8("×2"), QString::fromUtf8("×10"), "As fast as possible"});
  m_speed->setCurrentIndex(static_cast<int>(TrainingSpeed::Fastest));
  m_speed->setToolTip("Training speed relative to the scene's clock");
  connect(m_speed, &QComboBox::currentIndexChanged, this,
          [this](int index) { m_controller->setSpeed(static_cast<TrainingSpeed>(index)); });

  auto* toolbar = addToolBar("Session");
  toolbar->setObjectName("sessionToolbar");
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->setMovable(false);
  toolbar->addAction(m_newAction);
  toolbar->addSeparator();
  toolbar->addAction(m_trainAction);
  toolbar->addAction(m_pauseAction);
  toolbar->addAction(m_stepAction);
  toolbar->addAction(m_stepUpdateAction);
  toolbar->addAction(m_stopAction);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(" Speed ", this));
  toolbar->addWidget(m_speed);

  QMenu* file = menuBar()->addMenu("&File");
  file->addAction(m_newAction);
  file->addAction(m_openAction);
  // Replays open in a player window of their own, beside the training session.
  file->addAction(QString::fromUtf8("Open replay…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open replay", m_controller->workspace() + "/runs",
                                                      "Replays (*.dreplay);;All files (*)");
    if (!path.isEmpty()) showReplayWindow(path, this);
  });
  // A study folder (robodojo study --out DIR) opens its aggregate table and curves.
  file->addAction(QString::fromUtf8("Open study…"), this, [this] { showStudyWindow(this); });
  file->addSeparator();
  auto* quitAction = new QAction("Quit", this);
  quitAction->setShortcut(QKeySequence::Quit);
  connect(quitAction, &QAction::triggered, this, &QWidget::close);
  file->addAction(quitAction);
  QMenu* session = menuBar()->addMenu("&Session");
  for (QAction* action : {m_trainAction, m_pauseAction, m_stepAction, m_stepUpdateAction, m_stopAction})
    session->addAction(action);

  // Tools with windows of their own: the maze editor (with value heatmaps) and steps-to-goal plots.
  QMenu* tools = menuBar()->addMenu("&Tools");
  tools->addAction(QString::fromUtf8("Maze editor…"), this, [this] { showMazeEditor(this); });
  tools->addAction(QString::fromUtf8("Steps to goal of a maze run…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "Maze run folder", m_controller->workspace() + "/runs");
    if (!dir.isEmpty()) showRunStepsToGoal(this, dir);
  });
}

void MainWindow::buildDocks() {
  // Parameters down the left side; plots and log side by side under the view.
  m_params = new widgets::ParamPanel(this);
  auto* paramDock = m_paramDock = new QDockWidget("Parameters", this);
  paramDock->setObjectName("parametersDock");
  paramDock->setWidget(m_params);
  addDockWidget(Qt::LeftDockWidgetArea, paramDock);

  m_plots = new widgets::PlotPanel(m_model, this);
  m_plots->setColumns(2);
  // The key list starts folded away so the plots get the width (the Keys button shows it).
  bool folded = false;
  for (QToolButton* button : m_plots->findChildren<QToolButton*>()) {
    if (button->isCheckable() && button->text() == m_plots->tr("Keys")) {
      button->setChecked(false);
      folded = true;
    }
  }
  if (!folded) m_plots->keyTree()->hide();
  auto* plotDock = m_plotDock = new QDockWidget("Plots", this);
  plotDock->setObjectName("plotsDock");
  plotDock->setWidget(m_plots);
  addDockWidget(Qt::BottomDockWidgetArea, plotDock);

  m_log = new QPlainTextEdit(this);
  m_log->setReadOnly(true);
  m_log->setMaximumBlockCount(5000);
  m_log->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  auto* logDock = new QDockWidget("Log", this);
  logDock->setObjectName("logDock");
  logDock->setWidget(m_log);
  m_logDock = logDock;
  addDockWidget(Qt::BottomDockWidgetArea, logDock);
  splitDockWidget(plotDock, logDock, Qt::Horizontal);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);

  // The run browser shares the plots' place (a tab beside them).
  m_runs = new widgets::RunBrowserWidget(this);
  m_runsDock = new QDockWidget("Runs", this);
  m_runsDock->setObjectName("runsDock");
  m_runsDock->setWidget(m_runs);
  addDockWidget(Qt::BottomDockWidgetArea, m_runsDock);
  tabifyDockWidget(plotDock, m_runsDock);
  plotDock->raise();
  connect(m_runs, &widgets::RunBrowserWidget::openPlotsRequested, this, &MainWindow::openRunPlots);
  connect(m_runs, &widgets::RunBrowserWidget::continueRequested, this,
          [this](const QString& runDir, const QString& checkpoint) { continueRun(runDir, checkpoint); });
  connect(m_runs, &widgets::RunBrowserWidget::forkRequested, this, &MainWindow::forkRunInteractively);
  connect(m_runs, &widgets::RunBrowserWidget::problemFound, this, &MainWindow::showMessage);
  connect(m_runs, &widgets::RunBrowserWidget::openRecordingRequested, this, [this](const QString& path) {
    appendLog(QString("Play recording %1").arg(path), false);
    emit openRecordingRequested(path);
    if (!showReplayWindow(path, this)) appendLog(QString("Cannot open the recording %1").arg(path), true);
  });

  QMenu* view = menuBar()->addMenu("&View");
  for (QDockWidget* dock : {paramDock, plotDock, m_runsDock, logDock}) view->addAction(dock->toggleViewAction());
}

void MainWindow::buildStatusBar() {
  m_phaseLabel = new QLabel(this);
  m_stepLabel = new QLabel(this);
  m_episodeLabel = new QLabel(this);
  m_returnLabel = new QLabel(this);
  m_speedLabel = new QLabel(this);
  m_etaLabel = new QLabel(this);
  // Each label is as wide as its longest usual text, so the bar does not jump or clip.
  const std::pair<QLabel*, const char*> labels[] = {
      {m_phaseLabel, "Stopping…"},         {m_stepLabel, "Step 10,000,000 / 10,000,000"},
      {m_episodeLabel, "Episode 100,000"}, {m_returnLabel, "Return -10000.0"},
      {m_speedLabel, "100,000 steps/s"},   {m_etaLabel, "ETA 10h 00m"}};
  const QFontMetrics metrics(font());
  for (const auto& [label, sample] : labels) {
    label->setContentsMargins(6, 0, 6, 0);
    label->setMinimumWidth(metrics.horizontalAdvance(QString::fromUtf8(sample)) + 16);
    statusBar()->addPermanentWidget(label);
  }
  updateStatus({});
}

void MainWindow::setConfig(const core::RunConfig& config) {
  m_controller->setConfig(config);
  setWindowTitle(QString("RoboDojo Studio — %1 / %2")
                     .arg(QString::fromStdString(config.sceneId), QString::fromStdString(config.algorithmId)));
}

void MainWindow::rebuildParams() {
  // One section per config section, from the controller's config.
  const core::RunConfig& config = m_controller->config();
  m_params->clear();
  for (const auto& [title, section] : kSections) m_params->addSection(title, config.section(section));
  m_params->setTrainingActive(m_controller->isSessionActive());
}

void MainWindow::showScene() {
  m_viewport->setRenderDescription(m_controller->renderDescription());
  core::PoseSnapshot poses;
  if (m_controller->takeLatestPoses(poses)) m_viewport->setPoses(poses);
}

void MainWindow::onParamEdited(const QString& section, const QString& key, const core::ParamValue& newValue,
                               const core::ParamValue& oldValue) {
  // The panel's title names the config section; a refused edit goes back to the old value.
  std::string name;
  for (const auto& [title, sectionName] : kSections)
    if (title == section) name = sectionName;
  if (!m_controller->editParam(QString::fromStdString(name), key, newValue)) m_params->setValue(section, key, oldValue);
}

void MainWindow::updateActions() {
  // Which commands make sense in each phase; Restart fields lock while a session is active.
  const TrainingController::Phase phase = m_controller->phase();
  const bool active = m_controller->isSessionActive();
  const bool stopping = phase == TrainingController::Phase::Stopping;
  m_trainAction->setEnabled(phase != TrainingController::Phase::Running && !stopping);
  m_pauseAction->setEnabled(phase == TrainingController::Phase::Running);
  m_stepAction->setEnabled(!stopping);
  m_stepUpdateAction->setEnabled(!stopping);
  m_stopAction->setEnabled(active && !stopping);
  m_newAction->setEnabled(!stopping);
  m_openAction->setEnabled(!stopping);
  m_params->setTrainingActive(active);
  static const char* kNames[] = {"Ready", "Training", "Paused", "Stopping…"};
  m_phaseLabel->setText(QString("<b>%1</b>").arg(kNames[static_cast<int>(phase)]));
}

void MainWindow::updateStatus(const core::SessionState& state) {
  // Before the first run the total comes from the config.
  long long total = state.totalSteps;
  const core::ParamSet& trainer = m_controller->config().trainer;
  if (total <= 0 && trainer.has("steps")) total = static_cast<long long>(trainer.number("steps"));
  m_stepLabel->setText(QString("Step %L1 / %L2").arg(state.steps).arg(total));
  m_episodeLabel->setText(QString("Episode %L1").arg(state.episodes));
  m_returnLabel->setText(state.recentEpisodes > 0 ? QString("Return %1").arg(state.meanReturn, 0, 'f', 1)
                                                  : QString("Return —"));
  m_speedLabel->setText(QString("%L1 steps/s").arg(state.stepsPerSecond, 0, 'f', 0));
  m_etaLabel->setText(
      "ETA " + formatDuration(m_controller->phase() == TrainingController::Phase::Running ? state.etaSeconds : -1.0));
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
  sources.presetDir = DOJO_RESOURCE_DIR "/configs";
  try {
    core::RunConfig config = core::resolveRunConfig(appCatalog(), sources);
    setConfig(config);
    appendLog(QString("Opened %1").arg(path), false);
    return true;
  } catch (const std::exception& e) {
    showMessage("Cannot open config", QString("%1\n\n%2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
}

void MainWindow::openConfigInteractively() {
  const QString path = QFileDialog::getOpenFileName(this, "Open run config", DOJO_RESOURCE_DIR "/configs",
                                                    "Run configs (*.yaml *.yml);;All files (*)");
  if (!path.isEmpty()) openConfig(path);
}

void MainWindow::newSessionInteractively() {
  NewSessionDialog dialog(QString::fromStdString(m_controller->config().sceneId),
                          QString::fromStdString(m_controller->config().algorithmId), this);
  if (dialog.exec() != QDialog::Accepted) return;
  try {
    if (auto config = dialog.config()) setConfig(*config);
  } catch (const std::exception& e) {
    showMessage("Cannot create the session", QString::fromUtf8(e.what()));
  }
}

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
      QMessageBox box(QMessageBox::Question, "Training in progress",
                      "A run is in progress. Stop it (a checkpoint is written first) and close?", QMessageBox::NoButton,
                      this);
      QPushButton* stopButton = box.addButton("Stop and close", QMessageBox::AcceptRole);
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
