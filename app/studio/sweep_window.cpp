#include "app/studio/sweep_window.h"

#include <qcustomplot.h>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cstdlib>

#include "core/base/resource_dir.h"

namespace dojo::app {
namespace {

// The worker program and its Python, found as `robodojo sweep` finds them.
QString workerScript() {
  if (const char* path = std::getenv("ROBODOJO_SWEEP_WORKER"); path && *path) return QString::fromLocal8Bit(path);
  return QString::fromStdString((core::resourceDir().parent_path() / "scripts" / "sweep_worker.py").string());
}

QString workerPython() {
  if (const char* path = std::getenv("ROBODOJO_PYTHON"); path && *path) return QString::fromLocal8Bit(path);
  return "/usr/bin/python3";
}

// Trial colours by state, for the table and the scatter plots.
QColor stateColour(const QString& state) {
  if (state == "COMPLETE") return QColor(31, 119, 180);
  if (state == "PRUNED") return QColor(255, 127, 14);
  if (state == "FAIL") return QColor(214, 39, 40);
  return QColor(127, 127, 127);
}

QString valueText(const std::optional<double>& value) { return value ? QString::number(*value, 'g', 6) : QString(); }

// A new QCustomPlot with titled axes.
QCustomPlot* makePlot(QWidget* parent, const QString& x, const QString& y) {
  auto* plot = new QCustomPlot(parent);
  plot->xAxis->setLabel(x);
  plot->yAxis->setLabel(y);
  plot->setMinimumSize(320, 220);
  return plot;
}

}  // namespace

SweepWindow::SweepWindow(QWidget* parent) : QMainWindow(parent) {
  // Top: the summary line; left: the trials table; right: the plots in tabs.
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  m_summary = new QLabel(central);
  m_summary->setWordWrap(true);
  layout->addWidget(m_summary);
  auto* splitter = new QSplitter(Qt::Horizontal, central);
  layout->addWidget(splitter, 1);

  auto* left = new QWidget(splitter);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  m_table = new QTableWidget(left);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->setVisible(false);
  leftLayout->addWidget(m_table, 1);
  auto* openButton = new QPushButton(tr("Open trial as run"), left);
  leftLayout->addWidget(openButton);
  connect(openButton, &QPushButton::clicked, this, [this] { openSelectedTrial(); });
  connect(m_table, &QTableWidget::cellDoubleClicked, this, [this] { openSelectedTrial(); });

  m_tabs = new QTabWidget(splitter);
  m_history = makePlot(m_tabs, tr("trial"), tr("objective"));
  m_tabs->addTab(m_history, tr("Optimization history"));
  auto* scatterPage = new QWidget(m_tabs);
  auto* scatterLayout = new QVBoxLayout(scatterPage);
  m_scatterParam = new QComboBox(scatterPage);
  scatterLayout->addWidget(m_scatterParam);
  m_scatter = makePlot(scatterPage, tr("parameter"), tr("objective"));
  scatterLayout->addWidget(m_scatter, 1);
  m_tabs->addTab(scatterPage, tr("Parameter vs objective"));
  connect(m_scatterParam, &QComboBox::currentTextChanged, this, [this] { drawScatter(); });
  m_importance = makePlot(m_tabs, tr("importance"), QString());
  m_tabs->addTab(m_importance, tr("Importances"));
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  setCentralWidget(central);

  // File: another sweep, export the importance chart, close.
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open sweep…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open sweep folder"), m_dir);
    if (!dir.isEmpty()) openSweep(dir);
  });
  file->addAction(tr("Export importances…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export importances"), m_dir + "/importances.png",
                                                      tr("Images (*.png *.pdf)"));
    if (!path.isEmpty() && !exportImportances(path))
      QMessageBox::warning(this, tr("Export importances"), tr("Could not write %1").arg(path));
  });
  file->addAction(tr("Close"), this, &QWidget::close);

  // The background refresh: one status process at a time, on a timer.
  m_timer = new QTimer(this);
  connect(m_timer, &QTimer::timeout, this, [this] { refresh(); });
  m_status = new QProcess(this);
  connect(m_status, &QProcess::finished, this, [this](int code, QProcess::ExitStatus) {
    SweepState fresh;
    QString error;
    if (code == 0 && readSweepState(m_dir + "/sweep_state.json", fresh, error)) {
      showState(fresh);
    } else {
      const QString why = QString::fromLocal8Bit(m_status->readAllStandardError()).trimmed();
      m_summary->setText(tr("Cannot refresh: %1").arg(why.isEmpty() ? error : why));
    }
  });
  resize(1280, 800);
}

