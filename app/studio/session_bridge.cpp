#include "app/studio/session_bridge.h"

#include <filesystem>

#include "app/studio/training_controller.h"

namespace dojo::app {

SessionBridge::SessionBridge(const std::vector<core::BehaviourInfo>& behaviours) {
  // One key suffix per behaviour ("" for a single one) and its reward term keys.
  for (const core::BehaviourInfo& info : behaviours) {
    m_suffixes.push_back(behaviours.size() > 1 ? "/" + QString::fromStdString(info.name) : QString());
    QStringList terms;
    for (const core::RewardTermSpec& term : info.rewardTerms) terms << QString::fromStdString(term.key);
    m_termKeys.push_back(terms);
  }
}

void SessionBridge::take(Pending& out) {
  out = Pending{};
  std::lock_guard lock(m_mutex);
  std::swap(out, m_pending);
}

QString SessionBridge::keyFor(const QString& key, int behaviour) const {
  if (behaviour < 0 || behaviour >= static_cast<int>(m_suffixes.size())) return key;
  return key + m_suffixes[static_cast<std::size_t>(behaviour)];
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
  add(keyFor("rollout/ep_return", record.behaviour), point);
  point.value = static_cast<double>(record.summary.length);
  add(keyFor("rollout/ep_length", record.behaviour), point);
  if (record.behaviour >= 0 && record.behaviour < static_cast<int>(m_termKeys.size())) {
    const QStringList& terms = m_termKeys[static_cast<std::size_t>(record.behaviour)];
    for (int i = 0; i < terms.size() && i < record.summary.termSums.size(); ++i) {
      point.value = record.summary.termSums[i];
      add(keyFor("reward/" + terms[i], record.behaviour), point);
    }
  }
}

void SessionBridge::onUpdate(const core::UpdateRecord& record) {
  // Every statistic of the update, under train/ unless the learner namespaced it already.
  m_wallTime = record.wallTime;
  widgets::MetricPoint point{static_cast<double>(record.step), static_cast<double>(m_episodes.load()), record.wallTime,
                             0.0};
  std::lock_guard lock(m_mutex);
  for (const auto& [key, value] : record.stats) {
    point.value = value;
    const QString name = QString::fromStdString(key);
    add(keyFor(name.contains('/') ? name : "train/" + name, record.behaviour), point);
  }
}

void SessionBridge::onEvaluation(const core::EvalResult& result, bool best) {
  // Mean return (and success rate where defined), plus a log line.
  widgets::MetricPoint point{static_cast<double>(result.step), static_cast<double>(m_episodes.load()),
                             m_wallTime.load(), result.meanReturn};
  {
    std::lock_guard lock(m_mutex);
    add("eval/mean_return", point);
    if (result.definesSuccess) {
      point.value = result.successRate;
      add("eval/success_rate", point);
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
  // Every event goes to the log; applied parameter edits also become plot markers.
  if (auto marker = paramEventMarker(event.json)) {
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
  if (!m_poseSink) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - m_lastPoses < std::chrono::milliseconds(33)) return;
  m_lastPoses = now;
  env.poses(m_poses);
  m_poseSink(m_poses);
}

}  // namespace dojo::app
