#include "app/studio/training_controller.h"

#include <cmath>
#include <filesystem>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "app/app_catalog.h"
#include "app/studio/session_bridge.h"
#include "app/studio/studio_workspace.h"
#include "core/base/input_error.h"
#include "core/train/run_env.h"
#include "widgets/runs/run_event_log.h"
#include "widgets/runs/run_metrics_loader.h"

namespace dojo::app {

namespace {

// Ticks per second of the GUI-side timer (metric batches, state, poses, pacing).
constexpr int kTickIntervalMs = 33;

// A JSON value as short text for a marker tooltip.
QString jsonValueText(const QJsonValue& value) {
  if (value.isDouble()) return QString::number(value.toDouble(), 'g', 6);
  if (value.isBool()) return value.toBool() ? "true" : "false";
  if (value.isString()) return value.toString();
  if (value.isArray()) {
    QStringList parts;
    for (const QJsonValue& item : value.toArray()) parts << jsonValueText(item);
    return "[" + parts.join(", ") + "]";
  }
  return "?";
}

// The speed factor of a pacing mode (0: unpaced).
double speedFactor(TrainingSpeed speed) {
  switch (speed) {
    case TrainingSpeed::RealTime:
      return 1.0;
    case TrainingSpeed::Times2:
      return 2.0;
    case TrainingSpeed::Times10:
      return 10.0;
    case TrainingSpeed::Fastest:
      return 0.0;
  }
  return 0.0;
}

}  // namespace

std::optional<widgets::EventMarker> paramEventMarker(const std::string& json) {
  // Only well-formed "param" objects with a key make a marker.
  const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(json));
  if (!document.isObject()) return std::nullopt;
  const QJsonObject object = document.object();
  if (object.value("type").toString() != "param" || !object.contains("key")) return std::nullopt;
  widgets::EventMarker marker;
  marker.step = std::max(0.0, object.value("step").toDouble());
  marker.wallTime = std::max(0.0, object.value("wall_time").toDouble());
  marker.label = object.value("key").toString();
  marker.tooltip = marker.label + " " + jsonValueText(object.value("old")) + " → " + jsonValueText(object.value("new"));
  return marker;
}

std::optional<widgets::EventMarker> curriculumEventMarker(const std::string& json) {
  // Only well-formed "curriculum" objects of an advance make a marker.
  const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(json));
  if (!document.isObject()) return std::nullopt;
  const QJsonObject object = document.object();
  if (object.value("type").toString() != "curriculum" || object.value("reason").toString() != "advance")
    return std::nullopt;
  return widgets::curriculumAdvanceMarker(object.value("step").toDouble(), object.value("wall_time").toDouble(),
                                          jsonValueText(object.value("old")), jsonValueText(object.value("new")),
                                          jsonValueText(object.value("success_rate")),
                                          jsonValueText(object.value("window_episodes")));
}

std::optional<widgets::EventMarker> pushEventMarker(const std::string& json) {
  // Only well-formed "push" objects with a body make a marker.
  const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(json));
  if (!document.isObject()) return std::nullopt;
  const QJsonObject object = document.object();
  if (object.value("type").toString() != "push" || !object.contains("body")) return std::nullopt;
  widgets::EventMarker marker;
  marker.step = std::max(0.0, object.value("start").toDouble());
  marker.wallTime = std::max(0.0, object.value("wall_time").toDouble() - object.value("duration").toDouble());
  marker.label = QStringLiteral("push");
  marker.tooltip = QStringLiteral("push %1: up to %2 N for %3 steps (%4 s)")
                       .arg(object.value("body").toString(), jsonValueText(object.value("force")),
                            jsonValueText(object.value("duration_steps")), jsonValueText(object.value("duration")));
  return marker;
}