SweepWindow::~SweepWindow() {
  m_timer->stop();
  m_status->disconnect(this);
  if (m_status->state() != QProcess::NotRunning) {
    m_status->kill();
    m_status->waitForFinished(2000);
  }
}

bool SweepWindow::openSweep(const QString& dir) {
  m_dir = QFileInfo(dir).absoluteFilePath();
  setWindowTitle(tr("Sweep — %1").arg(QFileInfo(m_dir).fileName()));
  if (!QFileInfo::exists(m_dir + "/sweep.json")) {
    m_summary->setText(tr("%1 is not a sweep folder (no sweep.json); run robodojo sweep first").arg(m_dir));
    return false;
  }
  // The last state written shows at once; a refresh follows in the background.
  SweepState last;
  QString error;
  if (readSweepState(m_dir + "/sweep_state.json", last, error)) showState(last);
  refresh();
  if (!m_timer->isActive()) m_timer->start(3000);
  return true;
}

void SweepWindow::setRefreshInterval(int milliseconds) {
  if (milliseconds <= 0)
    m_timer->stop();
  else
    m_timer->start(milliseconds);
}

void SweepWindow::refresh() {
  if (m_dir.isEmpty() || m_status->state() != QProcess::NotRunning) return;
  m_status->start(workerPython(),
                  {workerScript(), "status", m_dir + "/sweep.json", "--json", m_dir + "/sweep_state.json"});
}

void SweepWindow::showState(const SweepState& state) {
  // Keep the selection and the scatter parameter across refreshes.
  const int selected = selectedTrial();
  const QString param = m_scatterParam->currentText();
  m_state = state;
  int complete = 0, pruned = 0, failed = 0, running = 0;
  for (const auto& t : m_state.trials) {
    complete += t.state == "COMPLETE";
    pruned += t.state == "PRUNED";
    failed += t.state == "FAIL";
    running += t.state == "RUNNING" || t.state == "WAITING";
  }
  const SweepTrial* best = m_state.trial(m_state.best);
  m_summary->setText(
      tr("<b>%1</b>: %2 %3 — %4 complete, %5 pruned, %6 failed, %7 running or queued of %8; best: %9")
          .arg(m_state.name, m_state.direction, m_state.objective)
          .arg(complete)
          .arg(pruned)
          .arg(failed)
          .arg(running)
          .arg(m_state.budget)
          .arg(best ? tr("trial %1 = %2").arg(best->number).arg(valueText(best->value)) : tr("none yet")));
  fillTable();
  const QStringList keys = m_state.paramKeys();
  QStringList listed;
  for (int i = 0; i < m_scatterParam->count(); ++i) listed << m_scatterParam->itemText(i);
  if (listed != keys) {
    const QSignalBlocker block(m_scatterParam);
    m_scatterParam->clear();
    m_scatterParam->addItems(keys);
  }
  if (keys.contains(param)) m_scatterParam->setCurrentText(param);
  for (int row = 0; row < m_table->rowCount(); ++row)
    if (m_table->item(row, 0)->text().toInt() == selected) m_table->selectRow(row);
  drawHistory();
  drawScatter();
  drawImportances();
  emit stateShown();
}

int SweepWindow::selectedTrial() const {
  const auto rows = m_table->selectionModel() ? m_table->selectionModel()->selectedRows() : QModelIndexList();
  return rows.isEmpty() ? -1 : m_table->item(rows.front().row(), 0)->text().toInt();
}

