#include "widgets/runs/run_details_widget.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/runs/run_event_log.h"

namespace dojo::widgets {
namespace {

// Event types shown in the timeline besides parameter edits.
const QStringList kTimelineTypes = {
    "start", "param", "pause", "resume", "stop", "finish", "fork", "resume_from_checkpoint", "error"};

QString sizeText(qint64 bytes) {
  if (bytes >= 1 << 20) return QString("%1 MB").arg(static_cast<double>(bytes) / (1 << 20), 0, 'f', 1);
  return QString("%1 kB").arg(static_cast<double>(bytes) / 1024.0, 0, 'f', 0);
}

}  // namespace

RunDetailsWidget::RunDetailsWidget(QWidget* parent) : QWidget(parent) {
  m_header = new QLabel(this);
  m_header->setWordWrap(true);
  m_header->setTextInteractionFlags(Qt::TextSelectableByMouse);

  // The tabs: config, timeline, checkpoints, recordings.
  m_config = new QPlainTextEdit(this);
  m_config->setReadOnly(true);
  m_config->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  m_timeline = new QTableWidget(0, 4, this);
  m_timeline->setHorizontalHeaderLabels({"Step", "Event", "Parameter", QString::fromUtf8("Change (old → new)")});
  m_timeline->verticalHeader()->hide();
  m_timeline->horizontalHeader()->setStretchLastSection(true);
  m_timeline->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_timeline->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_checkpoints = new QListWidget(this);
  m_recordings = new QListWidget(this);
  m_tabs = new QTabWidget(this);
  m_tabs->addTab(m_timeline, "Timeline");
  m_tabs->addTab(m_config, "Config");
  m_tabs->addTab(m_checkpoints, "Checkpoints");
  m_tabs->addTab(m_recordings, "Recordings");

  // The actions.
  m_openPlots = new QPushButton("Open plots", this);
  m_openPlots->setToolTip("Load the selected runs' logs into the plot panel (several runs are overlaid)");
  m_continue = new QPushButton("Continue", this);
  m_continue->setToolTip("Continue training this run from the chosen checkpoint (newest by default)");
  m_fork = new QPushButton("Fork…", this);
  m_fork->setToolTip("Start a new run from the chosen checkpoint with edited parameters");
  m_play = new QPushButton("Play recording", this);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {m_openPlots, m_continue, m_fork, m_play}) buttons->addWidget(b);
  buttons->addStretch(1);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_header);
  layout->addWidget(m_tabs, 1);
  layout->addLayout(buttons);

  connect(m_openPlots, &QPushButton::clicked, this, &RunDetailsWidget::openPlotsClicked);
  connect(m_continue, &QPushButton::clicked, this, &RunDetailsWidget::continueClicked);
  connect(m_fork, &QPushButton::clicked, this, &RunDetailsWidget::forkClicked);
  connect(m_play, &QPushButton::clicked, this, [this] {
    if (QListWidgetItem* item = m_recordings->currentItem())
      emit recordingActivated(item->data(Qt::UserRole).toString());
  });
  connect(m_recordings, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { emit recordingActivated(item->data(Qt::UserRole).toString()); });
  connect(m_recordings, &QListWidget::currentItemChanged, this, &RunDetailsWidget::updateButtons);
  showRun(nullptr);
}

