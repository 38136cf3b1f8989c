#include "widgets/study/study_browser_widget.h"

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/runs/run_metrics_loader.h"
#include "widgets/study/curve_plot_widget.h"
#include "widgets/study/study_table_model.h"

namespace dojo::widgets {

StudyBrowserWidget::StudyBrowserWidget(QWidget* parent)
    : QWidget(parent),
      m_title(new QLabel(this)),
      m_message(new QLabel(this)),
      m_table(new QTableView(this)),
      m_model(new StudyTableModel(this)),
      m_proxy(new QSortFilterProxyModel(this)),
      m_tabs(new QTabWidget(this)),
      m_curves(new CurvePlotWidget(this)),
      m_timer(new QTimer(this)) {
  // Title and message line on top.
  m_title->setTextFormat(Qt::PlainText);
  m_message->setWordWrap(true);
  m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_message->hide();

  // The table: sortable by number, several rows selectable.
  m_proxy->setSourceModel(m_model);
  m_proxy->setSortRole(StudyTableModel::kSortRole);
  m_table->setModel(m_proxy);
  m_table->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);  // grid order until a header click
  m_table->setSortingEnabled(true);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->verticalHeader()->hide();
  connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] { onSelectionChanged(); });

  // The plots: the Curves tab first; the studio adds more.
  m_curves->setAxisLabels(tr("env steps"), tr("curve column (mean over seeds)"));
  m_curves->setPlaceholder(tr("select cells in the table to plot their curves"));
  m_tabs->addTab(m_curves, tr("Curves"));

  // Buttons under the table.
  m_runsButton = new QPushButton(tr("Open run plots"), this);
  m_runsButton->setToolTip(tr("Open the selected cells' run folders in a plot panel"));
  auto* copyCsv = new QPushButton(tr("Copy CSV"), this);
  auto* copyMarkdown = new QPushButton(tr("Copy Markdown"), this);
  auto* saveTable = new QPushButton(tr("Save table…"), this);
  auto* exportPlot = new QPushButton(tr("Export plot…"), this);
  connect(m_runsButton, &QPushButton::clicked, this, [this] { openSelectedRunPlots(); });
  connect(copyCsv, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(tableCsv()); });
  connect(copyMarkdown, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(tableMarkdown()); });
  connect(saveTable, &QPushButton::clicked, this, [this] { saveTableInteractively(); });
  connect(exportPlot, &QPushButton::clicked, this, [this] {
    if (auto* plot = qobject_cast<CurvePlotWidget*>(m_tabs->currentWidget()))
      plot->exportInteractively();
    else if (auto* child = m_tabs->currentWidget()->findChild<CurvePlotWidget*>())
      child->exportInteractively();
  });
  auto* buttons = new QHBoxLayout;
  for (QPushButton* button : {m_runsButton, copyCsv, copyMarkdown, saveTable, exportPlot}) buttons->addWidget(button);
  buttons->addStretch(1);

  // Layout: title, message, then table | plots in a splitter.
  auto* tablePane = new QWidget(this);
  auto* tableLayout = new QVBoxLayout(tablePane);
  tableLayout->setContentsMargins(0, 0, 0, 0);
  tableLayout->addWidget(m_table, 1);
  tableLayout->addLayout(buttons);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(tablePane);
  splitter->addWidget(m_tabs);
  splitter->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_title);
  layout->addWidget(m_message);
  layout->addWidget(splitter, 1);

  connect(m_timer, &QTimer::timeout, this, [this] { refreshIfChanged(); });
  m_timer->start(2000);
}

StudyBrowserWidget::~StudyBrowserWidget() = default;

void StudyBrowserWidget::showError(const QString& message) {
  m_error = message;
  m_message->setStyleSheet("color: #b00020;");
  m_message->setText(message);
  m_message->setVisible(!message.isEmpty());
}

bool StudyBrowserWidget::openStudy(const QString& dir) {
  m_data.dir = QFileInfo(dir).absoluteFilePath();
  m_model->setStudy(StudyFolderData{});
  m_curves->setCurves({});
  return reload();
}

bool StudyBrowserWidget::reload() {
  // Read into a copy: a failed read keeps the last good table and says why.
  const QStringList selected = selectedCells();
  StudyFolderData fresh;
  QString error;
  m_stamp = studyFolderStamp(m_data.dir);
  if (!loadStudyFolder(m_data.dir, fresh, &error)) {
    showError(error);
    m_title->setText(m_data.dir);
    return false;
  }
  m_data = fresh;
  m_error.clear();
  m_model->setStudy(m_data);
  m_title->setText(tr("<b>%1</b> — %2 of %3 runs finished — %4")
                       .arg(m_data.name.toHtmlEscaped())
                       .arg(m_data.finishedRuns)
                       .arg(m_data.totalRuns)
                       .arg(m_data.dir.toHtmlEscaped()));
  m_title->setTextFormat(Qt::RichText);
  m_message->setStyleSheet("color: #555;");
  m_message->setText(m_data.notice);
  m_message->setVisible(!m_data.notice.isEmpty());
  selectCells(selected);
  updateCurves();
  emit studyReloaded();
  return true;
}

