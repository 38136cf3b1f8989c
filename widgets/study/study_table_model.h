#pragma once
// StudyTableModel: the aggregate table of a study as a Qt item model (one row per cell).

#include <QAbstractTableModel>

#include "widgets/study/study_folder.h"

namespace dojo::widgets {

/// Rows are the study's cells; columns: cell, one per axis, runs (finished/planned), one per
/// metric ("mean ± spread"), compute time (s, summed over the cell's runs). Qt::UserRole gives the
/// sortable number of a cell (the mean, the finished count, the seconds) or the text for names.
class StudyTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  /// The role holding a cell's sort key.
  static constexpr int kSortRole = Qt::UserRole;
  /// The role holding the cell name of a row (any column).
  static constexpr int kCellNameRole = Qt::UserRole + 1;

  explicit StudyTableModel(QObject* parent = nullptr);

  /// Replaces the study shown (rows and columns are rebuilt).
  void setStudy(const StudyFolderData& study);
  /// The study shown.
  const StudyFolderData& study() const { return m_study; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  /// The table as CSV: cell, axes, finished, planned, <metric>_mean, <metric>_pm, <metric>_n …,
  /// compute_s; numbers in full precision, empty when a metric has no value.
  QString csvText() const;
  /// The table as Markdown, metrics as "mean ± spread" with 4 significant digits.
  QString markdownText() const;

 private:
  const core::MetricStats* stats(int row, int metric) const;
  QString displayText(int row, int column) const;
  QVariant sortKey(int row, int column) const;

  StudyFolderData m_study;
};

/// "mean ± spread" with 4 significant digits; "—" without a value.
QString formatMeanSpread(const core::MetricStats& stats);

}  // namespace dojo::widgets
