#include "widgets/study/study_table_model.h"

#include <cmath>
#include <limits>

#include "widgets/plots/plot_export.h"

namespace dojo::widgets {

namespace {
QString number(double value) { return std::isfinite(value) ? QString::number(value, 'g', 12) : QString(); }
QString shortNumber(double value) { return QString::number(value, 'g', 4); }
}  // namespace

QString formatMeanSpread(const core::MetricStats& stats) {
  if (stats.n == 0 || !std::isfinite(stats.mean)) return QStringLiteral("—");
  if (stats.n == 1 || !std::isfinite(stats.spread)) return shortNumber(stats.mean);
  return shortNumber(stats.mean) + QStringLiteral(" ± ") + shortNumber(stats.spread);
}

StudyTableModel::StudyTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void StudyTableModel::setStudy(const StudyFolderData& study) {
  beginResetModel();
  m_study = study;
  endResetModel();
}

int StudyTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_study.cells.size());
}

int StudyTableModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  // cell, axes, runs, metrics, compute time
  return 1 + static_cast<int>(m_study.axes.size()) + 1 + static_cast<int>(m_study.aggregate.metrics.size()) + 1;
}

const core::MetricStats* StudyTableModel::stats(int row, int metric) const {
  const int aggregateRow = m_study.cells[static_cast<std::size_t>(row)].aggregateRow;
  if (aggregateRow < 0) return nullptr;
  const auto& metrics = m_study.aggregate.cells[static_cast<std::size_t>(aggregateRow)].metrics;
  return metric < static_cast<int>(metrics.size()) ? &metrics[static_cast<std::size_t>(metric)] : nullptr;
}

QString StudyTableModel::displayText(int row, int column) const {
  // Columns in order: cell, axes, runs, metrics, compute time.
  const StudyCellInfo& cell = m_study.cells[static_cast<std::size_t>(row)];
  const int axes = static_cast<int>(m_study.axes.size());
  const int metrics = static_cast<int>(m_study.aggregate.metrics.size());
  if (column == 0) return cell.name;
  if (column <= axes) return cell.levels.value(m_study.axes[column - 1]);
  if (column == axes + 1) return QString::number(cell.finishedRuns) + " / " + QString::number(cell.plannedRuns);
  if (column <= axes + 1 + metrics) {
    const core::MetricStats* s = stats(row, column - axes - 2);
    return s ? formatMeanSpread(*s) : QStringLiteral("—");
  }
  return QString::number(cell.computeSeconds, 'f', 1);
}

QVariant StudyTableModel::sortKey(int row, int column) const {
  const StudyCellInfo& cell = m_study.cells[static_cast<std::size_t>(row)];
  const int axes = static_cast<int>(m_study.axes.size());
  const int metrics = static_cast<int>(m_study.aggregate.metrics.size());
  if (column <= axes) return displayText(row, column);
  if (column == axes + 1) return cell.finishedRuns;
  if (column <= axes + 1 + metrics) {
    // Cells without a value sort below every number.
    const core::MetricStats* s = stats(row, column - axes - 2);
    return s && s->n > 0 && std::isfinite(s->mean) ? s->mean : -std::numeric_limits<double>::infinity();
  }
  return cell.computeSeconds;
}

QVariant StudyTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  switch (role) {
    case Qt::DisplayRole:
      return displayText(index.row(), index.column());
    case kSortRole:
      return sortKey(index.row(), index.column());
    case kCellNameRole:
      return m_study.cells[static_cast<std::size_t>(index.row())].name;
    case Qt::TextAlignmentRole:
      return index.column() > static_cast<int>(m_study.axes.size()) ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                                                                    : QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    case Qt::ToolTipRole: {
      const int metric = index.column() - static_cast<int>(m_study.axes.size()) - 2;
      if (metric < 0 || metric >= static_cast<int>(m_study.aggregate.metrics.size())) return {};
      const core::MetricStats* s = stats(index.row(), metric);
      return s ? QString("n = %1 seeds").arg(s->n) : QVariant();
    }
    default:
      return {};
  }
}

QVariant StudyTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return QAbstractTableModel::headerData(section, orientation, role);
  const int axes = static_cast<int>(m_study.axes.size());
  const int metrics = static_cast<int>(m_study.aggregate.metrics.size());
  const QString spread = m_study.aggregate.spread == core::StudySpread::TwoSem ? "± 2σ/√n" : "± 2σ";
  if (section == 0) return tr("cell");
  if (section <= axes) return m_study.axes[section - 1];
  if (section == axes + 1) return tr("runs");
  if (section <= axes + 1 + metrics)
    return QString::fromStdString(m_study.aggregate.metrics[static_cast<std::size_t>(section - axes - 2)].name) + " (" +
           spread + ")";
  return tr("compute (s)");
}

QString StudyTableModel::csvText() const {
  // Header, then one row per cell in table order.
  QStringList header{"cell"};
  header << m_study.axes << "finished"
         << "planned";
  for (const auto& metric : m_study.aggregate.metrics) {
    const QString name = QString::fromStdString(metric.name);
    header << name + "_mean" << name + "_pm" << name + "_n";
  }
  header << "compute_s";
  QString out = header.join(',') + '\n';
  for (int row = 0; row < rowCount(); ++row) {
    const StudyCellInfo& cell = m_study.cells[static_cast<std::size_t>(row)];
    QStringList fields{csvField(cell.name)};
    for (const QString& axis : m_study.axes) fields << csvField(cell.levels.value(axis));
    fields << QString::number(cell.finishedRuns) << QString::number(cell.plannedRuns);
    for (int m = 0; m < static_cast<int>(m_study.aggregate.metrics.size()); ++m) {
      const core::MetricStats* s = stats(row, m);
      const bool has = s && s->n > 0;
      fields << (has ? number(s->mean) : QString()) << (has ? number(s->spread) : QString())
             << QString::number(s ? s->n : 0);
    }
    fields << number(cell.computeSeconds);
    out += fields.join(',') + '\n';
  }
  return out;
}

QString StudyTableModel::markdownText() const {
  // A header row, the separator (numbers right-aligned), then the display texts.
  QStringList header, rule;
  for (int c = 0; c < columnCount(); ++c) {
    header << headerData(c, Qt::Horizontal).toString();
    rule << (c > static_cast<int>(m_study.axes.size()) ? "---:" : "---");
  }
  QString out = "| " + header.join(" | ") + " |\n| " + rule.join(" | ") + " |\n";
  for (int row = 0; row < rowCount(); ++row) {
    QStringList fields;
    for (int c = 0; c < columnCount(); ++c) fields << displayText(row, c).replace('|', "\\|");
    out += "| " + fields.join(" | ") + " |\n";
  }
  return out;
}

}  // namespace dojo::widgets
