#include "widgets/plots/envelope_decimation.h"

#include <algorithm>
#include <limits>

namespace dojo::widgets {

namespace {

// Appends the point at index i.
inline void emit(std::span<const double> x, std::span<const double> y, std::size_t i, Polyline& out) {
  out.x.push_back(x[i]);
  out.y.push_back(y[i]);
}

}  // namespace

void decimateEnvelope(std::span<const double> x, std::span<const double> y, const MinMaxPyramid& pyramid, double xLo,
                      double xHi, int columns, Polyline& out) {
  out.clear();
  const std::size_t n = std::min({x.size(), y.size(), pyramid.size()});
  if (n == 0 || !(xHi >= xLo)) return;
  columns = std::max(columns, 1);

  // The points inside the visible range, [first, last).
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(x.begin(), x.begin() + n, xLo) - x.begin());
  const std::size_t last = static_cast<std::size_t>(std::upper_bound(x.begin(), x.begin() + n, xHi) - x.begin());

  // Few points: draw them all, with one neighbour beyond each edge.
  if (last - first <= 2 * static_cast<std::size_t>(columns)) {
    const std::size_t from = first > 0 ? first - 1 : 0;
    const std::size_t to = std::min(last + 1, n);
    out.x.reserve(to - from);
    out.y.reserve(to - from);
    for (std::size_t i = from; i < to; ++i) emit(x, y, i, out);
    return;
  }

  out.x.reserve(2 * static_cast<std::size_t>(columns) + 2);
  out.y.reserve(2 * static_cast<std::size_t>(columns) + 2);
  if (first > 0) emit(x, y, first - 1, out);

  // One bucket per pixel column: find its index range by binary search, then its extremes.
  const double width = (xHi - xLo) / columns;
  std::size_t bucketBegin = first;
  for (int c = 0; c < columns && bucketBegin < last; ++c) {
    std::size_t bucketEnd = last;
    if (c + 1 < columns) {
      const double edge = xLo + width * (c + 1);
      bucketEnd =
          static_cast<std::size_t>(std::lower_bound(x.begin() + bucketBegin, x.begin() + last, edge) - x.begin());
    }
    if (bucketEnd == bucketBegin) continue;

    const RangeExtremes ext = pyramid.query(y, bucketBegin, bucketEnd);
    if (ext.minIndex == RangeExtremes::kNone) {
      // Only NaN/inf here: a NaN point makes the plot draw a gap.
      out.x.push_back(x[bucketBegin]);
      out.y.push_back(std::numeric_limits<double>::quiet_NaN());
    } else if (ext.minIndex == ext.maxIndex) {
      emit(x, y, ext.minIndex, out);
    } else {
      // Keep the order in which the series visited its extremes so the shape stays right.
      emit(x, y, std::min(ext.minIndex, ext.maxIndex), out);
      emit(x, y, std::max(ext.minIndex, ext.maxIndex), out);
    }
    bucketBegin = bucketEnd;
  }

  if (last < n) emit(x, y, last, out);
}

}  // namespace dojo::widgets
