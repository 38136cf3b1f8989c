#pragma once
// StudyBrowserWidget: one study folder's aggregate table, its cells' learning curves and exports.

#include <QStringList>
#include <QWidget>

#include "widgets/study/study_folder.h"

class QLabel;
class QSortFilterProxyModel;
class QTabWidget;
class QTableView;
class QTimer;
class QPushButton;

namespace dojo::widgets {

class CurvePlotWidget;
class StudyTableModel;

/// Shows a study output folder: a sortable table of aggregate.csv (mean ± spread per metric, runs
/// finished/planned, compute time); selecting rows overlays those cells' mean curves
/// (curves/<cell>.csv, with the ± spread band) in the Curves tab. Buttons open the selected cells'
/// run folders in a plot panel, copy the table as CSV or Markdown, save it, and export the plot.
/// A timer re-reads the folder while the study runs; a bad file shows a message naming it.
class StudyBrowserWidget : public QWidget {
  Q_OBJECT

 public:
  explicit StudyBrowserWidget(QWidget* parent = nullptr);
  ~StudyBrowserWidget() override;

  /// Opens a study folder; false (and the message shown in the widget) when it cannot be read.
  bool openStudy(const QString& dir);
  /// Re-reads the open folder now, keeping the selection; false when it became unreadable.
  bool reload();
  /// The open folder, empty before openStudy.
  QString studyDir() const { return m_data.dir; }
  /// The study as last read.
  const StudyFolderData& study() const { return m_data; }
  /// The error message shown, empty when the folder read fine.
  QString errorText() const { return m_error; }

  /// Selects the rows of these cells (others are deselected).
  void selectCells(const QStringList& cells);
  /// The selected cells in table order.
  QStringList selectedCells() const;
  /// The info of a cell, or nullptr for an unknown name.
  const StudyCellInfo* cellInfo(const QString& name) const;

  /// Adds a tab beside Curves (the studio's steps-to-goal plot); the widget takes ownership.
  void addPlotTab(QWidget* tab, const QString& title);
  /// Sets the refresh interval in ms (0 stops refreshing; default 2000).
  void setRefreshInterval(int ms);

  /// The aggregate table as CSV / Markdown (see StudyTableModel).
  QString tableCsv() const;
  QString tableMarkdown() const;
  /// Writes the table as CSV or Markdown (by the .md suffix) atomically; false with *error on failure.
  bool saveTable(const QString& path, QString* error = nullptr) const;

  /// Opens the selected cells' run folders in a new plot panel window (run id "<cell>/seed<k>");
  /// returns the window (nullptr when nothing is selected or a run fails to load, with a message).
  QWidget* openSelectedRunPlots();

  /// Exposed for tests and embedding.
  QTableView* tableView() const { return m_table; }
  StudyTableModel* tableModel() const { return m_model; }
  CurvePlotWidget* curvePlot() const { return m_curves; }
  QTabWidget* plotTabs() const { return m_tabs; }

 signals:
  /// The selected cells changed (also after a reload).
  void selectionChanged(const QStringList& cells);
  /// The folder was re-read with new content.
  void studyReloaded();

 private:
  void showError(const QString& message);
  void updateCurves();
  void onSelectionChanged();
  void refreshIfChanged();
  void saveTableInteractively();

  StudyFolderData m_data;
  QString m_error;
  qint64 m_stamp = 0;
  QLabel* m_title = nullptr;
  QLabel* m_message = nullptr;
  QTableView* m_table = nullptr;
  StudyTableModel* m_model = nullptr;
  QSortFilterProxyModel* m_proxy = nullptr;
  QTabWidget* m_tabs = nullptr;
  CurvePlotWidget* m_curves = nullptr;
  QPushButton* m_runsButton = nullptr;
  QTimer* m_timer = nullptr;
};

}  // namespace dojo::widgets
