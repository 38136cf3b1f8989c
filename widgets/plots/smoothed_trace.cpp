#include "widgets/plots/smoothed_trace.h"

#include <algorithm>
#include <limits>

namespace dojo::widgets {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Lowers `current` to v when v is a smaller positive number.
inline void trackMinPositive(double v, double& current) {
  if (v > 0.0 && v < current) current = v;
}
}  // namespace

void SmoothedTrace::clear() {
  m_smoother.reset(m_smoother.weight());
  m_smoothed.clear();
  m_rawPyramid.clear();
  m_smoothedPyramid.clear();
  m_minPositive = kInf;
  ++m_version;
}

void SmoothedTrace::setSmoothing(double weight, const MetricSeries& series) {
  m_smoother.reset(weight);
  m_smoothed.clear();
  m_smoothedPyramid.clear();
  m_minPositive = kInf;
  // The raw tree does not depend on the weight; rebuild it only if it is out of step.
  if (m_rawPyramid.size() > series.size()) m_rawPyramid.clear();
  sync(series);
}

void SmoothedTrace::sync(const MetricSeries& series) {
  const std::vector<double>& values = series.values();
  if (values.size() < m_smoothed.size()) clear();
  if (m_smoothed.empty()) m_minPositive = kInf;
  if (values.size() == m_smoothed.size()) return;

  // Continue the EMA over the new tail only.
  if (m_smoothed.capacity() < values.size()) m_smoothed.reserve(std::max(values.capacity(), values.size()));
  for (std::size_t i = m_smoothed.size(); i < values.size(); ++i) {
    const double s = m_smoother.push(values[i]);
    m_smoothed.push_back(s);
    trackMinPositive(values[i], m_minPositive);
    trackMinPositive(s, m_minPositive);
  }

  // Extend both min/max trees over the new tail.
  m_rawPyramid.extend(values);
  m_smoothedPyramid.extend(m_smoothed);
  ++m_version;
}

}  // namespace dojo::widgets
