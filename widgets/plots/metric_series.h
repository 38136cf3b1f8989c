#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace dojo::widgets {

/// Which quantity the horizontal axis of a metric plot shows.
enum class XAxisMode { Steps, Episodes, WallTime };

/// One logged metric value with its position in all three x units.
struct MetricPoint {
  double step = 0.0;      ///< Total env steps when the value was logged (≥ 0).
  double episode = 0.0;   ///< Finished episodes when the value was logged (≥ 0).
  double wallTime = 0.0;  ///< Seconds since the run started (≥ 0).
  double value = 0.0;     ///< The metric value; NaN/inf are kept and drawn as gaps.
};

/// The points of one metric of one run, stored column-wise so each x unit is a sorted array.
///
/// Steps never decrease: a point whose step is below the last one is dropped (and counted).
/// Episode and wall-time columns are clamped to their running maximum so they stay sorted too.
class MetricSeries {
 public:
  /// Appends points in order; returns how many were kept (out-of-order steps are dropped).
  std::size_t append(std::span<const MetricPoint> points);

  /// Number of stored points.
  std::size_t size() const { return m_values.size(); }
  /// True when no point is stored.
  bool empty() const { return m_values.empty(); }
  /// The sorted x column for one axis mode, one entry per point.
  const std::vector<double>& x(XAxisMode mode) const;
  /// The metric values, one entry per point.
  const std::vector<double>& values() const { return m_values; }
  /// The point at index i (0 ≤ i < size()).
  MetricPoint point(std::size_t i) const;
  /// How many appended points were dropped because their step went backwards.
  std::size_t droppedCount() const { return m_dropped; }

 private:
  std::vector<double> m_steps;
  std::vector<double> m_episodes;
  std::vector<double> m_wallTimes;
  std::vector<double> m_values;
  std::size_t m_dropped = 0;
};

/// Index of the first point whose x is ≥ x (binary search over a sorted column).
std::size_t lowerBoundIndex(const std::vector<double>& sortedX, double x);

/// Index of the point whose x is closest to x; size() when the column is empty.
std::size_t nearestIndex(const std::vector<double>& sortedX, double x);

}  // namespace dojo::widgets
