#pragma once
// MainWindow: the studio — 3D view and scene editor in central tabs; parameters, plots, runs and
// log in docks; the session toolbar and the menus. The work is done by the controllers it wires.

#include <functional>
#include <optional>
#include <vector>

#include <QMainWindow>

#include "app/studio/run_actions_controller.h"
#include "app/studio/training_controller.h"
#include "widgets/plots/plot_export.h"

class QAction;
class QComboBox;
class QDockWidget;
class QPlainTextEdit;
class QTabWidget;
class QTimer;

namespace dojo::widgets {
class CameraViewWidget;
class DivergenceBanner;
class MetricSeriesModel;
class ParamPanel;
class PlotPanel;
class RunBrowserWidget;
class SceneEditorWidget;
class ViewportWidget;
}  // namespace dojo::widgets

namespace dojo::app {

class ExportController;
class ModelPlayController;
class SceneEditController;
class SessionActionsController;
class SessionStatusController;

/// The studio's main window over one TrainingController. It opens with the two-arm reach + CACLA
/// preset ready, so one click on Train starts learning. It lays out the docks, tabs, toolbar and
/// menus and wires the controllers: SessionActionsController (train, pause, step, stop and their
/// enabling), RunActionsController (the run browser's open plots, continue, fork, play recording),
/// ExportController (the Export menu), SessionStatusController (the status bar) and
/// SceneEditController (the Edit scene tab's editor on the session's scene file). Parameter
/// edits go to the session (Restart fields are locked while it runs); problems are reported
/// through the message hook and the log.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Shows a problem to the user: a title and a text naming the file and what is wrong.
  using MessageHook = std::function<void(const QString& title, const QString& text)>;
  /// Asked when the window closes during a run: true to stop (checkpointing) and close.
  using CloseQuestionHook = std::function<bool()>;
  /// Asks a yes/no question (title, text); true for yes.
  using QuestionHook = RunActionsController::QuestionHook;
  /// Edits the config a fork starts with (the checkpoint's config, a title naming the parent);
  /// nothing to cancel. The default is a ForkRunDialog.
  using ForkEditHook = RunActionsController::ForkEditHook;