void SweepWindow::fillTable() {
  // Columns: trial, state, value, duration, then one per parameter.
  const QStringList keys = m_state.paramKeys();
  QStringList headers = {tr("trial"), tr("state"), tr("value"), tr("duration (s)")};
  headers << keys;
  m_table->setColumnCount(headers.size());
  m_table->setHorizontalHeaderLabels(headers);
  m_table->setRowCount(static_cast<int>(m_state.trials.size()));
  for (int row = 0; row < static_cast<int>(m_state.trials.size()); ++row) {
    const SweepTrial& t = m_state.trials[static_cast<std::size_t>(row)];
    const QString state = t.retryOf >= 0 ? tr("%1 (retry of %2)").arg(t.state).arg(t.retryOf) : t.state;
    const QStringList cells = {QString::number(t.number), state, valueText(t.value),
                               t.duration ? QString::number(*t.duration, 'f', 1) : QString()};
    for (int c = 0; c < headers.size(); ++c) {
      const QString text = c < cells.size() ? cells[c] : t.params.value(keys[c - cells.size()]).toString();
      auto* item = new QTableWidgetItem(text);
      if (c == 1) item->setForeground(stateColour(t.state));
      if (t.number == m_state.best) {
        QFont font = item->font();
        font.setBold(true);
        item->setFont(font);
      }
      m_table->setItem(row, c, item);
    }
  }
  m_table->resizeColumnsToContents();
}

void SweepWindow::drawHistory() {
  // Each finished trial's value as a dot (by state), and the best so far as a step line.
  m_history->clearPlottables();
  for (const QString& state : {QString("COMPLETE"), QString("PRUNED")}) {
    QVector<double> x, y;
    for (const auto& t : m_state.trials)
      if (t.state == state && t.value) {
        x << t.number;
        y << *t.value;
      }
    QCPGraph* graph = m_history->addGraph();
    graph->setName(state == "COMPLETE" ? tr("complete") : tr("pruned (last evaluation)"));
    graph->setLineStyle(QCPGraph::lsNone);
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, stateColour(state), 7));
    graph->setData(x, y);
  }
  QVector<double> bx, by;
  for (const auto& [trial, best] : bestSoFar(m_state)) {
    bx << trial;
    by << best;
  }
  QCPGraph* best = m_history->addGraph();
  best->setName(tr("best so far"));
  best->setLineStyle(QCPGraph::lsStepLeft);
  best->setPen(QPen(QColor(44, 160, 44), 2));
  best->setData(bx, by);
  m_history->legend->setVisible(true);
  m_history->rescaleAxes();
  m_history->xAxis->setRange(-0.5, std::max<double>(1.0, m_state.budget) - 0.5);
  m_history->replot();
}

void SweepWindow::drawScatter() {
  // One parameter against the objective; categorical values get one column each.
  m_scatter->clearPlottables();
  const QString key = m_scatterParam->currentText();
  m_scatter->xAxis->setLabel(key);
  QStringList categories;
  bool numeric = true;
  for (const auto& t : m_state.trials)
    if (t.params.contains(key) && t.params.value(key).typeId() == QMetaType::QString) numeric = false;
  for (const QString& state : {QString("COMPLETE"), QString("PRUNED")}) {
    QVector<double> x, y;
    for (const auto& t : m_state.trials) {
      if (t.state != state || !t.value || !t.params.contains(key)) continue;
      const QVariant v = t.params.value(key);
      if (numeric) {
        x << v.toDouble();
      } else {
        if (!categories.contains(v.toString())) categories << v.toString();
        x << categories.indexOf(v.toString());
      }
      y << *t.value;
    }
    QCPGraph* graph = m_scatter->addGraph();
    graph->setLineStyle(QCPGraph::lsNone);
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, stateColour(state), 7));
    graph->setData(x, y, false);
  }
  if (numeric) {
    m_scatter->xAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
  } else {
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    for (int i = 0; i < categories.size(); ++i) ticker->addTick(i, categories[i]);
    m_scatter->xAxis->setTicker(ticker);
  }
  m_scatter->rescaleAxes();
  const QCPRange x = m_scatter->xAxis->range();
  const double pad = std::max(0.5, 0.05 * x.size());
  m_scatter->xAxis->setRange(x.lower - (numeric ? 0.05 * x.size() : pad), x.upper + (numeric ? 0.05 * x.size() : pad));
  m_scatter->replot();
}

