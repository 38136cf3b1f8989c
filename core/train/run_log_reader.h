#pragma once
// Reading a run folder's CSV logs back: each log as a CsvTable, and every metric in them as the
// series the studio plots (the run browser, `robodojo plots`, reports). Nothing else parses them.

#include <filesystem>
#include <string>
#include <vector>

#include "core/train/csv_table.h"
#include "core/train/run_log_schema.h"

namespace dojo::core {

/// One CSV log of the run folder `runDir` (metrics.csv, train.csv or eval.csv), read as
/// CsvTable::read does: a missing file is empty, a torn last line is left out, malformed rows
/// throw InputError naming the file and line.
CsvTable readRunLog(const std::filesystem::path& runDir, RunLog log);

/// One value of a metric, with the step (and the episodes and wall time) it was logged at.
struct RunMetricPoint {
  /// The run's step counter (env steps summed over agents).
  double step = 0.0;
  /// Episodes finished by then.
  double episode = 0.0;
  /// Seconds of wall time since the run began.
  double wallTime = 0.0;
  /// The value (NaN and infinities as written).
  double value = 0.0;
};

/// The points of one metric key, in step order.
struct RunMetricSeries {
  /// The metric key (metricKeyOf(), with behaviourMetricKey()'s suffix where it applies).
  std::string key;
  /// The points, sorted by step (stable, so rows of one step keep their order).
  std::vector<RunMetricPoint> points;
};

/// Every metric of the run folder's CSV logs under the keys the studio shows live: per episode
/// rollout/ep_return, rollout/ep_length and reward/<term> (metrics.csv), per update every
/// statistic (train.csv), per evaluation eval/mean_return and eval/success_rate (eval.csv).
/// metrics.csv and train.csv keys get a "/<behaviour>" suffix when the two files together name
/// several behaviours. Train and eval points get the episodes and wall time of the last episode ended by
/// their step. Series are sorted by key. Missing files and optional columns (success, terms) are
/// fine; a log without one of its fixed columns, a malformed row or a field that is no number
/// throws InputError naming the file and line.
std::vector<RunMetricSeries> readRunMetricSeries(const std::filesystem::path& runDir);

}  // namespace dojo::core
