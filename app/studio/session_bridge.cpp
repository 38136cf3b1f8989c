#include "app/studio/session_bridge.h"

#include <filesystem>
#include <string_view>

#include "core/train/run_log_schema.h"

#include "app/studio/training_controller.h"

namespace dojo::app {

namespace {

// The metric key of a run log column, as the run folder's reader gives it (core/train/run_log_schema).
QString keyOf(core::RunLog log, std::string_view column) {
  return QString::fromStdString(core::metricKeyOf(log, column));
}

}  // namespace

SessionBridge::SessionBridge(const std::vector<core::BehaviourInfo>& behaviours) {
  // Per behaviour: its name (a key suffix when there are several) and its reward term keys.
  m_several = behaviours.size() > 1;
  for (const core::BehaviourInfo& info : behaviours) {
    m_names.push_back(info.name);
    QStringList terms;
    for (const core::RewardTermSpec& term : info.rewardTerms)
      terms << keyOf(core::RunLog::Metrics, std::string(core::kRewardColumnPrefix) + term.key);
    m_termKeys.push_back(terms);
  }
}

void SessionBridge::take(Pending& out) {
  out = Pending{};
  std::lock_guard lock(m_mutex);
  std::swap(out, m_pending);
}

QString SessionBridge::keyFor(const QString& key, int behaviour) const {
  if (behaviour < 0 || behaviour >= static_cast<int>(m_names.size())) return key;
  return QString::fromStdString(
      core::behaviourMetricKey(key.toStdString(), m_names[static_cast<std::size_t>(behaviour)], m_several));
}

void SessionBridge::add(const QString& key, const widgets::MetricPoint& point) {
  m_pending.points[key].push_back(point);
}

void SessionBridge::log(const QString& line, bool error) {
  std::lock_guard lock(m_mutex);
  m_pending.log.emplace_back(line, error);
}

void SessionBridge::onEpisode(const core::EpisodeRecord& record) {
  // Return, length and each reward term's episode sum, at the step the episode ended.
  m_episodes = record.episode;
  m_wallTime = record.wallTime;
  widgets::MetricPoint point{static_cast<double>(record.step), static_cast<double>(record.episode), record.wallTime,
                             record.summary.episodeReturn};
  std::lock_guard lock(m_mutex);
  add(keyFor(keyOf(core::RunLog::Metrics, core::kColumnReturn), record.behaviour), point);
  point.value = static_cast<double>(record.summary.length);
  add(keyFor(keyOf(core::RunLog::Metrics, core::kColumnLength), record.behaviour), point);
  if (record.behaviour >= 0 && record.behaviour < static_cast<int>(m_termKeys.size())) {
    const QStringList& terms = m_termKeys[static_cast<std::size_t>(record.behaviour)];
    for (int i = 0; i < terms.size() && i < record.summary.termSums.size(); ++i) {
      point.value = record.summary.termSums[i];
      add(keyFor(terms[i], record.behaviour), point);
    }
  }
  // The curriculum level, keyed as the run folder's reader keys metrics.csv columns (suffixed with several behaviours).
  if (record.curriculumLevel) {
    point.value = *record.curriculumLevel;
    add(keyFor(keyOf(core::RunLog::Metrics, core::kColumnCurriculumLevel), record.behaviour), point);
  }
}

void SessionBridge::onUpdate(const core::UpdateRecord& record) {
  // Every statistic of the update, under its train.csv column's key (train/ unless namespaced).
  m_wallTime = record.wallTime;
  widgets::MetricPoint point{static_cast<double>(record.step), static_cast<double>(m_episodes.load()), record.wallTime,
                             0.0};
  std::lock_guard lock(m_mutex);
  for (const auto& [key, value] : record.stats) {
    point.value = value;
    add(keyFor(keyOf(core::RunLog::Train, key), record.behaviour), point);
  }
}

void SessionBridge::onEvaluation(const core::EvalResult& result, bool best) {
  // Mean return (and success rate where defined), plus a log line.
  widgets::MetricPoint point{static_cast<double>(result.step), static_cast<double>(m_episodes.load()),
                             m_wallTime.load(), result.meanReturn};
  {
    std::lock_guard lock(m_mutex);
    add(keyOf(core::RunLog::Eval, core::kColumnMeanReturn), point);
    if (result.definesSuccess) {
      point.value = result.successRate;
      add(keyOf(core::RunLog::Eval, core::kColumnSuccessRate), point);
    }
  }
  log(tr("Evaluation at step %1: mean return %2 ± %3 over %4 episodes%5")
          .arg(result.step)
          .arg(result.meanReturn, 0, 'f', 1)
          .arg(result.stdReturn, 0, 'f', 1)
          .arg(result.episodes)
          .arg(best ? tr(" (best so far)") : QString()),
      false);
}

void SessionBridge::onEvent(const core::SessionEvent& event) {
  // Every event goes to the log; applied parameter edits and curriculum advances also become plot markers.
  auto marker = paramEventMarker(event.json);
  if (!marker) marker = curriculumEventMarker(event.json);
  if (!marker) marker = pushEventMarker(event.json);
  if (marker) {
    std::lock_guard lock(m_mutex);
    m_pending.markers.push_back(*marker);
    m_pending.log.emplace_back(tr("Step %1: %2").arg(event.step).arg(marker->tooltip), false);
    return;
  }
  const bool error = event.type == "error";
  QString line = tr("Step %1: %2").arg(event.step).arg(QString::fromStdString(event.type));
  if (error) line += "  " + QString::fromStdString(event.json);
  log(line, error);
}

void SessionBridge::onCheckpoint(const std::string& path, long long step) {
  // The file name is enough; the run folder is logged when the run starts.
  const QString name = QString::fromStdString(std::filesystem::path(path).filename().string());
  log(tr("Checkpoint at step %1: %2").arg(step).arg(name), false);
}

void SessionBridge::onFinished(const core::SessionState& state) {
  // How the run ended, with the error when it failed.
  const bool failed = state.status == core::RunStatus::Failed;
  QString line = tr("Run %1 at step %2").arg(core::runStatusName(state.status)).arg(state.steps);
  if (failed) line += ": " + QString::fromStdString(state.error);
  log(line, failed);
}

void SessionBridge::onStep(const core::AgentBatchEnv& env, long long) {
  // Poses for the viewport, at most 30 times a second; the rest of the steps cost one clock read.
  if (!m_poseSink && !m_cameraSink) return;
  const auto now = std::chrono::steady_clock::now();
  if (m_poseSink && now - m_lastPoses >= std::chrono::milliseconds(33)) {
    m_lastPoses = now;
    env.poses(m_poses);
    m_poseSink(m_poses);
  }
  // Camera frames for the camera dock, decimated further (a scene without cameras hands out none).
  if (m_cameraSink && now - m_lastFrames >= std::chrono::milliseconds(1000 / kCameraFramesPerSecond)) {
    m_lastFrames = now;
    env.cameraFrames(m_frames);
    if (!m_frames.empty()) m_cameraSink(m_frames);
  }
}

}  // namespace dojo::app
