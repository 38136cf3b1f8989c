#pragma once

#include <QColor>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>
#include <span>
#include <vector>

#include "widgets/plots/metric_series.h"

namespace dojo::widgets {

/// How one run appears in the plots.
struct RunInfo {
  QString id;           ///< Stable run identifier (e.g. the run directory name); never empty.
  QString displayName;  ///< Name shown in legends and read-outs; the id when empty.
  QColor colour;        ///< Trace colour; an invalid colour picks the next palette colour.
  bool visible = true;  ///< Whether plots draw this run.
};

/// Something that happened during a run, drawn as a vertical line in every plot of that run.
struct EventMarker {
  double step = 0.0;      ///< Total env steps when it happened (≥ 0).
  double wallTime = 0.0;  ///< Seconds since the run started (≥ 0).
  QString label;          ///< Short text drawn at the top of the line, e.g. "lr".
  QString tooltip;        ///< Full text shown on hover, e.g. "learning_rate 3e-4 → 1e-3".
};

/// One delivery from a training thread: new points of several keys of one run, plus new events.
/// A plain value type, so it can be copied across threads (queued signal or invokeMethod).
struct MetricBatch {
  /// The points of one key, in step order.
  struct KeyPoints {
    QString key;                      ///< Metric key, e.g. "rollout/ep_return".
    std::vector<MetricPoint> points;  ///< New points of that key.
  };
  QString runId;                    ///< The run the batch belongs to.
  std::vector<KeyPoints> series;    ///< New points per key.
  std::vector<EventMarker> events;  ///< Events since the previous batch.
};

/// All metric series of all runs shown in the studio, fed from the GUI thread.
///
/// The training thread sends copies in batches (≤ 30 Hz); the GUI thread hands them to
/// appendBatch(). Keys are namespaced ("rollout/ep_return", "reward/<term>", "train/<stat>",
/// "eval/mean_return"). Views listen to the signals and read series by (run id, key).
class MetricSeriesModel : public QObject {
  Q_OBJECT

 public:
  /// Creates an empty model.
  explicit MetricSeriesModel(QObject* parent = nullptr);
  ~MetricSeriesModel() override;

  /// Adds a run, or updates name/colour/visibility of the run with the same id.
  void addRun(const RunInfo& info);
  /// Removes a run and all its series and events; unknown ids are ignored.
  void removeRun(const QString& runId);
  /// Shows or hides a run in every plot.
  void setRunVisible(const QString& runId, bool visible);
  /// Removes every run.
  void clear();

  /// Run ids in the order the runs were added.
  QStringList runIds() const;
  /// True if a run with this id exists.
  bool hasRun(const QString& runId) const;
  /// The run's info (colour already resolved); a default RunInfo for unknown ids.
  RunInfo runInfo(const QString& runId) const;

  /// Appends points to one series of one run, creating the run (default look) and the series as needed.
  /// Points must come in non-decreasing step order; earlier steps are dropped. Returns points kept.
  std::size_t appendBatch(const QString& runId, const QString& key, std::span<const MetricPoint> points);
  /// Convenience overload for a vector of points.
  std::size_t appendBatch(const QString& runId, const QString& key, const std::vector<MetricPoint>& points) {
    return appendBatch(runId, key, std::span<const MetricPoint>(points));
  }
  /// Appends a whole batch (every key, then every event); same rules as the per-key overload.
  void appendBatch(const MetricBatch& batch);
  /// Adds an event marker to a run (creating the run if needed).
  void addEvent(const QString& runId, const EventMarker& marker);

  /// The series of (run, key), or nullptr when that run never logged the key.
  const MetricSeries* series(const QString& runId, const QString& key) const;
  /// Every key logged by any run, in display order (see metricKeyLess).
  QStringList keys() const { return m_keys; }
  /// The keys one run has logged, in display order.
  QStringList keysOfRun(const QString& runId) const;
  /// The events of a run in the order they were added (empty for unknown ids).
  const std::vector<EventMarker>& events(const QString& runId) const;

 signals:
  /// A run was added, removed, renamed, recoloured, shown or hidden.
  void runsChanged();
  /// A key appeared for the first time in any run.
  void keyAdded(const QString& key);
  /// Points were appended to the series (runId, key).
  void pointsAppended(const QString& runId, const QString& key);
  /// The events of a run changed.
  void eventsChanged(const QString& runId);
  /// Everything was removed.
  void modelReset();

 private:
  struct Run;
  Run* findRun(const QString& runId) const;
  Run& ensureRun(const QString& runId);
  QColor nextPaletteColour();

  std::vector<std::unique_ptr<Run>> m_runs;
  QStringList m_keys;
  int m_paletteIndex = 0;
};

/// The colour the model gives the n-th run without an explicit colour (a 10-colour cycle).
QColor defaultRunColour(int n);

}  // namespace dojo::widgets

Q_DECLARE_METATYPE(dojo::widgets::MetricBatch)
