#pragma once
// The math behind the steps-to-goal plot: a trailing running median over goal reaches, resampling
// onto a common step grid and reduction over seeds. Plain C++, no Qt, so it is tested directly.

#include <span>
#include <vector>

namespace dojo::widgets {

/// Median of `values` (NaN for an empty span); the mean of the two middle values for an even count.
double medianOf(std::span<const double> values);

/// The trailing running median: entry i is the median of values[max(0, i − window + 1) .. i], so the
/// first window − 1 entries use the points so far. `window` ≥ 1 (smaller values count as 1).
std::vector<double> runningMedian(std::span<const double> values, int window);

/// `points` evenly spaced x values from maxX / points to maxX (empty for points < 1 or maxX ≤ 0).
std::vector<double> evenGrid(double maxX, int points);

/// Samples a step function at `grid`: the y of the last point with x ≤ grid value, NaN before the
/// first point. `xs` is sorted ascending and as long as `ys`.
std::vector<double> sampleStepFunction(std::span<const double> xs, std::span<const double> ys,
                                       std::span<const double> grid);

/// How curves of several seeds are combined at each grid point.
enum class SeedReduction { Median, Mean };

/// Several seeds' curves on one grid, reduced point by point.
struct ReducedCurve {
  std::vector<double> centre;  ///< Median or mean over the seeds that have a value (NaN when none has).
  std::vector<double> lo;      ///< Smallest seed value at the point.
  std::vector<double> hi;      ///< Largest seed value at the point.
  std::vector<int> n;          ///< Seeds with a value at the point.
};

/// Reduces equally long curves point by point, skipping NaN entries.
ReducedCurve reduceOverSeeds(const std::vector<std::vector<double>>& curves, SeedReduction reduction);

}  // namespace dojo::widgets
