#include "core/rl/common/sum_tree.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dojo::rl {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

SumTree::SumTree(int capacity) : m_capacity(capacity) {
  if (capacity < 1) throw std::invalid_argument("SumTree capacity must be positive");
  // Leaves sit at [base, 2·base) with base the smallest power of two ≥ capacity.
  m_leafBase = 1;
  while (m_leafBase < capacity) m_leafBase *= 2;
  m_sum.assign(2 * static_cast<std::size_t>(m_leafBase), 0.0);
  m_min.assign(2 * static_cast<std::size_t>(m_leafBase), kInfinity);
}

void SumTree::set(int index, double value) {
  // Write the leaf (an empty leaf counts as +∞ for the minimum), then recompute its ancestors.
  int node = m_leafBase + index;
  m_sum[node] = value;
  m_min[node] = value > 0.0 ? value : kInfinity;
  for (node /= 2; node >= 1; node /= 2) {
    m_sum[node] = m_sum[2 * node] + m_sum[2 * node + 1];
    m_min[node] = std::min(m_min[2 * node], m_min[2 * node + 1]);
  }
}

int SumTree::find(double mass) const {
  // Descend from the root: go left while the mass fits in the left subtree, otherwise subtract
  // the left sum and go right. Never step into an empty subtree, so rounding at the right edge
  // still lands on a positive leaf.
  int node = 1;
  while (node < m_leafBase) {
    const int left = 2 * node;
    const bool goRight = (mass >= m_sum[left] && m_sum[left + 1] > 0.0) || m_sum[left] <= 0.0;
    if (goRight) {
      mass -= m_sum[left];
      node = left + 1;
    } else {
      node = left;
    }
  }
  return node - m_leafBase;
}

void SumTree::save(core::BinaryWriter& out) const {
  out.write<std::int64_t>(m_capacity);
  for (int i = 0; i < m_capacity; ++i) out.write<double>(get(i));
}

void SumTree::load(core::BinaryReader& in) {
  const auto capacity = in.read<std::int64_t>();
  if (capacity != m_capacity) in.corrupt("sum tree capacity " + std::to_string(capacity));
  for (int i = 0; i < m_capacity; ++i) {
    const double value = in.read<double>();
    if (!(value >= 0.0) || !std::isfinite(value)) in.corrupt("sum tree priority");
    m_sum[m_leafBase + i] = value;
    m_min[m_leafBase + i] = value > 0.0 ? value : kInfinity;
  }
  rebuild();
}

void SumTree::rebuild() {
  // Bottom-up recomputation of every inner node.
  for (int node = m_leafBase - 1; node >= 1; --node) {
    m_sum[node] = m_sum[2 * node] + m_sum[2 * node + 1];
    m_min[node] = std::min(m_min[2 * node], m_min[2 * node + 1]);
  }
}

}  // namespace dojo::rl