  /// Builds the window with runs kept under `workspace` and the default session loaded.
  explicit MainWindow(const QString& workspace, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads a run config file; on bad input the message hook names the file and the problem and
  /// the current session stays. True when it was loaded.
  bool openConfig(const QString& path);
  /// Replaces the session's config (a running session is stopped first).
  void setConfig(const core::RunConfig& config);

  /// Replaces the message dialog (tests intercept it; the default is a modal warning box).
  void setMessageHook(MessageHook hook) { m_messageHook = std::move(hook); }
  /// Replaces the close question (the default is a modal Stop / Cancel box).
  void setCloseQuestionHook(CloseQuestionHook hook) { m_closeHook = std::move(hook); }
  /// Replaces the yes/no questions of continue and fork (the default is a modal question box).
  void setQuestionHook(QuestionHook hook);
  /// Replaces the fork parameter dialog.
  void setForkEditHook(ForkEditHook hook);

  /// The run browser's actions (open plots, continue, fork, play recording).
  RunActionsController* runActions() const { return m_runActions; }
  /// The Export menu's actions.
  ExportController* exports() const { return m_exports; }
  /// The session toolbar's actions.
  SessionActionsController* sessionActions() const { return m_sessionActions; }
  /// The status bar's session read-out.
  SessionStatusController* sessionStatus() const { return m_status; }
  /// The Edit scene tab's link to the session.
  SceneEditController* sceneEdit() const { return m_sceneEdit; }
  /// File ▸ Open model… and the play of a model file (Restart, Record, the episode read-out).
  ModelPlayController* modelPlay() const { return m_modelPlay; }

  /// As RunActionsController::openRunPlots.
  bool openRunPlots(const QStringList& runDirs);
  /// As RunActionsController::continueRun.
  bool continueRun(const QString& runDir, const QString& checkpoint = {});
  /// As RunActionsController::forkRun.
  bool forkRun(const QString& runDir, const QString& checkpoint, const core::RunConfig& config);
  /// As RunActionsController::forkRunInteractively.
  bool forkRunInteractively(const QString& runDir, const QString& checkpoint);

  /// As ExportController::subjectRunDirectory.
  QString subjectRunDirectory() const;
  /// As ExportController::exportCurrentPlot.
  bool exportCurrentPlot(const QString& path, widgets::ImageFormat format);
  /// As ExportController::exportCurrentPlotCsv.
  bool exportCurrentPlotCsv(const QString& path);
  /// As ExportController::exportAllPlots.
  bool exportAllPlots(const QString& folder);
  /// As ExportController::exportReport.
  bool exportReport(const QString& folder);
  /// As ExportController::exportModel.
  bool exportModel(const QString& source, const QString& path);
  /// As ExportController::exportCheckpoint.
  bool exportCheckpoint(const QString& source, const QString& path);

  /// The controller of the session.
  TrainingController* controller() const { return m_controller; }
  /// The metric model behind the plots.
  widgets::MetricSeriesModel* plotModel() const { return m_model; }
  /// The parameter dock's panel (sections keyed "scene", "algorithm", "reward", "trainer").
  widgets::ParamPanel* paramPanel() const { return m_params; }
  /// The plot dock's panel.
  widgets::PlotPanel* plotPanel() const { return m_plots; }
  /// The run browser dock's widget.
  widgets::RunBrowserWidget* runBrowser() const { return m_runs; }
  /// The central 3D view (the Train tab).
  widgets::ViewportWidget* viewport() const { return m_viewport; }
  /// The scene editor (the Edit scene tab).
  widgets::SceneEditorWidget* sceneEditor() const { return m_sceneEditor; }
  /// The central tabs: Train (the 3D view of the session) and Edit scene.
  QTabWidget* centralTabs() const { return m_centralTabs; }
  /// As SceneEditController::sessionSceneFile.
  QString sessionSceneFile() const;
  /// The log dock's text.
  QPlainTextEdit* logView() const { return m_log; }
  /// The speed combo (real time, ×2, ×10, as fast as possible).
  QComboBox* speedCombo() const;

  /// The docks: parameters (left), plots, runs (a tab beside the plots) and log (bottom).
  QDockWidget* paramDock() const { return m_paramDock; }
  QDockWidget* plotDock() const { return m_plotDock; }
  QDockWidget* runsDock() const { return m_runsDock; }
  QDockWidget* logDock() const { return m_logDock; }
  /// The camera dock (right side): shown while the scene has cameras, hidden otherwise.
  QDockWidget* cameraDock() const { return m_cameraDock; }
  /// The camera dock's view of agent 0's cameras (live while training, at most 10 frames a second).
  widgets::CameraViewWidget* cameraView() const { return m_cameraView; }

  /// The strip over the central view that reports a diverged run and offers the fork.
  widgets::DivergenceBanner* divergenceBanner() const { return m_divergenceBanner; }
  /// Forks the session's diverged run from its last good checkpoint through the fork dialog (the
  /// banner's button). False when there is no diverged run or checkpoint, or the fork was cancelled.
  bool forkFromLastGoodCheckpoint();

  /// Toolbar actions, for menus and tests (owned by sessionActions()).
  QAction* newSessionAction() const;
  QAction* trainAction() const;
  QAction* pauseAction() const;
  QAction* stepAction() const;
  QAction* stepUpdateAction() const;
  QAction* stopAction() const;

 signals:
  /// The user asked to play a recording (a replays/*.dreplay file) from the run browser.
  void openRecordingRequested(const QString& path);

 protected:
  void showEvent(QShowEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildToolbarAndMenus();
  void buildCentralTabs();
  void connectSceneEditor();
  // The divergence banner (main_window_divergence.cpp): shown on a diverged state, its fork offer.
  void connectDivergenceBanner();
  void buildDocks();
  void connectControllers();
  void rebuildParams();
  void showScene();
  void takeCameraFrames();
  void appendLog(const QString& text, bool error);
  void onParamEdited(const QString& section, const QString& key, const core::ParamValue& newValue,
                     const core::ParamValue& oldValue);
  void newSessionInteractively();
  void openConfigInteractively();
  void showMessage(const QString& title, const QString& text);

  widgets::MetricSeriesModel* m_model = nullptr;
  TrainingController* m_controller = nullptr;
  SessionActionsController* m_sessionActions = nullptr;
  RunActionsController* m_runActions = nullptr;
  ExportController* m_exports = nullptr;
  SessionStatusController* m_status = nullptr;
  SceneEditController* m_sceneEdit = nullptr;
  ModelPlayController* m_modelPlay = nullptr;

  widgets::ViewportWidget* m_viewport = nullptr;
  widgets::SceneEditorWidget* m_sceneEditor = nullptr;
  QTabWidget* m_centralTabs = nullptr;
  widgets::DivergenceBanner* m_divergenceBanner = nullptr;
  // The diverged run the banner shows (folder and checkpoint path); empty while none.
  QString m_divergedRun, m_divergedCheckpoint;
  std::vector<QDockWidget*> m_docksBeforeEditing;
  widgets::ParamPanel* m_params = nullptr;
  widgets::PlotPanel* m_plots = nullptr;
  widgets::RunBrowserWidget* m_runs = nullptr;
  QPlainTextEdit* m_log = nullptr;
  QTimer* m_poseTimer = nullptr;
  QDockWidget* m_paramDock = nullptr;
  QDockWidget* m_plotDock = nullptr;
  QDockWidget* m_logDock = nullptr;
  QDockWidget* m_runsDock = nullptr;
  QDockWidget* m_cameraDock = nullptr;
  widgets::CameraViewWidget* m_cameraView = nullptr;
  // Whether the camera dock was shown for the current scene's cameras (so a user may close it).
  bool m_cameraDockShown = false;
  bool m_docksSized = false;

  MessageHook m_messageHook;
  CloseQuestionHook m_closeHook;
};

}  // namespace dojo::app
