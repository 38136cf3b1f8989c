#include "widgets/plots/metric_series.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

std::size_t MetricSeries::append(std::span<const MetricPoint> points) {
  // Grow at most once per batch, geometrically, so a long run costs O(n) copies in total.
  const std::size_t target = m_values.size() + points.size();
  if (target > m_values.capacity()) {
    const std::size_t capacity = std::max(target, 2 * m_values.capacity());
    m_steps.reserve(capacity);
    m_episodes.reserve(capacity);
    m_wallTimes.reserve(capacity);
    m_values.reserve(capacity);
  }

  std::size_t kept = 0;
  for (const MetricPoint& p : points) {
    // Steps define the order of a run: a step going backwards (or NaN) cannot be placed.
    if (!std::isfinite(p.step) || (!m_steps.empty() && p.step < m_steps.back())) {
      ++m_dropped;
      continue;
    }
    // The other two x units are clamped to their running maximum so binary search stays valid.
    const double episode = m_episodes.empty() ? p.episode : std::max(p.episode, m_episodes.back());
    const double wall = m_wallTimes.empty() ? p.wallTime : std::max(p.wallTime, m_wallTimes.back());
    m_steps.push_back(p.step);
    m_episodes.push_back(std::isfinite(episode) ? episode : (m_episodes.empty() ? 0.0 : m_episodes.back()));
    m_wallTimes.push_back(std::isfinite(wall) ? wall : (m_wallTimes.empty() ? 0.0 : m_wallTimes.back()));
    m_values.push_back(p.value);
    ++kept;
  }
  return kept;
}

const std::vector<double>& MetricSeries::x(XAxisMode mode) const {
  switch (mode) {
    case XAxisMode::Episodes:
      return m_episodes;
    case XAxisMode::WallTime:
      return m_wallTimes;
    case XAxisMode::Steps:
      break;
  }
  return m_steps;
}

MetricPoint MetricSeries::point(std::size_t i) const {
  return {m_steps[i], m_episodes[i], m_wallTimes[i], m_values[i]};
}

std::size_t lowerBoundIndex(const std::vector<double>& sortedX, double x) {
  return static_cast<std::size_t>(std::lower_bound(sortedX.begin(), sortedX.end(), x) - sortedX.begin());
}

std::size_t nearestIndex(const std::vector<double>& sortedX, double x) {
  if (sortedX.empty()) return 0;
  // The nearest point is the first one at or after x, or the one just before it.
  const std::size_t after = lowerBoundIndex(sortedX, x);
  if (after == 0) return 0;
  if (after == sortedX.size()) return after - 1;
  return (x - sortedX[after - 1] <= sortedX[after] - x) ? after - 1 : after;
}

}  // namespace dojo::widgets
