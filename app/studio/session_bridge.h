#pragma once
// SessionBridge: the SessionCallback that copies a session's reports for the GUI thread.

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include "core/train/session.h"
#include "widgets/plots/metric_series_model.h"

namespace dojo::app {

/// Runs on the session's worker: appends each episode, update, evaluation and event to pending
/// points, markers and log lines under a mutex; the GUI thread takes them all at once with take().
class SessionBridge : public core::SessionCallback {
  Q_DECLARE_TR_FUNCTIONS(SessionBridge)

 public:
  /// What the GUI thread takes per tick.
  struct Pending {
    /// Points per metric key, in step order.
    std::map<QString, std::vector<widgets::MetricPoint>> points;
    /// Markers for applied parameter edits.
    std::vector<widgets::EventMarker> markers;
    /// Log lines, each with whether it reports an error.
    std::vector<std::pair<QString, bool>> log;
  };

  /// Prepares metric keys for the session's behaviours (suffixed by name when there are several).
  explicit SessionBridge(const std::vector<core::BehaviourInfo>& behaviours);

  /// Where pose snapshots go (called on the worker thread, at most 30 times a second).
  void setPoseSink(std::function<void(const core::PoseSnapshot&)> sink) { m_poseSink = std::move(sink); }
  /// Where camera frames go (called on the worker thread at most kCameraFramesPerSecond times a
  /// second, and only when the scene has cameras): agent 0's frames, copied at the same safe point
  /// as the poses.
  void setCameraSink(std::function<void(const std::vector<core::CameraFrame>&)> sink) {
    m_cameraSink = std::move(sink);
  }
  /// The camera sink's rate bound: images are larger than poses, and a person reads a few a second.
  static constexpr int kCameraFramesPerSecond = 10;

  /// Moves everything collected since the last call into `out` (which is cleared first).
  void take(Pending& out);

  void onStep(const core::AgentBatchEnv& env, long long step) override;
  void onEpisode(const core::EpisodeRecord& record) override;
  void onUpdate(const core::UpdateRecord& record) override;
  void onEvaluation(const core::EvalResult& result, bool best) override;
  void onEvent(const core::SessionEvent& event) override;
  void onCheckpoint(const std::string& path, long long step) override;
  void onFinished(const core::SessionState& state) override;

 private:
  QString keyFor(const QString& key, int behaviour) const;
  void add(const QString& key, const widgets::MetricPoint& point);
  void log(const QString& line, bool error);

  // Behaviour names (key suffixes when m_several) and each behaviour's reward term keys.
  bool m_several = false;
  std::vector<std::string> m_names;
  std::vector<QStringList> m_termKeys;
  std::atomic<long long> m_episodes{0};
  std::atomic<double> m_wallTime{0.0};
  std::mutex m_mutex;
  Pending m_pending;
  std::function<void(const core::PoseSnapshot&)> m_poseSink;
  std::chrono::steady_clock::time_point m_lastPoses{};
  core::PoseSnapshot m_poses;
  std::function<void(const std::vector<core::CameraFrame>&)> m_cameraSink;
  std::chrono::steady_clock::time_point m_lastFrames{};
  std::vector<core::CameraFrame> m_frames;
};

}  // namespace dojo::app
