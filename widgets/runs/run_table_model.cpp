#include "widgets/runs/run_table_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>

namespace dojo::widgets {
namespace {

// "12,345 / 100,000", or "—" when unknown.
QString stepsText(const RunRecord& r) {
  if (r.steps < 0) return QString::fromUtf8("—");
  if (r.totalSteps <= 0) return QString("%L1").arg(r.steps);
  return QString("%L1 / %L2").arg(r.steps).arg(r.totalSteps);
}

QString evalText(const std::optional<double>& value) {
  return value ? QString::number(*value, 'f', 1) : QString::fromUtf8("—");
}

// The colour of a status cell.
QColor statusColour(RunStatus status) {
  switch (status) {
    case RunStatus::Running:
      return QColor(21, 101, 192);
    case RunStatus::Finished:
      return QColor(46, 125, 50);
    case RunStatus::Stopped:
      return QColor(97, 97, 97);
    case RunStatus::Interrupted:
      return QColor(230, 81, 0);
    case RunStatus::Failed:
    case RunStatus::Unreadable:
      return QColor(198, 40, 40);
  }
  return {};
}

}  // namespace

RunTableModel::RunTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void RunTableModel::setRecords(std::vector<RunRecord> records) {
  // Same folders in the same order: only the cells change.
  bool sameRows = records.size() == m_records.size();
  for (std::size_t i = 0; sameRows && i < records.size(); ++i) sameRows = records[i].path == m_records[i].path;
  if (sameRows) {
    for (std::size_t i = 0; i < records.size(); ++i) {
      const bool changed =
          records[i].fingerprint != m_records[i].fingerprint || records[i].status != m_records[i].status;
      m_records[i] = std::move(records[i]);
      if (changed) emit dataChanged(index(static_cast<int>(i), 0), index(static_cast<int>(i), ColumnCount - 1));
    }
    return;
  }
  beginResetModel();
  m_records = std::move(records);
  endResetModel();
}

int RunTableModel::rowOf(const QString& path) const {
  for (std::size_t i = 0; i < m_records.size(); ++i)
    if (m_records[i].path == path) return static_cast<int>(i);
  return -1;
}

int RunTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_records.size());
}

int RunTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant RunTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const RunRecord& r = m_records[static_cast<std::size_t>(index.row())];
  if (role == kPathRole) return r.path;
  if (role == Qt::ToolTipRole) {
    QString tip = r.path + "\n" + r.statusText();
    if (!r.parentRun.isEmpty()) tip += "\nforked from " + r.parentRun + " at " + r.parentCheckpoint;
    return tip;
  }
  if (index.column() == Status && role == Qt::ForegroundRole) return QBrush(statusColour(r.status));
  if (index.column() == Status && role == Qt::FontRole && r.status == RunStatus::Interrupted && r.resumable()) {
    QFont font;
    font.setBold(true);
    return font;
  }
  if ((index.column() == Steps || index.column() == BestEval || index.column() == LastEval) &&
      role == Qt::TextAlignmentRole)
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != kSortRole) return {};
  const bool sort = role == kSortRole;
  switch (index.column()) {
    case Run:
      return r.parentRun.isEmpty() || sort ? r.id : r.id + QString::fromUtf8("  ⑂");
    case Scene:
      return r.scene;
    case Algorithm:
      return r.algorithm;
    case Status:
      return r.statusText();
    case Steps:
      return sort ? QVariant(static_cast<qlonglong>(r.steps)) : QVariant(stepsText(r));
    case BestEval:
      return sort ? QVariant(r.bestEval.value_or(-1e300)) : QVariant(evalText(r.bestEval));
    case LastEval:
      return sort ? QVariant(r.lastEval.value_or(-1e300)) : QVariant(evalText(r.lastEval));
    case Created:
      return sort ? QVariant(r.created) : QVariant(r.created.toString("yyyy-MM-dd hh:mm"));
    default:
      return {};
  }
}

QVariant RunTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return QAbstractTableModel::headerData(section, orientation, role);
  static const char* kTitles[] = {"Run", "Scene", "Algorithm", "Status", "Steps", "Best eval", "Last eval", "Created"};
  return section >= 0 && section < ColumnCount ? QString::fromLatin1(kTitles[section]) : QVariant();
}

}  // namespace dojo::widgets
