#pragma once
// ExportController: the Export menu — plots (current or all), a report folder, the model as JSON
// and a copy of a checkpoint, each also callable directly.

#include <QObject>
#include <QString>

#include "widgets/plots/plot_export.h"

class QMenu;
class QWidget;

namespace dojo::widgets {
class MetricSeriesModel;
class PlotPanel;
class RunBrowserWidget;
}  // namespace dojo::widgets

namespace dojo::app {

class TrainingController;

/// Writes what the studio shows to files. The subject of model and checkpoint exports is the run
/// browser's current run (its selected checkpoint, if any), else the session's run. Problems go
/// out as `problem` (title, text naming the file), successes as `logMessage`; file dialogs open
/// over `dialogParent`.
class ExportController : public QObject {
  Q_OBJECT

 public:
  /// Exports from `plots` (over `model`), `browser` and `controller`; none are owned and all must
  /// outlive this controller.
  ExportController(TrainingController* controller, widgets::MetricSeriesModel* model, widgets::PlotPanel* plots,
                   widgets::RunBrowserWidget* browser, QWidget* dialogParent);

  /// Adds the export actions (each asks for a file or folder, then calls the method below) to `menu`.
  void populateMenu(QMenu* menu);

  /// The run that exports and reports are about: the browser's current run, else the session's.
  QString subjectRunDirectory() const;
  /// Writes the current plot as PNG, PDF or SVG (900 × 560).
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

 signals:
  /// An export failed: a title and a text naming the file and the problem.
  void problem(const QString& title, const QString& text);
  /// A line for the log (what was written where).
  void logMessage(const QString& text, bool error);

 private:
  QString selectedCheckpointOr(const QString& source) const;

  TrainingController* m_controller;
  widgets::MetricSeriesModel* m_model;
  widgets::PlotPanel* m_plots;
  widgets::RunBrowserWidget* m_browser;
  QWidget* m_dialogParent;
};

}  // namespace dojo::app
