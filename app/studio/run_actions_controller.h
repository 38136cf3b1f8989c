#pragma once
// RunActionsController: what the run browser asks for — open runs' plots, continue, fork, play a
// recording — and the interrupted runs found at start.

#include <functional>
#include <optional>

#include <QObject>
#include <QStringList>

#include "core/train/run_config.h"

class QWidget;

namespace dojo::widgets {
class MetricSeriesModel;
class RunBrowserWidget;
}  // namespace dojo::widgets

namespace dojo::app {

class TrainingController;

/// Carries out the run browser's requests over the studio's TrainingController and plot model.
/// Problems go out as `problem` (title, text naming the file), progress as `logMessage`; yes/no
/// questions and the fork's parameters come from replaceable hooks (dialogs over `dialogParent`
/// by default), so tests drive every path without a modal dialog.
class RunActionsController : public QObject {
  Q_OBJECT

 public:
  /// Asks a yes/no question (title, text); true for yes.
  using QuestionHook = std::function<bool(const QString& title, const QString& text)>;
  /// Edits the config a fork starts with (the checkpoint's config, a title naming the parent);
  /// nothing to cancel.
  using ForkEditHook = std::function<std::optional<core::RunConfig>(const core::RunConfig& base, const QString& title)>;

  /// Acts on the runs of `browser` (whose requests it connects) with `controller` and `model`;
  /// none are owned and all must outlive this controller.
  RunActionsController(TrainingController* controller, widgets::MetricSeriesModel* model,
                       widgets::RunBrowserWidget* browser, QWidget* dialogParent);

  /// Replaces the yes/no questions of continue and fork (default: a modal question box).
  void setQuestionHook(QuestionHook hook) { m_questionHook = std::move(hook); }
  /// Replaces the fork parameter dialog (default: a ForkRunDialog).
  void setForkEditHook(ForkEditHook hook) { m_forkHook = std::move(hook); }

  /// Loads run folders into the plots (several are overlaid; earlier loaded runs other than the
  /// live one are removed). A bad file is reported with its name and the problem; true when every
  /// run loaded.
  bool openRunPlots(const QStringList& runDirs);
  /// Continues `runDir` from `checkpoint` (empty: newest) and starts training. A finished run gets
  /// its total steps doubled; an older checkpoint asks before newer ones go; a running session is
  /// stopped first (asked). True when training continues.
  bool continueRun(const QString& runDir, const QString& checkpoint = {});
  /// Forks a new run from `checkpoint` of `runDir` with `config` (its folder is
  /// <workspace>/runs/<parent>-fork[-N]) and starts training it. True on success.
  bool forkRun(const QString& runDir, const QString& checkpoint, const core::RunConfig& config);
  /// As forkRun with the config from the fork edit hook.
  bool forkRunInteractively(const QString& runDir, const QString& checkpoint);
  /// Opens a recording (a replays/*.dreplay file) in a player window; emits openRecordingRequested.
  void playRecording(const QString& path);
  /// Names each interrupted run of the browser's folder in the log and selects the first one;
  /// true when there was one (the window then brings the Runs tab forward).
  bool flagInterruptedRuns();

 signals:
  /// A problem to show the user: a title and a text naming the file and what is wrong.
  void problem(const QString& title, const QString& text);
  /// A line for the log; `error` for failures and warnings.
  void logMessage(const QString& text, bool error);
  /// A continued or forked run is now the session's (its folder name, for the window title).
  void runAdopted(const QString& runName);
  /// The plots should be brought forward (they show what was asked for).
  void plotsWanted();
  /// The user asked to play a recording.
  void openRecordingRequested(const QString& path);

 private:
  bool ask(const QString& title, const QString& text);
  QString freshForkDirectory(const QString& parentDir) const;
  QString runsFolder() const;

  TrainingController* m_controller;
  widgets::MetricSeriesModel* m_model;
  widgets::RunBrowserWidget* m_browser;
  QWidget* m_dialogParent;
  QuestionHook m_questionHook;
  ForkEditHook m_forkHook;
};

}  // namespace dojo::app