void StudyBrowserWidget::refreshIfChanged() {
  if (m_data.dir.isEmpty() || studyFolderStamp(m_data.dir) == m_stamp) return;
  reload();
}

void StudyBrowserWidget::setRefreshInterval(int ms) {
  if (ms <= 0) return m_timer->stop();
  m_timer->start(ms);
}

void StudyBrowserWidget::selectCells(const QStringList& cells) {
  QItemSelection selection;
  for (int row = 0; row < m_proxy->rowCount(); ++row) {
    const QModelIndex index = m_proxy->index(row, 0);
    if (cells.contains(index.data(StudyTableModel::kCellNameRole).toString()))
      selection.select(index, m_proxy->index(row, m_proxy->columnCount() - 1));
  }
  m_table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

QStringList StudyBrowserWidget::selectedCells() const {
  QStringList cells;
  for (int row = 0; row < m_proxy->rowCount(); ++row)
    if (m_table->selectionModel()->isRowSelected(row, {}))
      cells << m_proxy->index(row, 0).data(StudyTableModel::kCellNameRole).toString();
  return cells;
}

const StudyCellInfo* StudyBrowserWidget::cellInfo(const QString& name) const {
  for (const StudyCellInfo& cell : m_data.cells)
    if (cell.name == name) return &cell;
  return nullptr;
}

void StudyBrowserWidget::onSelectionChanged() {
  updateCurves();
  emit selectionChanged(selectedCells());
}

void StudyBrowserWidget::updateCurves() {
  // One curve per selected cell, its ± spread as the band; a bad curve file is named.
  std::vector<CurveData> curves;
  QString xAxis = "step";
  for (const QString& cell : selectedCells()) {
    std::vector<core::CurvePoint> points;
    QString error;
    if (!loadStudyCurve(m_data.dir, cell, points, &error, &xAxis)) {
      showError(error);
      continue;
    }
    if (points.empty()) continue;
    CurveData curve;
    curve.name = cell;
    for (const core::CurvePoint& p : points) {
      curve.x.push_back(static_cast<double>(p.step));
      curve.y.push_back(p.mean);
      curve.lo.push_back(p.lo);
      curve.hi.push_back(p.hi);
    }
    curves.push_back(std::move(curve));
  }
  // The x axis as the curve files count it (steps, or episodes for `curve.x: episodes`).
  m_curves->setAxisLabels(xAxis == "episode" ? tr("episodes") : tr("env steps"), tr("curve column (mean over seeds)"));
  m_curves->setCurves(curves);
}

void StudyBrowserWidget::addPlotTab(QWidget* tab, const QString& title) { m_tabs->addTab(tab, title); }

QString StudyBrowserWidget::tableCsv() const { return m_model->csvText(); }
QString StudyBrowserWidget::tableMarkdown() const { return m_model->markdownText(); }

bool StudyBrowserWidget::saveTable(const QString& path, QString* error) const {
  const bool markdown = QFileInfo(path).suffix().toLower() == "md";
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write((markdown ? tableMarkdown() : tableCsv()).toUtf8()) < 0 ||
      !file.commit()) {
    if (error) *error = path + ": cannot write (" + file.errorString() + ")";
    return false;
  }
  return true;
}

void StudyBrowserWidget::saveTableInteractively() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save table"), m_data.dir + "/table.csv",
                                                    tr("CSV (*.csv);;Markdown (*.md)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveTable(path, &error)) QMessageBox::warning(this, tr("Save table"), error);
}

QWidget* StudyBrowserWidget::openSelectedRunPlots() {
  const QStringList cells = selectedCells();
  if (cells.isEmpty()) {
    showError(tr("Select one or more cells first."));
    return nullptr;
  }
  // The model is re-parented after the panel so the panel goes first when the window closes.
  auto* window = new QWidget(this, Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->setWindowTitle(tr("Runs of %1").arg(cells.join(", ")));
  auto* model = new MetricSeriesModel;
  auto* panel = new PlotPanel(model, window);
  model->setParent(window);
  for (const QString& cell : cells) {
    const StudyCellInfo* info = cellInfo(cell);
    if (!info) continue;
    for (int i = 0; i < info->runFolders.size(); ++i) {
      const QString& folder = info->runFolders[i];
      if (!QFileInfo(folder).isDir()) continue;  // not started yet
      QString error;
      MetricBatch batch;
      const QString runId = cell + "/" + QFileInfo(folder).fileName();
      if (!loadRunMetrics(folder, runId, batch, &error)) {
        delete window;
        showError(error);
        return nullptr;
      }
      model->addRun({.id = runId, .displayName = runId});
      model->appendBatch(batch);
    }
  }
  auto* layout = new QVBoxLayout(window);
  layout->addWidget(panel);
  window->resize(1100, 700);
  window->show();
  return window;
}

}  // namespace dojo::widgets
