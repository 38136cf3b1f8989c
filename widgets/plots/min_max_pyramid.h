#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace dojo::widgets {

/// Indices of the smallest and largest finite value in an index range.
struct RangeExtremes {
  /// Marks "no finite value in the range".
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t minIndex = kNone;  ///< Index of the smallest finite value, or kNone.
  std::size_t maxIndex = kNone;  ///< Index of the largest finite value, or kNone.
};

/// A tree of per-block min/max indices over a growing array, answering "where are the min and
/// max of values[begin, end)?" in O(log n) instead of O(end - begin).
///
/// Level 0 summarizes blocks of kFanout values, each higher level kFanout blocks of the level
/// below. The tree never owns the values: every call takes the same array it was built from.
/// Appending touches only the last block of each level, so keeping it up to date costs O(appended).
class MinMaxPyramid {
 public:
  /// Children per tree node (values per level-0 block).
  static constexpr std::size_t kFanout = 16;

  /// Builds the tree from scratch over values.
  void rebuild(std::span<const double> values);
  /// Updates the tree after values grew at the end (values must start with the old contents).
  void extend(std::span<const double> values);
  /// Empties the tree.
  void clear();
  /// Number of values the tree currently covers.
  std::size_t size() const { return m_size; }
  /// Min and max of values[begin, end) (clamped to size()); NaN and ±inf are ignored.
  RangeExtremes query(std::span<const double> values, std::size_t begin, std::size_t end) const;

 private:
  std::vector<std::vector<RangeExtremes>> m_levels;
  std::size_t m_size = 0;
};

}  // namespace dojo::widgets