void SweepWindow::drawImportances() {
  // Optuna's importances as horizontal bars, the largest on top.
  m_importance->clearPlottables();
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  auto* bars = new QCPBars(m_importance->yAxis, m_importance->xAxis);
  bars->setBrush(QColor(31, 119, 180, 200));
  bars->setPen(QPen(QColor(31, 119, 180)));
  const int n = static_cast<int>(m_state.importances.size());
  for (int i = 0; i < n; ++i) {
    const auto& [key, value] = m_state.importances[static_cast<std::size_t>(i)];
    bars->addData(n - 1 - i, value);
    ticker->addTick(n - 1 - i, key);
  }
  m_importance->yAxis->setTicker(ticker);
  m_importance->yAxis->setRange(-0.7, std::max(0, n - 1) + 0.7);
  m_importance->xAxis->setRange(0.0, 1.0);
  m_importance->xAxis->setLabel(n == 0 ? tr("importance (needs at least 3 complete trials)")
                                       : tr("importance (fANOVA)"));
  m_importance->replot();
}

bool SweepWindow::exportImportances(const QString& path, int width, int height) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == "pdf") return m_importance->savePdf(path, width, height);
  return m_importance->savePng(path, width, height);
}

void SweepWindow::openSelectedTrial() {
  const SweepTrial* t = m_state.trial(selectedTrial());
  if (!t || t->runDir.isEmpty() || !QFileInfo::exists(t->runDir)) return;
  if (m_openRun) m_openRun(t->runDir);
}

SweepWindow* showSweepWindow(QWidget* parent, const QString& dir, std::function<void(const QString&)> openRun) {
  QString folder = dir;
  if (folder.isEmpty()) folder = QFileDialog::getExistingDirectory(parent, QObject::tr("Open sweep folder"));
  if (folder.isEmpty()) return nullptr;
  auto* window = new SweepWindow(parent);
  window->setWindowFlag(Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->setOpenRunHandler(std::move(openRun));
  window->openSweep(folder);
  window->show();
  return window;
}

SweepWindow* startSweepFromStudio(QWidget* parent, const QString& workspace,
                                  std::function<void(const QString&)> openRun) {
  // The sweep file, the worker count, then `robodojo sweep` detached (it outlives the studio).
  const QString file = QFileDialog::getOpenFileName(parent, QObject::tr("Start sweep"),
                                                    QString::fromStdString((core::resourceDir() / "sweeps").string()),
                                                    QObject::tr("Sweep files (*.yaml *.yml)"));
  if (file.isEmpty()) return nullptr;
  bool ok = false;
  const int workers =
      QInputDialog::getInt(parent, QObject::tr("Start sweep"), QObject::tr("Worker processes:"), 2, 1, 64, 1, &ok);
  if (!ok) return nullptr;
  const QString folder = QDir(workspace).absoluteFilePath("sweeps/" + QFileInfo(file).completeBaseName());
  QDir().mkpath(folder);
  QProcess process;
  process.setProgram(QCoreApplication::applicationFilePath());
  process.setArguments({"sweep", file, "--workers", QString::number(workers), "--out", folder});
  process.setStandardOutputFile(folder + "/sweep.log", QIODevice::Append);
  process.setStandardErrorFile(folder + "/sweep.log", QIODevice::Append);
  if (!process.startDetached()) {
    QMessageBox::warning(parent, QObject::tr("Start sweep"), QObject::tr("Could not start robodojo sweep"));
    return nullptr;
  }
  // The window waits for sweep.json (written once the file is validated and the study created).
  auto* window = showSweepWindow(parent, folder, std::move(openRun));
  QTimer::singleShot(4000, window, [window, folder] { window->openSweep(folder); });
  return window;
}

}  // namespace dojo::app
