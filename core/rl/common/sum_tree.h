#pragma once
// A binary tree over non-negative leaf values that answers total, minimum and prefix-sum search in
// O(log n): the index structure behind proportional prioritized replay.

#include <vector>

#include "core/base/binary_io.h"

namespace dojo::rl {

/// Fixed-capacity sum tree (with a parallel min tree) over leaves 0..capacity−1, all 0 at first.
/// Sums are kept in double and recomputed from the children on every write, so they never drift.
class SumTree {
 public:
  /// Creates a tree for `capacity` ≥ 1 leaves.
  explicit SumTree(int capacity);

  /// Number of leaves.
  int capacity() const { return m_capacity; }
  /// Sets leaf `index` (0 ≤ index < capacity) to `value` ≥ 0.
  void set(int index, double value);
  /// The value of leaf `index`.
  double get(int index) const { return m_sum[m_leafBase + index]; }
  /// Σ of all leaves.
  double total() const { return m_sum[1]; }
  /// Smallest value among the leaves set to a positive value (+∞ when none is).
  double minPositive() const { return m_min[1]; }
  /// The leaf i such that Σ_{j<i} leaf_j ≤ mass < Σ_{j≤i} leaf_j, for 0 ≤ mass < total();
  /// a mass at or beyond the total (rounding) returns the last positive leaf. Needs total() > 0.
  int find(double mass) const;

  /// Writes the leaf values.
  void save(core::BinaryWriter& out) const;
  /// Reads leaf values written by save() for a tree of the same capacity and rebuilds the sums.
  void load(core::BinaryReader& in);

 private:
  void rebuild();

  int m_capacity;
  int m_leafBase;             // index of leaf 0 in the arrays (a power of two)
  std::vector<double> m_sum;  // node i has children 2i and 2i+1; the root is node 1
  std::vector<double> m_min;  // same layout; empty leaves hold +∞
};

}  // namespace dojo::rl
