#include "app/studio/model_play_controller.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QWidget>

#include "app/app_catalog.h"
#include "app/studio/model_open_dialog.h"
#include "app/studio/training_controller.h"
#include "core/base/resource_dir.h"
#include "core/train/model_file_reader.h"
#include "core/train/model_play.h"

namespace dojo::app {

namespace {

// Read-out refreshes per second while a model plays.
constexpr int kRefreshIntervalMs = 100;

}  // namespace

ModelPlayController::ModelPlayController(TrainingController* controller, QWidget* host, QStatusBar* bar)
    : QObject(host), m_controller(controller) {
  // The actions: open, restart, record (the last two only while a model plays).
  QStyle* s = host->style();
  m_open = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("Open model…"), host);
  m_open->setToolTip(tr("Play a policy-only model file (JSON or ONNX, from robodojo export) in its scene"));
  m_restart = new QAction(s->standardIcon(QStyle::SP_BrowserReload), tr("Restart"), host);
  m_restart->setToolTip(tr("Play the model again from its first episode"));
  m_record = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("Record"), host);
  m_record->setCheckable(true);
  m_record->setToolTip(tr("Keep every following episode as a replay (nothing is written otherwise)"));
  connect(m_open, &QAction::triggered, this, &ModelPlayController::openModelInteractively);
  connect(m_restart, &QAction::triggered, this, [this] {
    if (!m_controller->restartPlay()) return;
    refresh();
    emit logMessage(tr("Restarted %1").arg(QFileInfo(m_path).fileName()), false);
  });
  connect(m_record, &QAction::toggled, this, &ModelPlayController::setRecording);

  // The read-out, refreshed while playing; leaving play mode clears it.
  m_label = new QLabel(bar);
  m_label->setObjectName("modelPlayLabel");
  m_label->setContentsMargins(6, 0, 6, 0);
  bar->addWidget(m_label);
  m_timer = new QTimer(this);
  m_timer->setInterval(kRefreshIntervalMs);
  connect(m_timer, &QTimer::timeout, this, &ModelPlayController::refresh);
  connect(controller, &TrainingController::playChanged, this, [this] {
    const bool playing = m_controller->isPlaying();
    m_restart->setEnabled(playing);
    m_record->setEnabled(playing);
    if (playing) {
      m_timer->start();
    } else {
      m_timer->stop();
      m_path.clear();
      m_record->setChecked(false);
    }
    refresh();
  });
  m_restart->setEnabled(false);
  m_record->setEnabled(false);
}

ModelPlayController::~ModelPlayController() = default;

void ModelPlayController::openModelInteractively() {
  // The file, then its facts and the scene to play it in.
  QWidget* host = qobject_cast<QWidget*>(parent());
  const QString path = QFileDialog::getOpenFileName(host, tr("Open model"),
                                                    QString::fromStdString((core::resourceDir() / "models").string()),
                                                    tr("Models (*.json *.onnx);;All files (*)"));
  if (path.isEmpty()) return;
  core::PolicyModel model;
  try {
    model = core::readModelFile(path.toStdString());
  } catch (const std::exception& e) {
    emit problem(tr("Cannot open the model"), QString("%1\n\n%2").arg(path, QString::fromUtf8(e.what())));
    return;
  }
  ModelOpenDialog dialog(path, model, host);
  if (dialog.exec() != QDialog::Accepted) return;
  openModel(path, dialog.sceneId());
}

bool ModelPlayController::openModel(const QString& path, const QString& sceneId) {
  // The CLI's reading and checks (the spaces of every behaviour), with its messages.
  core::OpenedModel opened;
  try {
    opened = core::openModelForScene(appCatalog(), path.toStdString(), sceneId.toStdString(),
                                     core::resourceDir() / "configs");
  } catch (const std::exception& e) {
    emit problem(tr("Cannot play the model"), QString("%1\n\n%2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }

  // Play mode over a factory of fresh play sessions; recordings of this play get a folder of their own.
  m_path = path;
  m_model = std::move(opened.model);
  m_config = core::modelPlayConfig(opened);
  const QString stem = QFileInfo(path).completeBaseName();
  m_recordingFolder =
      QDir(m_controller->workspace())
          .filePath(QString("recordings/%1-%2").arg(stem, QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")));
  const QString title = tr("%1 in %2").arg(stem, QString::fromStdString(m_config.sceneId));
  const QString keptPath = path;
  if (!m_controller->play([this] { return makeSession(); }, title)) {
    m_path.clear();
    return false;
  }
  m_path = keptPath;
  emit logMessage(tr("Opened model %1 (%2, step %L3) in %4")
                      .arg(path, QString::fromStdString(m_model.algorithm))
                      .arg(m_model.step)
                      .arg(QString::fromStdString(m_config.sceneId)),
                  false);
  refresh();
  return true;
}

std::unique_ptr<core::Session> ModelPlayController::makeSession() {
  // A fresh session with its own tally; Record, when on, holds for it from its first safe point.
  auto tally = std::make_shared<core::EpisodeTally>();
  std::unique_ptr<core::Session> session =
      core::playModel(appCatalog(), m_model, m_config, m_recordingFolder.toStdString());
  session->addCallback(tally.get());
  if (m_record->isChecked()) session->submit("trainer", "record_every_n", "1");
  m_previousTally = std::move(m_tally);
  m_tally = std::move(tally);
  return session;
}

void ModelPlayController::setRecording(bool on) {
  // Recording is the session's Live record_every_n (every episode from the next one on).
  if (!m_controller->isPlaying() || !m_controller->isSessionActive()) return;
  if (!m_controller->editParam("trainer", "record_every_n", core::ParamValue(on ? 1LL : 0LL))) return;
  emit logMessage(on ? tr("Recording every episode from the next one to %1/replays").arg(m_recordingFolder)
                     : tr("Recording stopped"),
                  false);
}

QString ModelPlayController::sceneId() const {
  return m_path.isEmpty() ? QString() : QString::fromStdString(m_config.sceneId);
}

core::EpisodeTallyState ModelPlayController::tally() const {
  return m_tally ? m_tally->state() : core::EpisodeTallyState{};
}

QString ModelPlayController::statusText() const { return m_label->text(); }

void ModelPlayController::refresh() {
  // "model · episode k, step t, return r · last r'" (the status bar's Return has the mean, the title the path).
  if (!m_controller->isPlaying() || m_path.isEmpty()) {
    m_label->clear();
    return;
  }
  const core::EpisodeTallyState t = tally();
  QString text = tr("%1 · episode %L2, step %L3, return %4")
                     .arg(QFileInfo(m_path).completeBaseName())
                     .arg(t.finishedEpisodes + 1)
                     .arg(t.episodeSteps)
                     .arg(t.episodeReturn, 0, 'f', 1);
  if (t.lastReturn) {
    text += tr(" · last %1").arg(*t.lastReturn, 0, 'f', 1);
    if (t.lastSuccess) text += *t.lastSuccess ? tr(" (success)") : tr(" (no success)");
  }
  if (m_record->isChecked()) text += tr(" · recording");
  m_label->setText(text);
  m_label->setToolTip(tr("%1 in %2").arg(m_path, QString::fromStdString(m_config.sceneId)));
}

}  // namespace dojo::app
