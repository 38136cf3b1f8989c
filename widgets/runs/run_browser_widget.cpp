#include "widgets/runs/run_browser_widget.h"

#include <QDir>
#include <QFileSystemWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/runs/run_details_widget.h"
#include "widgets/runs/run_table_model.h"

namespace dojo::widgets {

RunBrowserWidget::RunBrowserWidget(QWidget* parent) : QWidget(parent) {
  // The table: sortable by raw values, filtered by any column's text.
  m_model = new RunTableModel(this);
  m_proxy = new QSortFilterProxyModel(this);
  m_proxy->setSourceModel(m_model);
  m_proxy->setSortRole(RunTableModel::kSortRole);
  m_proxy->setFilterKeyColumn(-1);
  m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
  m_view = new QTableView(this);
  m_view->setModel(m_proxy);
  m_view->setSortingEnabled(true);
  m_view->sortByColumn(RunTableModel::Created, Qt::DescendingOrder);
  m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
  m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_view->verticalHeader()->hide();
  m_view->horizontalHeader()->setStretchLastSection(true);
  m_view->setWordWrap(false);
  m_view->setContextMenuPolicy(Qt::CustomContextMenu);

  m_filter = new QLineEdit(this);
  m_filter->setPlaceholderText("Filter runs (scene, algorithm, status, name)");
  m_filter->setClearButtonEnabled(true);
  connect(m_filter, &QLineEdit::textChanged, m_proxy, &QSortFilterProxyModel::setFilterFixedString);
  auto* refreshButton = new QToolButton(this);
  refreshButton->setText("Refresh");
  connect(refreshButton, &QToolButton::clicked, this, &RunBrowserWidget::refresh);
  m_summary = new QLabel(this);

  // Table on the left (or top), details beside it.
  m_details = new RunDetailsWidget(this);
  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  auto* filterRow = new QHBoxLayout;
  filterRow->addWidget(m_filter, 1);
  filterRow->addWidget(refreshButton);
  leftLayout->addLayout(filterRow);
  leftLayout->addWidget(m_view, 1);
  leftLayout->addWidget(m_summary);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(left);
  splitter->addWidget(m_details);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  // Selection → details; buttons and double-clicks → requests.
  connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &RunBrowserWidget::onCurrentChanged);
  connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this, &RunBrowserWidget::onCurrentChanged);
  connect(m_view, &QTableView::doubleClicked, this, &RunBrowserWidget::openPlotsOfSelection);
  connect(m_view, &QTableView::customContextMenuRequested, this, &RunBrowserWidget::showContextMenu);
  connect(m_details, &RunDetailsWidget::openPlotsClicked, this, &RunBrowserWidget::openPlotsOfSelection);
  connect(m_details, &RunDetailsWidget::continueClicked, this, &RunBrowserWidget::continueCurrent);
  connect(m_details, &RunDetailsWidget::forkClicked, this, &RunBrowserWidget::forkCurrent);
  connect(m_details, &RunDetailsWidget::recordingActivated, this, &RunBrowserWidget::openRecordingRequested);

  // Rescans: at once when the folder's entries change, and periodically for status changes.
  m_watcher = new QFileSystemWatcher(this);
  connect(m_watcher, &QFileSystemWatcher::directoryChanged, this,
          [this] { QTimer::singleShot(200, this, &RunBrowserWidget::refresh); });
  m_timer = new QTimer(this);
  m_timer->setInterval(2000);
  connect(m_timer, &QTimer::timeout, this, &RunBrowserWidget::refresh);
  m_timer->start();
}

void RunBrowserWidget::setFolder(const QString& folder) {
  if (!m_watcher->directories().isEmpty()) m_watcher->removePaths(m_watcher->directories());
  m_folder = folder;
  if (QDir(folder).exists()) m_watcher->addPath(folder);
  refresh();
}

void RunBrowserWidget::setRefreshInterval(int milliseconds) {
  m_timer->stop();
  if (milliseconds > 0) {
    m_timer->setInterval(milliseconds);
    m_timer->start();
  }
}

void RunBrowserWidget::refresh() {
  // A folder created after setFolder gets watched once it exists.
  if (m_watcher->directories().isEmpty() && !m_folder.isEmpty() && QDir(m_folder).exists())
    m_watcher->addPath(m_folder);
  std::vector<RunRecord> records;
  for (const QString& path : findRunFolders(m_folder)) records.push_back(readRunRecord(path));

  // Keep the selection across a reset of the rows.
  const QStringList selected = selectedRunPaths();
  const QString current = currentRunPath();
  const bool reset = records.size() != m_model->records().size();
  m_model->setRecords(std::move(records));
  if (reset) m_view->resizeColumnsToContents();
  if (reset && !selected.isEmpty()) {
    QStringList ordered = selected;
    ordered.removeAll(current);
    if (!current.isEmpty()) ordered.prepend(current);
    selectRuns(ordered);
  }

  int interrupted = 0;
  for (const RunRecord& r : m_model->records()) interrupted += r.status == RunStatus::Interrupted && r.resumable();
  m_summary->setText(
      QString("%1 runs in %2%3")
          .arg(m_model->rowCount())
          .arg(QDir::toNativeSeparators(m_folder))
          .arg(interrupted ? QString(" — <b style='color:#e65100'>%1 interrupted, resumable</b>").arg(interrupted)
                           : QString()));
  // The details follow the shown run's files.
  if (const RunRecord* shown = record(m_shownPath); shown && shown->fingerprint != m_shownFingerprint) {
    m_shownFingerprint = shown->fingerprint;
    m_details->showRun(shown);
  }
  emit refreshed();
}