TrainingController::TrainingController(QString workspace, widgets::MetricSeriesModel* model, QObject* parent)
    : QObject(parent), m_workspace(std::move(workspace)), m_model(model) {
  m_tick.setInterval(kTickIntervalMs);
  connect(&m_tick, &QTimer::timeout, this, &TrainingController::flush);
}

TrainingController::~TrainingController() {
  // The session's destructor stops and joins the worker, which still calls the bridge.
  m_session.reset();
  m_bridge.reset();
}

void TrainingController::setConfig(const core::RunConfig& config) {
  // A run in progress ends first (checkpointed); the next train() starts the new config.
  if (isSessionActive()) stopAndWait();
  leavePlay();
  m_config = config;
  buildPreview();
  emit configChanged();
  emit sceneChanged();
}

void TrainingController::buildPreview() {
  // One env of the config, reset, gives the scene's look and first poses.
  m_renderDescription = {};
  core::PoseSnapshot poses;
  std::vector<core::CameraFrame> frames;
  try {
    std::unique_ptr<core::AgentBatchEnv> env = core::makeRunEnv(appCatalog(), m_config);
    env->reset(static_cast<std::uint64_t>(m_config.trainerConfig().seed));
    m_renderDescription = env->renderDescription();
    env->poses(poses);
    env->cameraFrames(frames);
  } catch (const std::exception& e) {
    emit message(tr("Cannot preview the scene: %1").arg(e.what()), true);
  }
  publishPoses(poses);
  publishCameraFrames(frames);
}

bool TrainingController::isSessionActive() const { return m_sessionActive; }

QString TrainingController::runDirectory() const {
  return m_session ? QString::fromStdString(m_session->runDirectory().root().string()) : QString();
}

bool TrainingController::ensureSession() {
  // Reuse a live session; in play mode play again; otherwise start a new run of the current config, paused.
  if (m_session && m_sessionActive) return true;
  if (isPlaying()) return startPlaySession();
  const QString runDir = freshRunDirectory(m_workspace, QString::fromStdString(m_config.sceneId),
                                           QString::fromStdString(m_config.algorithmId));
  std::unique_ptr<core::Session> session;
  try {
    QDir().mkpath(QFileInfo(runDir).absolutePath());
    session = std::make_unique<core::Session>(appCatalog(), m_config, std::filesystem::path(runDir.toStdString()));
  } catch (const std::exception& e) {
    emit message(tr("Cannot start a run in %1: %2").arg(runDir, e.what()), true);
    return false;
  }
  attachSession(std::move(session));
  emit message(tr("New run in %1").arg(runDir), false);
  return true;
}

void TrainingController::attachSession(std::unique_ptr<core::Session> session, const QString& runId) {
  // The bridge reports to the GUI (the session itself keeps run.lock while it trains).
  m_session.reset();
  m_bridge = std::make_unique<SessionBridge>(session->behaviours());
  m_bridge->setPoseSink([this](const core::PoseSnapshot& poses) { publishPoses(poses); });
  m_bridge->setCameraSink([this](const std::vector<core::CameraFrame>& frames) { publishCameraFrames(frames); });
  session->addCallback(m_bridge.get());
  m_session = std::move(session);
  // The run gets its own traces in the plots (a play session: under the name it was given).
  const QString runDir = runDirectory();
  m_runId = runId.isEmpty() ? QFileInfo(runDir).fileName() : runId;
  // Legends name runs by folder, so overlaid runs of one scene and algorithm stay apart.
  if (!m_model->hasRun(m_runId)) m_model->addRun({m_runId, m_runId, QColor(), true});
  m_session->start(true);
  m_sessionActive = true;
  m_lastState = m_session->state();
  m_tick.start();
}

