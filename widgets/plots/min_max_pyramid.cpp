#include "widgets/plots/min_max_pyramid.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

namespace {

// Folds one candidate index for the min and one for the max into an accumulator.
inline void consider(std::span<const double> values, RangeExtremes& acc, std::size_t minCandidate,
                     std::size_t maxCandidate) {
  if (minCandidate != RangeExtremes::kNone && std::isfinite(values[minCandidate]) &&
      (acc.minIndex == RangeExtremes::kNone || values[minCandidate] < values[acc.minIndex]))
    acc.minIndex = minCandidate;
  if (maxCandidate != RangeExtremes::kNone && std::isfinite(values[maxCandidate]) &&
      (acc.maxIndex == RangeExtremes::kNone || values[maxCandidate] > values[acc.maxIndex]))
    acc.maxIndex = maxCandidate;
}

}  // namespace

void MinMaxPyramid::clear() {
  m_levels.clear();
  m_size = 0;
}

void MinMaxPyramid::rebuild(std::span<const double> values) {
  clear();
  extend(values);
}

void MinMaxPyramid::extend(std::span<const double> values) {
  const std::size_t n = values.size();
  if (n < m_size) {
    rebuild(values);
    return;
  }
  if (n == m_size) return;

  // `changedFrom` is the first entry of the level below whose summary may differ; at level 0
  // the "level below" is the raw array. Each level recomputes only its entries from there on.
  std::size_t changedFrom = m_size;
  for (std::size_t level = 0;; ++level) {
    const std::size_t belowSize = level == 0 ? n : m_levels[level - 1].size();
    // A single entry already summarizes everything: no level above is needed.
    if (level > 0 && belowSize <= 1) {
      m_levels.resize(level);
      break;
    }
    if (level == m_levels.size()) m_levels.emplace_back();
    std::vector<RangeExtremes>& entries = m_levels[level];
    const std::size_t entryCount = (belowSize + kFanout - 1) / kFanout;
    const std::size_t firstEntry = changedFrom / kFanout;
    entries.resize(entryCount);

    // Each entry folds its kFanout children: raw values at level 0, child entries above.
    for (std::size_t e = firstEntry; e < entryCount; ++e) {
      RangeExtremes acc;
      const std::size_t childEnd = std::min((e + 1) * kFanout, belowSize);
      for (std::size_t c = e * kFanout; c < childEnd; ++c) {
        if (level == 0)
          consider(values, acc, c, c);
        else
          consider(values, acc, m_levels[level - 1][c].minIndex, m_levels[level - 1][c].maxIndex);
      }
      entries[e] = acc;
    }
    changedFrom = firstEntry;
  }
  m_size = n;
}

RangeExtremes MinMaxPyramid::query(std::span<const double> values, std::size_t begin, std::size_t end) const {
  RangeExtremes acc;
  end = std::min(end, m_size);
  if (begin >= end) return acc;

  // Short ranges: scanning is cheaper than walking the tree.
  if (end - begin < 2 * kFanout || m_levels.empty()) {
    for (std::size_t i = begin; i < end; ++i) consider(values, acc, i, i);
    return acc;
  }

  // Raw level: scan the unaligned head and tail, leaving whole level-0 blocks in between.
  std::size_t lo = begin;
  std::size_t hi = end;
  while (lo < hi && lo % kFanout != 0) consider(values, acc, lo, lo), ++lo;
  while (hi > lo && hi % kFanout != 0) --hi, consider(values, acc, hi, hi);
  lo /= kFanout;
  hi /= kFanout;

  // Tree levels: fold unaligned entries at each end, then climb; scan what is left at the top.
  for (std::size_t level = 0; level < m_levels.size() && lo < hi; ++level) {
    const std::vector<RangeExtremes>& entries = m_levels[level];
    const bool top = level + 1 == m_levels.size() || hi - lo < 2 * kFanout;
    if (top) {
      for (std::size_t e = lo; e < hi; ++e) consider(values, acc, entries[e].minIndex, entries[e].maxIndex);
      break;
    }
    while (lo < hi && lo % kFanout != 0) consider(values, acc, entries[lo].minIndex, entries[lo].maxIndex), ++lo;
    while (hi > lo && hi % kFanout != 0) --hi, consider(values, acc, entries[hi].minIndex, entries[hi].maxIndex);
    lo /= kFanout;
    hi /= kFanout;
  }
  return acc;
}

}  // namespace dojo::widgets
