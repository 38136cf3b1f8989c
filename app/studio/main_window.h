#pragma once
// MainWindow: the studio — 3D view in the middle, parameters, plots and log in docks, and a
// session toolbar (new, train, pause, step, step update, stop, speed).

#include <functional>
#include <optional>
#include <vector>

#include <QMainWindow>

#include "app/studio/training_controller.h"
#include "widgets/plots/plot_export.h"

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QPlainTextEdit;
class QTabWidget;
class QTimer;

namespace dojo::widgets {
class MetricSeriesModel;
class ParamPanel;
class PlotPanel;
class RunBrowserWidget;
class SceneEditorWidget;
class ViewportWidget;
}  // namespace dojo::widgets

namespace dojo::app {

/// The studio's main window over one TrainingController. It opens with the two-arm reach + CACLA preset
/// ready, so one click on Train starts learning. Parameter edits go to the session (Restart
/// fields are locked while it runs); problems are reported through the message hook and the log.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Shows a problem to the user: a title and a text naming the file and what is wrong.
  using MessageHook = std::function<void(const QString& title, const QString& text)>;
  /// Asked when the window closes during a run: true to stop (checkpointing) and close.
  using CloseQuestionHook = std::function<bool()>;
  /// Asks a yes/no question (title, text); true for yes.
  using QuestionHook = std::function<bool(const QString& title, const QString& text)>;
  /// Edits the config a fork starts with (the checkpoint's config, a title naming the parent);
  /// nothing to cancel. The default is a ForkRunDialog.
  using ForkEditHook = std::function<std::optional<core::RunConfig>(const core::RunConfig& base, const QString& title)>;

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
  void setQuestionHook(QuestionHook hook) { m_questionHook = std::move(hook); }
  /// Replaces the fork parameter dialog.
  void setForkEditHook(ForkEditHook hook) { m_forkHook = std::move(hook); }

  /// Loads run folders into the plots (several are overlaid; earlier loaded runs other than the
  /// live one are removed) and shows the plot dock. A bad file is reported with its name and the
  /// problem; true when every run loaded.
  bool openRunPlots(const QStringList& runDirs);
  /// Continues `runDir` from `checkpoint` (empty: newest) in this studio and starts training. A
  /// finished run gets its total steps doubled; an older checkpoint asks before newer ones go; a
  /// running session is stopped first. True when training continues.
  bool continueRun(const QString& runDir, const QString& checkpoint = {});
  /// Forks a new run from `checkpoint` of `runDir` with `config` (its folder is
  /// <workspace>/runs/<parent>-fork[-N]) and starts training it. True on success.
  bool forkRun(const QString& runDir, const QString& checkpoint, const core::RunConfig& config);
  /// As forkRun with the config from the fork edit hook (the dialog by default).
  bool forkRunInteractively(const QString& runDir, const QString& checkpoint);

  /// The run that exports and reports are about: the browser's current run, else the session's.
  QString subjectRunDirectory() const;
  /// Writes the current plot as PNG, PDF or SVG; errors go to the message hook.
  bool exportCurrentPlot(const QString& path, widgets::ImageFormat format);
  /// Writes the current plot's data as CSV.
  bool exportCurrentPlotCsv(const QString& path);
  /// Writes every shown plot as PNG, PDF, SVG and CSV plus the long and events CSVs into `folder`.
  bool exportAllPlots(const QString& folder);
  /// Writes a report folder (see widgets::writeRunReport) for the runs shown in the plots.
  bool exportReport(const QString& folder);
  /// Writes the policy of `source` (a run folder or checkpoint) as robodojo-model JSON.
  bool exportModel(const QString& source, const QString& path);
  /// Copies the checkpoint of `source` (a checkpoint, or a run folder's newest valid one) to `path`.
  bool exportCheckpoint(const QString& source, const QString& path);

  /// The controller of the session.
  TrainingController* controller() const { return m_controller; }
  /// The metric model behind the plots.
  widgets::MetricSeriesModel* plotModel() const { return m_model; }
  /// The parameter dock's panel.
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
  /// The scene file the session's scene reads (its `scene_file` parameter, or the scene's default
  /// file in resources/scenes/), or empty for scenes not built from a scene file.
  QString sessionSceneFile() const;
  /// The log dock's text.
  QPlainTextEdit* logView() const { return m_log; }
  /// The speed combo (real time, ×2, ×10, as fast as possible).
  QComboBox* speedCombo() const { return m_speed; }

  /// Toolbar actions, for menus and tests.
  QAction* newSessionAction() const { return m_newAction; }
  QAction* trainAction() const { return m_trainAction; }
  QAction* pauseAction() const { return m_pauseAction; }
  QAction* stepAction() const { return m_stepAction; }
  QAction* stepUpdateAction() const { return m_stepUpdateAction; }
  QAction* stopAction() const { return m_stopAction; }

 signals:
  /// The user asked to play a recording (a replays/*.dreplay file) from the run browser.
  void openRecordingRequested(const QString& path);

 protected:
  void showEvent(QShowEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildActions();
  void buildCentralTabs();
  void connectSceneEditor();
  void followSessionScene();
  void useSavedScene(const QString& path);
  void buildDocks();
  void buildStatusBar();
  void rebuildParams();
  void showScene();
  void updateActions();
  void updateStatus(const core::SessionState& state);
  void appendLog(const QString& text, bool error);
  void onParamEdited(const QString& section, const QString& key, const core::ParamValue& newValue,
                     const core::ParamValue& oldValue);
  void newSessionInteractively();
  void openConfigInteractively();
  void showMessage(const QString& title, const QString& text);
  bool ask(const QString& title, const QString& text);
  void buildExportMenu();
  void flagInterruptedRuns();
  QString freshForkDirectory(const QString& parentDir) const;
  QString runsFolder() const;

  widgets::MetricSeriesModel* m_model = nullptr;
  TrainingController* m_controller = nullptr;
  widgets::ViewportWidget* m_viewport = nullptr;
  widgets::SceneEditorWidget* m_sceneEditor = nullptr;
  QTabWidget* m_centralTabs = nullptr;
  std::vector<QDockWidget*> m_docksBeforeEditing;
  widgets::ParamPanel* m_params = nullptr;
  widgets::PlotPanel* m_plots = nullptr;
  QPlainTextEdit* m_log = nullptr;
  QComboBox* m_speed = nullptr;
  QTimer* m_poseTimer = nullptr;
  QDockWidget* m_paramDock = nullptr;
  QDockWidget* m_plotDock = nullptr;
  QDockWidget* m_logDock = nullptr;
  QDockWidget* m_runsDock = nullptr;
  widgets::RunBrowserWidget* m_runs = nullptr;
  bool m_docksSized = false;

  QAction* m_newAction = nullptr;
  QAction* m_openAction = nullptr;
  QAction* m_trainAction = nullptr;
  QAction* m_pauseAction = nullptr;
  QAction* m_stepAction = nullptr;
  QAction* m_stepUpdateAction = nullptr;
  QAction* m_stopAction = nullptr;

  QLabel* m_phaseLabel = nullptr;
  QLabel* m_stepLabel = nullptr;
  QLabel* m_episodeLabel = nullptr;
  QLabel* m_speedLabel = nullptr;
  QLabel* m_etaLabel = nullptr;
  QLabel* m_returnLabel = nullptr;

  MessageHook m_messageHook;
  CloseQuestionHook m_closeHook;
  QuestionHook m_questionHook;
  ForkEditHook m_forkHook;
};

/// "1h 02m", "3m 20s", "45s", or "—" for a negative (unknown) number of seconds.
QString formatDuration(double seconds);

}  // namespace dojo::app