bool TrainingController::adoptSession(std::unique_ptr<core::Session> session) {
  if (!session || m_phase == Phase::Stopping) return false;
  if (isSessionActive()) stopAndWait();
  leavePlay();
  // The run's config (edits queued in a fork included) becomes the one the panel edits.
  m_config = session->currentConfig();
  buildPreview();
  emit configChanged();
  emit sceneChanged();
  // Its history so far goes into the plots before live points follow.
  const QString runDir = QString::fromStdString(session->runDirectory().root().string());
  const QString id = QFileInfo(runDir).fileName();
  QString error;
  if (!widgets::openRunInModel(*m_model, runDir, id, &error))
    emit message(tr("Cannot load the plots of %1: %2").arg(id, error), true);
  attachSession(std::move(session));
  setPhase(Phase::Paused);
  emit message(tr("Continuing %1 at step %2").arg(runDir).arg(m_lastState.steps), false);
  return true;
}

bool TrainingController::play(PlayFactory factory, const QString& title) {
  if (!factory || m_phase == Phase::Stopping) return false;
  if (isSessionActive()) stopAndWait();
  m_playFactory = std::move(factory);
  m_playTitle = title;
  if (!startPlaySession()) {
    leavePlay();
    return false;
  }
  // The play's scene and config are what the window shows; the episodes get a trace of their own.
  m_config = m_session->currentConfig();
  buildPreview();
  emit configChanged();
  emit sceneChanged();
  emit playChanged();
  setPhase(Phase::Paused);
  return true;
}

bool TrainingController::restartPlay() {
  if (!isPlaying() || m_phase == Phase::Stopping) return false;
  if (isSessionActive()) stopAndWait();
  buildPreview();
  emit sceneChanged();
  if (!startPlaySession()) return false;
  setPhase(Phase::Paused);
  return true;
}

bool TrainingController::startPlaySession() {
  // A fresh session from the factory; the plots start the title's traces over.
  std::unique_ptr<core::Session> session;
  try {
    session = m_playFactory();
  } catch (const std::exception& e) {
    emit message(tr("Cannot play %1: %2").arg(m_playTitle, e.what()), true);
    return false;
  }
  if (m_model->hasRun(m_playTitle)) m_model->removeRun(m_playTitle);
  attachSession(std::move(session), m_playTitle);
  emit message(tr("Playing %1 (nothing is learned or written)").arg(m_playTitle), false);
  return true;
}

void TrainingController::leavePlay() {
  if (!isPlaying()) return;
  m_playFactory = nullptr;
  m_playTitle.clear();
  emit playChanged();
}

void TrainingController::setPhase(Phase phase) {
  m_phase = phase;
  emit phaseChanged();
}

void TrainingController::train() {
  if (m_phase == Phase::Stopping || !ensureSession()) return;
  // Unpaced runs are resumed; paced ones are fed step commands by the tick.
  m_paceClock.start();
  m_paceCarry = 0.0;
  if (speedFactor(m_speed) == 0.0) m_session->resume();
  setPhase(Phase::Running);
}

void TrainingController::pause() {
  if (!m_session || !m_sessionActive || m_phase == Phase::Stopping) return;
  m_session->pause();
  setPhase(Phase::Paused);
}

void TrainingController::stepOnce() {
  if (m_phase == Phase::Stopping || !ensureSession()) return;
  if (m_phase == Phase::Running) m_session->pause();
  m_session->step(1);
  setPhase(Phase::Paused);
}

void TrainingController::stepUpdate() {
  if (m_phase == Phase::Stopping || !ensureSession()) return;
  m_session->stepUpdate();
  setPhase(Phase::Paused);
}

void TrainingController::stop() {
  if (!m_session || !m_sessionActive || m_phase == Phase::Stopping) return;
  m_session->stop();
  setPhase(Phase::Stopping);
}

void TrainingController::stopAndWait() {
  if (!m_session || !m_sessionActive) return;
  m_session->stop();
  m_session->wait();
  flush();
}

