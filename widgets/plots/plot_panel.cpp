#include "widgets/plots/plot_panel.h"

#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>
#include <QSplitter>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "widgets/plots/metric_key.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_controls_widget.h"
#include "widgets/plots/plot_widget.h"

namespace dojo::widgets {

namespace {
// Tree item data role holding the full metric key (children) or the group name (top level).
constexpr int kKeyRole = Qt::UserRole + 1;
// Smallest height of one plot in the grid, pixels.
constexpr int kPlotMinHeight = 240;
}  // namespace

PlotPanel::PlotPanel(MetricSeriesModel* model, QWidget* parent) : QWidget(parent), m_model(model) {
  // Toolbar: shared settings, key selector toggle, export menu.
  m_controls = new PlotControlsWidget(this);
  m_controls->setSettings(m_settings);
  m_keysButton = new QToolButton(this);
  m_keysButton->setText(tr("Keys"));
  m_keysButton->setCheckable(true);
  m_keysButton->setChecked(true);
  m_keysButton->setToolTip(tr("Show or hide the list of metric keys"));
  m_exportButton = new QToolButton(this);
  m_exportButton->setText(tr("Export"));
  m_exportButton->setPopupMode(QToolButton::InstantPopup);
  auto* exportMenu = new QMenu(m_exportButton);
  exportMenu->addAction(tr("Current plot as PNG…"), this, [this] { exportCurrentInteractively(ImageFormat::Png); });
  exportMenu->addAction(tr("Current plot as PDF…"), this, [this] { exportCurrentInteractively(ImageFormat::Pdf); });
  exportMenu->addAction(tr("Current plot as SVG…"), this, [this] { exportCurrentInteractively(ImageFormat::Svg); });
  exportMenu->addAction(tr("Current plot data as CSV…"), this, &PlotPanel::exportCurrentCsvInteractively);
  exportMenu->addSeparator();
  exportMenu->addAction(tr("All plots and data…"), this, &PlotPanel::exportAllInteractively);
  m_exportButton->setMenu(exportMenu);
  auto* toolbar = new QHBoxLayout;
  toolbar->addWidget(m_controls, 1);
  toolbar->addWidget(m_keysButton);
  toolbar->addWidget(m_exportButton);

  // Body: key tree | scrolling sections of plot grids.
  m_tree = new QTreeWidget(this);
  m_tree->setHeaderHidden(true);
  m_tree->setMinimumWidth(150);
  m_content = new QWidget;
  m_contentLayout = new QVBoxLayout(m_content);
  m_contentLayout->setContentsMargins(4, 4, 4, 4);
  m_scroll = new QScrollArea(this);
  m_scroll->setWidgetResizable(true);
  m_scroll->setWidget(m_content);
  m_splitter = new QSplitter(Qt::Horizontal, this);
  m_splitter->addWidget(m_tree);
  m_splitter->addWidget(m_scroll);
  m_splitter->setStretchFactor(0, 0);
  m_splitter->setStretchFactor(1, 1);
  m_splitter->setSizes({180, 1000});

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(toolbar);
  layout->addWidget(m_splitter, 1);

  connect(m_controls, &PlotControlsWidget::settingsEdited, this, &PlotPanel::setSettings);
  connect(m_keysButton, &QToolButton::toggled, m_tree, &QWidget::setVisible);
  connect(m_tree, &QTreeWidget::itemChanged, this, &PlotPanel::onTreeItemChanged);
  if (m_model) {
    connect(m_model, &MetricSeriesModel::keyAdded, this, [this](const QString&) { syncKeys(); });
    connect(m_model, &MetricSeriesModel::runsChanged, this, &PlotPanel::syncKeys);
    connect(m_model, &MetricSeriesModel::modelReset, this, &PlotPanel::syncKeys);
  }
  syncKeys();
}

PlotPanel::~PlotPanel() = default;

MetricSeriesModel* PlotPanel::model() const { return m_model.data(); }

void PlotPanel::syncKeys() {
  const QStringList keys = m_model ? m_model->keys() : QStringList();
  // Plots of keys that no run logs any more go away; new keys get a plot.
  bool changed = false;
  for (auto it = m_plots.begin(); it != m_plots.end();) {
    if (keys.contains(it->first)) {
      ++it;
      continue;
    }
    delete it->second;
    m_shown.erase(it->first);
    it = m_plots.erase(it);
    changed = true;
  }
  for (const QString& key : keys) {
    if (m_plots.count(key)) continue;
    addKey(key);
    changed = true;
  }
  if (changed) {
    rebuildTree();
    relayout();
  }
}

void PlotPanel::addKey(const QString& key) {
  // Each plot follows the shared settings and hides its own settings row.
  auto* plot = new PlotWidget(m_model, key, m_content);
  plot->setControlsVisible(false);
  plot->setSettings(m_settings);
  plot->setMinimumHeight(kPlotMinHeight);
  plot->hide();
  connect(plot, &PlotWidget::activated, this, [this](const QString& k) { m_currentKey = k; });
  m_plots[key] = plot;
  m_shown[key] = m_newKeysShown;
}

void PlotPanel::rebuildTree() {
  // Groups as tri-state parents, keys as checkable children, both in display order.
  m_updatingTree = true;
  m_tree->clear();
  QTreeWidgetItem* groupItem = nullptr;
  QString currentGroup;
  for (const QString& key : m_model ? m_model->keys() : QStringList()) {
    const QString group = metricGroup(key);
    if (!groupItem || group != currentGroup) {
      currentGroup = group;
      groupItem = new QTreeWidgetItem(m_tree, {metricGroupTitle(group)});
      groupItem->setData(0, kKeyRole, QString());
      groupItem->setFlags(groupItem->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsAutoTristate);
      groupItem->setExpanded(true);
    }
    auto* item = new QTreeWidgetItem(groupItem, {metricLeaf(key)});
    item->setData(0, kKeyRole, key);
    item->setToolTip(0, key);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(0, isKeyShown(key) ? Qt::Checked : Qt::Unchecked);
  }
  m_updatingTree = false;
}

void PlotPanel::onTreeItemChanged(QTreeWidgetItem* item, int column) {
  // Only key rows matter; a group toggle reaches here once per child.
  if (m_updatingTree || column != 0) return;
  const QString key = item->data(0, kKeyRole).toString();
  if (key.isEmpty() || !m_plots.count(key)) return;
  const bool shown = item->checkState(0) == Qt::Checked;
  if (m_shown[key] == shown) return;
  m_shown[key] = shown;
  relayout();
}

void PlotPanel::relayout() {
  // Take every plot out of the old sections before deleting them.
  for (auto& [key, plot] : m_plots) {
    plot->hide();
    plot->setParent(m_content);
  }
  qDeleteAll(m_sections);
  m_sections.clear();
  while (QLayoutItem* item = m_contentLayout->takeAt(0)) delete item;

  // One titled grid per group with at least one shown key.
  QGridLayout* grid = nullptr;
  QString currentGroup;
  int index = 0;
  for (const QString& key : shownKeys()) {
    const QString group = metricGroup(key);
    if (!grid || group != currentGroup) {
      currentGroup = group;
      auto* title = new QLabel(metricGroupTitle(group), m_content);
      QFont f = title->font();
      f.setBold(true);
      f.setPointSizeF(f.pointSizeF() * 1.15);
      title->setFont(f);
      auto* holder = new QWidget(m_content);
      grid = new QGridLayout(holder);
      grid->setContentsMargins(0, 0, 0, 8);
      for (int c = 0; c < m_columns; ++c) grid->setColumnStretch(c, 1);
      m_contentLayout->addWidget(title);
      m_contentLayout->addWidget(holder);
      m_sections << title << holder;
      // Widgets added to an already visible panel would only show on the next event loop pass.
      title->show();
      holder->show();
      index = 0;
    }
    PlotWidget* plot = m_plots.at(key);
    grid->addWidget(plot, index / m_columns, index % m_columns);
    plot->show();
    ++index;
  }
  m_contentLayout->addStretch(1);
}

void PlotPanel::setSettings(const PlotSettings& settings) {
  if (settings == m_settings) return;
  m_settings = settings;
  m_controls->setSettings(settings);
  for (auto& [key, plot] : m_plots) plot->setSettings(settings);
  // The plots clamp the weight; report what they actually use.
  if (!m_plots.empty()) m_settings = m_plots.begin()->second->settings();
  emit settingsChanged(m_settings);
}

QStringList PlotPanel::shownKeys() const {
  QStringList keys;
  for (const QString& key : m_model ? m_model->keys() : QStringList())
    if (isKeyShown(key)) keys << key;
  return keys;
}

bool PlotPanel::isKeyShown(const QString& key) const {
  const auto it = m_shown.find(key);
  return it != m_shown.end() && it->second;
}

void PlotPanel::setKeyShown(const QString& key, bool shown) {
  if (!m_plots.count(key) || isKeyShown(key) == shown) return;
  m_shown[key] = shown;
  rebuildTree();
  relayout();
}

void PlotPanel::setShownKeys(const QStringList& keys) {
  for (auto& [key, shown] : m_shown) shown = keys.contains(key);
  rebuildTree();
  relayout();
}

void PlotPanel::setColumns(int columns) {
  columns = std::max(columns, 1);
  if (columns == m_columns) return;
  m_columns = columns;
  relayout();
}

PlotWidget* PlotPanel::plotForKey(const QString& key) const {
  const auto it = m_plots.find(key);
  return it == m_plots.end() ? nullptr : it->second;
}

QList<PlotWidget*> PlotPanel::shownPlots() const {
  QList<PlotWidget*> plots;
  for (const QString& key : shownKeys()) plots << m_plots.at(key);
  return plots;
}

PlotWidget* PlotPanel::currentPlot() const {
  if (isKeyShown(m_currentKey)) return m_plots.at(m_currentKey);
  const QList<PlotWidget*> plots = shownPlots();
  return plots.isEmpty() ? nullptr : plots.front();
}

bool PlotPanel::selectPlot(const QString& key) {
  if (!m_plots.count(key)) return false;
  m_currentKey = key;
  return true;
}

void PlotPanel::setKeyListVisible(bool visible) {
  // The button and the tree stay in step whichever is used.
  m_keysButton->setChecked(visible);
  m_tree->setVisible(visible);
}

bool PlotPanel::isKeyListVisible() const { return m_keysButton->isChecked(); }

bool PlotPanel::exportCurrentCsv(const QString& path, QString* error) {
  PlotWidget* plot = currentPlot();
  if (!plot) {
    if (error) *error = tr("no plot is shown");
    return false;
  }
  return plot->saveCsv(path, error);
}

bool PlotPanel::exportCurrent(const QString& path, ImageFormat format, QSize size, QString* error) {
  PlotWidget* plot = currentPlot();
  if (!plot) {
    if (error) *error = tr("no plot is shown");
    return false;
  }
  return plot->saveImage(path, format, size.width(), size.height(), error);
}

PlotExportReport PlotPanel::exportAll(const QString& folder, QSize size) {
  PlotExportReport report;
  const auto record = [&report](bool ok, const QString& path, const QString& error) {
    if (ok)
      report.files << path;
    else
      report.ok = false, report.errors << (error.isEmpty() ? path : error);
  };
  QDir dir(folder);
  if (!dir.mkpath(QStringLiteral("."))) {
    record(false, folder, tr("%1: cannot create the folder").arg(folder));
    return report;
  }

  // Every shown plot in the three image formats plus its own CSV.
  for (PlotWidget* plot : shownPlots()) {
    const QString stem = dir.absoluteFilePath(metricFileStem(plot->metricKey()));
    for (ImageFormat format : {ImageFormat::Png, ImageFormat::Pdf, ImageFormat::Svg}) {
      const QString path = stem + QLatin1Char('.') + imageFormatSuffix(format);
      QString error;
      record(plot->saveImage(path, format, size.width(), size.height(), &error), path, error);
    }
    const QString csvPath = stem + QStringLiteral(".csv");
    QString error;
    record(plot->saveCsv(csvPath, &error), csvPath, error);
  }

  // All data of all runs in long format, and the events.
  if (m_model) {
    QString error;
    const QString longPath = dir.absoluteFilePath(QStringLiteral("metrics_long.csv"));
    record(writeLongCsv(*m_model, longPath, &error), longPath, error);
    const QString eventsPath = dir.absoluteFilePath(QStringLiteral("events.csv"));
    record(writeEventsCsv(*m_model, eventsPath, &error), eventsPath, error);
  }
  return report;
}

void PlotPanel::exportCurrentInteractively(ImageFormat format) {
  PlotWidget* plot = currentPlot();
  if (!plot) return;
  const QString suffix = imageFormatSuffix(format);
  const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"),
                                                    metricFileStem(plot->metricKey()) + QLatin1Char('.') + suffix,
                                                    tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix));
  if (path.isEmpty()) return;
  QString error;
  if (!exportCurrent(path, format, QSize(std::max(plot->width(), 800), std::max(plot->height(), 500)), &error))
    QMessageBox::warning(this, tr("Export failed"), error);
}

void PlotPanel::exportCurrentCsvInteractively() {
  PlotWidget* plot = currentPlot();
  if (!plot) return;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export data"), metricFileStem(plot->metricKey()) + QStringLiteral(".csv"), tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!plot->saveCsv(path, &error)) QMessageBox::warning(this, tr("Export failed"), error);
}

void PlotPanel::exportAllInteractively() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Export all plots to"));
  if (folder.isEmpty()) return;
  const PlotExportReport report = exportAll(folder);
  if (!report.ok) QMessageBox::warning(this, tr("Export incomplete"), report.errors.join(QLatin1Char('\n')));
}

}  // namespace dojo::widgets
