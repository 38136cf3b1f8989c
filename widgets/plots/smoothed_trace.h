#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "widgets/plots/ema_smoother.h"
#include "widgets/plots/envelope_decimation.h"
#include "widgets/plots/metric_series.h"
#include "widgets/plots/min_max_pyramid.h"

namespace dojo::widgets {

/// The drawing cache of one series: its smoothed values plus min/max trees over raw and smoothed.
///
/// sync() consumes only the points appended since the last call, so following a live run costs
/// O(new points) per batch; only a new smoothing weight recomputes the whole series.
class SmoothedTrace {
 public:
  /// Catches up with the points appended to series since the last call (or restarts if it shrank).
  void sync(const MetricSeries& series);
  /// Sets the EMA weight in [0, 1) and recomputes every smoothed value of series.
  void setSmoothing(double weight, const MetricSeries& series);
  /// Drops everything (the next sync starts from the first point).
  void clear();

  /// Number of series points already processed.
  std::size_t size() const { return m_smoothed.size(); }
  /// Smoothed value per processed point.
  const std::vector<double>& smoothed() const { return m_smoothed; }
  /// Min/max tree over the raw values.
  const MinMaxPyramid& rawPyramid() const { return m_rawPyramid; }
  /// Min/max tree over the smoothed values.
  const MinMaxPyramid& smoothedPyramid() const { return m_smoothedPyramid; }
  /// Smallest positive raw or smoothed value seen (for log-scale ranges); +inf if none.
  double minPositive() const { return m_minPositive; }
  /// Increments whenever the processed data changed (new points or a new weight).
  std::size_t version() const { return m_version; }

 private:
  EmaSmoother m_smoother;
  std::vector<double> m_smoothed;
  MinMaxPyramid m_rawPyramid;
  MinMaxPyramid m_smoothedPyramid;
  double m_minPositive = std::numeric_limits<double>::infinity();
  std::size_t m_version = 0;
};

}  // namespace dojo::widgets