void TrainingController::setSpeed(TrainingSpeed speed) {
  const bool wasUnpaced = speedFactor(m_speed) == 0.0;
  m_speed = speed;
  if (m_phase != Phase::Running || !m_session) return;
  // Switching between paced and unpaced while running: hand over between resume and step(n).
  m_paceClock.start();
  m_paceCarry = 0.0;
  const bool unpaced = speedFactor(speed) == 0.0;
  if (unpaced && !wasUnpaced) m_session->resume();
  if (!unpaced && wasUnpaced) m_session->pause();
}

void TrainingController::push(const core::PushSpring& spring) {
  if (m_session && m_sessionActive) m_session->setPush(spring);
}

void TrainingController::endPush() {
  if (m_session && m_sessionActive) m_session->endPush();
}

bool TrainingController::editParam(const QString& section, const QString& key, const core::ParamValue& value) {
  const std::string sectionName = section.toStdString();
  const std::string keyName = key.toStdString();
  try {
    // A live session validates and queues the edit; the config follows so later runs keep it.
    if (m_session && m_sessionActive) m_session->submitValue(sectionName, keyName, value);
    m_config.section(sectionName).set(keyName, value, {"", 0, 0, sectionName + "." + keyName});
    if (sectionName == "scene" && !m_sessionActive) {
      buildPreview();
      emit sceneChanged();
    }
    emit paramChanged(section, key, value);
    return true;
  } catch (const std::exception& e) {
    emit message(tr("Edit refused: %1").arg(e.what()), true);
    return false;
  }
}

void TrainingController::pace() {
  // At paced speeds, issue the env steps the clock owes since the last tick (fractions carry over).
  const double factor = speedFactor(m_speed);
  if (factor == 0.0 || m_phase != Phase::Running || !m_session) return;
  const double seconds = static_cast<double>(m_paceClock.restart()) / 1000.0;
  m_paceCarry += seconds * factor / kDefaultControlPeriod;
  const double whole = std::floor(m_paceCarry);
  if (whole < 1.0) return;
  m_paceCarry -= whole;
  m_session->step(static_cast<long long>(whole));
}

bool TrainingController::takeLatestPoses(core::PoseSnapshot& out) {
  std::lock_guard lock(m_poseMutex);
  if (m_poseVersionTaken == m_poseVersion) return false;
  m_poseVersionTaken = m_poseVersion;
  out = m_poses;
  return true;
}

void TrainingController::publishPoses(const core::PoseSnapshot& snapshot) {
  std::lock_guard lock(m_poseMutex);
  m_poses = snapshot;
  ++m_poseVersion;
}

bool TrainingController::takeLatestCameraFrames(std::vector<core::CameraFrame>& out) {
  std::lock_guard lock(m_frameMutex);
  if (m_frameVersionTaken == m_frameVersion) return false;
  m_frameVersionTaken = m_frameVersion;
  out = m_frames;
  return true;
}

void TrainingController::publishCameraFrames(const std::vector<core::CameraFrame>& frames) {
  std::lock_guard lock(m_frameMutex);
  m_frames = frames;
  ++m_frameVersion;
}

void TrainingController::flush() {
  if (!m_session || !m_bridge) return;
  // One coalesced batch per tick: points per key, then the edit markers.
  SessionBridge::Pending pending;
  m_bridge->take(pending);
  if (!pending.points.empty() || !pending.markers.empty()) {
    widgets::MetricBatch batch;
    batch.runId = m_runId;
    for (auto& [key, points] : pending.points) batch.series.push_back({key, std::move(points)});
    batch.events = std::move(pending.markers);
    m_model->appendBatch(batch);
  }
  for (const auto& [line, error] : pending.log) emit message(line, error);

  // The state for the status bar; a finished worker ends the run.
  m_lastState = m_session->state();
  emit stateUpdated(m_lastState);
  if (m_sessionActive && m_lastState.phase == core::SessionState::Phase::Finished) {
    m_sessionActive = false;
    m_tick.stop();
    setPhase(Phase::Ready);
    return;
  }
  pace();
}

}  // namespace dojo::app
