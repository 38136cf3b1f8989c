#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "widgets/plots/min_max_pyramid.h"

namespace dojo::widgets {

/// A polyline ready to hand to the plot: x sorted ascending, one y per x (NaN = gap).
struct Polyline {
  std::vector<double> x;  ///< Point keys in plot units, ascending.
  std::vector<double> y;  ///< Point values; NaN breaks the line.
  /// Removes all points, keeping capacity.
  void clear() { x.clear(), y.clear(); }
};

/// Reduces the points of a series inside [xLo, xHi] to at most ~2 per pixel column.
///
/// The x range is cut into `columns` equal buckets; each bucket contributes its smallest and its
/// largest value (in index order, at their own x), so spikes survive at any zoom level. When the
/// range holds no more than 2·columns points they are all kept. The nearest point outside each
/// end is added so the line runs to the plot edges. `pyramid` must cover `y`; `x` must be sorted.
/// Cost: O(columns · log n). The result replaces the contents of `out`.
void decimateEnvelope(std::span<const double> x, std::span<const double> y, const MinMaxPyramid& pyramid, double xLo,
                      double xHi, int columns, Polyline& out);

}  // namespace dojo::widgets