void RunDetailsWidget::showRun(const RunRecord* record) {
  m_hasRun = record != nullptr;
  m_record = record ? *record : RunRecord{};
  m_config->clear();
  m_timeline->setRowCount(0);
  m_checkpoints->clear();
  m_recordings->clear();
  if (!record) {
    m_header->setText("<i>No run selected</i>");
    updateButtons();
    return;
  }

  // Header: name, scene / algorithm, status, steps, parent.
  QString header = QString("<b>%1</b> &nbsp; %2 / %3<br>%4")
                       .arg(record->id.toHtmlEscaped(), record->scene.toHtmlEscaped(),
                            record->algorithm.toHtmlEscaped(), record->statusText().toHtmlEscaped());
  if (record->steps >= 0) header += QString(" &nbsp; step %L1").arg(record->steps);
  if (!record->parentRun.isEmpty())
    header += QString("<br>forked from <b>%1</b> at %2")
                  .arg(record->parentRun.toHtmlEscaped(), record->parentCheckpoint.toHtmlEscaped());
  m_header->setText(header);

  // config.yaml as written.
  QFile config(QDir(record->path).filePath("config.yaml"));
  if (config.open(QIODevice::ReadOnly))
    m_config->setPlainText(QString::fromUtf8(config.readAll()));
  else
    m_config->setPlainText("# no readable config.yaml");

  // The timeline: edits with old → new, and the run's other milestones.
  const RunEventLog log = RunEventLog::read(QDir(record->path).filePath("events.jsonl"));
  for (const RunEvent& event : log.events) {
    if (!kTimelineTypes.contains(event.type)) continue;
    const int row = m_timeline->rowCount();
    m_timeline->insertRow(row);
    auto* step = new QTableWidgetItem(QString("%L1").arg(event.step));
    step->setData(Qt::UserRole, static_cast<qlonglong>(event.step));
    m_timeline->setItem(row, 0, step);
    m_timeline->setItem(row, 1, new QTableWidgetItem(event.type));
    const bool edit = event.type == "param";
    m_timeline->setItem(row, 2, new QTableWidgetItem(edit ? event.section + "." + event.key : QString()));
    m_timeline->setItem(
        row, 3, new QTableWidgetItem(edit ? event.oldValue + QString::fromUtf8(" → ") + event.newValue : event.detail));
    if (edit)
      for (int c = 0; c < 4; ++c) {
        QFont font = m_timeline->item(row, c)->font();
        font.setBold(true);
        m_timeline->item(row, c)->setFont(font);
      }
  }
  for (const QString& problem : log.problems) {
    const int row = m_timeline->rowCount();
    m_timeline->insertRow(row);
    m_timeline->setItem(row, 1, new QTableWidgetItem("unreadable"));
    m_timeline->setItem(row, 3, new QTableWidgetItem(problem));
  }
  m_timeline->resizeColumnsToContents();

  // Checkpoints newest first, then best.ckpt; recordings by name.
  for (const CheckpointEntry& c : record->checkpoints) {
    auto* item = new QListWidgetItem(
        QString("%1    %2    %3").arg(c.name, sizeText(c.bytes), c.modified.toString("yyyy-MM-dd hh:mm:ss")));
    item->setData(Qt::UserRole, c.path);
    m_checkpoints->addItem(item);
  }
  for (const QString& path : record->recordings) {
    auto* item = new QListWidgetItem(QFileInfo(path).fileName());
    item->setData(Qt::UserRole, path);
    m_recordings->addItem(item);
  }
  updateButtons();
}

QString RunDetailsWidget::selectedCheckpoint() const {
  if (QListWidgetItem* item = m_checkpoints->currentItem(); item && item->isSelected())
    return item->data(Qt::UserRole).toString();
  for (const CheckpointEntry& c : m_record.checkpoints)
    if (c.step >= 0) return c.path;
  return {};
}

void RunDetailsWidget::updateButtons() {
  // Unreadable runs keep their buttons so pressing one explains the problem.
  const bool running = m_record.status == RunStatus::Running;
  m_openPlots->setEnabled(m_hasRun);
  m_continue->setEnabled(m_hasRun && !running && !m_record.checkpoints.empty());
  m_continue->setText(m_record.status == RunStatus::Interrupted ? "Resume" : "Continue");
  m_fork->setEnabled(m_hasRun && !m_record.checkpoints.empty());
  m_play->setEnabled(m_hasRun && m_recordings->currentItem() != nullptr);
  if (m_record.status == RunStatus::Unreadable) {
    m_continue->setEnabled(m_hasRun);
    m_fork->setEnabled(m_hasRun);
  }
}

}  // namespace dojo::widgets
