#include "widgets/study/running_median.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dojo::widgets {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Median of a scratch buffer, reordering it.
double medianInPlace(std::vector<double>& buffer) {
  if (buffer.empty()) return kNaN;
  const std::size_t mid = buffer.size() / 2;
  std::nth_element(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(mid), buffer.end());
  const double upper = buffer[mid];
  if (buffer.size() % 2 == 1) return upper;
  const double lower = *std::max_element(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}
}  // namespace

double medianOf(std::span<const double> values) {
  std::vector<double> buffer(values.begin(), values.end());
  return medianInPlace(buffer);
}

std::vector<double> runningMedian(std::span<const double> values, int window) {
  // Each entry: the median of the trailing window, copied into one reused buffer (n · window work,
  // a few thousand reaches × 100 at most).
  const std::size_t w = static_cast<std::size_t>(std::max(window, 1));
  std::vector<double> out(values.size());
  std::vector<double> buffer;
  buffer.reserve(w);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t first = i + 1 >= w ? i + 1 - w : 0;
    buffer.assign(values.begin() + static_cast<std::ptrdiff_t>(first),
                  values.begin() + static_cast<std::ptrdiff_t>(i + 1));
    out[i] = medianInPlace(buffer);
  }
  return out;
}

std::vector<double> evenGrid(double maxX, int points) {
  std::vector<double> grid;
  if (points < 1 || !(maxX > 0.0)) return grid;
  grid.reserve(static_cast<std::size_t>(points));
  for (int i = 1; i <= points; ++i) grid.push_back(maxX * i / points);
  return grid;
}

std::vector<double> sampleStepFunction(std::span<const double> xs, std::span<const double> ys,
                                       std::span<const double> grid) {
  // One pass: the grid and the points are both ascending.
  std::vector<double> out(grid.size(), kNaN);
  const std::size_t count = std::min(xs.size(), ys.size());
  std::size_t next = 0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    while (next < count && xs[next] <= grid[g]) ++next;
    if (next > 0) out[g] = ys[next - 1];
  }
  return out;
}

ReducedCurve reduceOverSeeds(const std::vector<std::vector<double>>& curves, SeedReduction reduction) {
  // The grid length is the shortest curve's, so every curve has an entry at each point.
  std::size_t length = curves.empty() ? 0 : curves.front().size();
  for (const auto& curve : curves) length = std::min(length, curve.size());
  ReducedCurve out;
  out.centre.assign(length, kNaN);
  out.lo.assign(length, kNaN);
  out.hi.assign(length, kNaN);
  out.n.assign(length, 0);
  std::vector<double> column;
  column.reserve(curves.size());
  for (std::size_t i = 0; i < length; ++i) {
    // The finite seed values at this point.
    column.clear();
    for (const auto& curve : curves)
      if (std::isfinite(curve[i])) column.push_back(curve[i]);
    if (column.empty()) continue;
    out.n[i] = static_cast<int>(column.size());
    out.lo[i] = *std::min_element(column.begin(), column.end());
    out.hi[i] = *std::max_element(column.begin(), column.end());
    if (reduction == SeedReduction::Mean) {
      double sum = 0.0;
      for (double v : column) sum += v;
      out.centre[i] = sum / static_cast<double>(column.size());
    } else {
      out.centre[i] = medianInPlace(column);
    }
  }
  return out;
}

}  // namespace dojo::widgets