const std::vector<RunRecord>& RunBrowserWidget::records() const { return m_model->records(); }

const RunRecord* RunBrowserWidget::record(const QString& path) const {
  const int row = m_model->rowOf(path);
  return row < 0 ? nullptr : &m_model->records()[static_cast<std::size_t>(row)];
}

std::vector<RunRecord> RunBrowserWidget::interruptedRuns() const {
  std::vector<RunRecord> out;
  for (const RunRecord& r : m_model->records())
    if (r.status == RunStatus::Interrupted && r.resumable()) out.push_back(r);
  return out;
}

QStringList RunBrowserWidget::selectedRunPaths() const {
  QStringList paths;
  QModelIndexList rows = m_view->selectionModel()->selectedRows();
  std::sort(rows.begin(), rows.end(), [](const QModelIndex& a, const QModelIndex& b) { return a.row() < b.row(); });
  for (const QModelIndex& index : rows) paths << index.data(RunTableModel::kPathRole).toString();
  return paths;
}

void RunBrowserWidget::selectRuns(const QStringList& paths) {
  QItemSelection selection;
  QModelIndex first;
  for (const QString& path : paths) {
    const int row = m_model->rowOf(path);
    if (row < 0) continue;
    const QModelIndex index = m_proxy->mapFromSource(m_model->index(row, 0));
    if (!index.isValid()) continue;
    if (!first.isValid()) first = index;
    selection.select(index, index.siblingAtColumn(RunTableModel::ColumnCount - 1));
  }
  QItemSelectionModel* model = m_view->selectionModel();
  model->select(selection, QItemSelectionModel::ClearAndSelect);
  if (first.isValid()) model->setCurrentIndex(first, QItemSelectionModel::NoUpdate);
  onCurrentChanged();
}

QString RunBrowserWidget::currentRunPath() const {
  const QModelIndex current = m_view->selectionModel()->currentIndex();
  if (current.isValid() && m_view->selectionModel()->isRowSelected(current.row(), current.parent()))
    return current.data(RunTableModel::kPathRole).toString();
  const QStringList selected = selectedRunPaths();
  return selected.isEmpty() ? QString() : selected.first();
}

void RunBrowserWidget::onCurrentChanged() {
  const QString path = currentRunPath();
  const RunRecord* shown = record(path);
  if (path == m_shownPath && shown && shown->fingerprint == m_shownFingerprint) return;
  m_shownPath = shown ? path : QString();
  m_shownFingerprint = shown ? shown->fingerprint : 0;
  m_details->showRun(shown);
}

bool RunBrowserWidget::refuseUnreadable(const QString& path, const QString& action) {
  const RunRecord* r = record(path);
  if (!r) return true;
  if (r->status != RunStatus::Unreadable) return false;
  emit problemFound(QString("Cannot %1").arg(action), QString("%1\n\n%2").arg(r->path, r->problem));
  return true;
}

void RunBrowserWidget::openPlotsOfSelection() {
  QStringList paths;
  for (const QString& path : selectedRunPaths())
    if (!refuseUnreadable(path, "open the run")) paths << path;
  if (!paths.isEmpty()) emit openPlotsRequested(paths);
}

void RunBrowserWidget::continueCurrent() {
  const QString path = currentRunPath();
  if (path.isEmpty() || refuseUnreadable(path, "continue the run")) return;
  const QString checkpoint = m_details->selectedCheckpoint();
  if (checkpoint.isEmpty()) {
    emit problemFound("Cannot continue the run",
                      path + "\n\nThe run has no periodic checkpoint (checkpoints/step_<N>.ckpt).");
    return;
  }
  emit continueRequested(path, checkpoint);
}

void RunBrowserWidget::forkCurrent() {
  const QString path = currentRunPath();
  if (path.isEmpty() || refuseUnreadable(path, "fork the run")) return;
  const QString checkpoint = m_details->selectedCheckpoint();
  if (checkpoint.isEmpty()) {
    emit problemFound("Cannot fork the run", path + "\n\nThe run has no checkpoint to fork from.");
    return;
  }
  emit forkRequested(path, checkpoint);
}

void RunBrowserWidget::showContextMenu(const QPoint& position) {
  // The same actions as the buttons, on the row under the cursor (added to the selection).
  const QModelIndex index = m_view->indexAt(position);
  if (!index.isValid()) return;
  if (!m_view->selectionModel()->isRowSelected(index.row(), {}))
    selectRuns({index.data(RunTableModel::kPathRole).toString()});
  const RunRecord* r = record(currentRunPath());
  QMenu menu(this);
  menu.addAction("Open plots", this, &RunBrowserWidget::openPlotsOfSelection);
  QAction* resume = menu.addAction(r && r->status == RunStatus::Interrupted ? "Resume" : "Continue", this,
                                   &RunBrowserWidget::continueCurrent);
  resume->setEnabled(m_details->continueButton()->isEnabled());
  QAction* fork = menu.addAction("Fork…", this, &RunBrowserWidget::forkCurrent);
  fork->setEnabled(m_details->forkButton()->isEnabled());
  menu.exec(m_view->viewport()->mapToGlobal(position));
}

}  // namespace dojo::widgets
