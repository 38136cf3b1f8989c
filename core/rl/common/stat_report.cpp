#include "core/rl/common/stat_report.h"

#include <algorithm>
#include <utility>

namespace dojo::rl {

int StatReport::declare(std::string key, StatReduction reduction) {
  m_entries.push_back({.key = std::move(key), .reduction = reduction});
  return static_cast<int>(m_entries.size()) - 1;
}

void StatReport::addAll(const std::vector<double>& values) {
  for (std::size_t k = 0; k < m_entries.size() && k < values.size(); ++k) add(static_cast<int>(k), values[k]);
}

void StatReport::addSums(const std::vector<double>& sums, long long samples) {
  for (std::size_t k = 0; k < m_entries.size() && k < sums.size(); ++k) {
    m_entries[k].sum += sums[k];
    m_entries[k].count += samples;
  }
}

std::vector<std::string> StatReport::keys() const {
  std::vector<std::string> keys;
  keys.reserve(m_entries.size());
  for (const Entry& entry : m_entries) keys.push_back(entry.key);
  return keys;
}

UpdateStats StatReport::label(const std::vector<double>& values) const {
  UpdateStats stats;
  stats.reserve(m_entries.size());
  for (std::size_t k = 0; k < m_entries.size(); ++k)
    stats.emplace_back(m_entries[k].key, k < values.size() ? values[k] : 0.0);
  return stats;
}

UpdateStats StatReport::take() {
  // Reduce each statistic over the interval's samples, then start over.
  UpdateStats stats;
  stats.reserve(m_entries.size());
  for (const Entry& entry : m_entries) {
    const double count = static_cast<double>(std::max<long long>(1, entry.count));
    double value = entry.last;
    switch (entry.reduction) {
      case StatReduction::Mean:
        value = entry.sum / count;
        break;
      case StatReduction::MeanOrLast:
        value = entry.count > 0 ? entry.sum / count : entry.last;
        break;
      case StatReduction::Sum:
        value = entry.sum;
        break;
      case StatReduction::Last:
        break;
    }
    stats.emplace_back(entry.key, value);
  }
  reset();
  return stats;
}

void StatReport::reset() {
  for (Entry& entry : m_entries) {
    entry.sum = 0.0;
    entry.count = 0;
  }
  m_ticks = 0;
}

void StatReport::save(core::BinaryWriter& out) const {
  out.write<std::int64_t>(m_ticks);
  out.write<std::uint64_t>(m_entries.size());
  for (const Entry& entry : m_entries) {
    out.writeString(entry.key);
    out.write<double>(entry.sum);
    out.write<std::int64_t>(entry.count);
    out.write<double>(entry.last);
  }
}

void StatReport::load(core::BinaryReader& in) {
  // Parse into a copy so a mismatch leaves the report as it was.
  const auto ticks = in.read<std::int64_t>();
  if (ticks < 0) in.corrupt("statistics interval length");
  if (in.read<std::uint64_t>() != m_entries.size()) in.corrupt("statistics count differs from this learner's");
  std::vector<Entry> entries = m_entries;
  for (Entry& entry : entries) {
    if (in.readString() != entry.key) in.corrupt("statistic " + entry.key + " missing");
    entry.sum = in.read<double>();
    entry.count = in.read<std::int64_t>();
    entry.last = in.read<double>();
    if (entry.count < 0) in.corrupt("statistic " + entry.key + " sample count");
  }
  m_entries = std::move(entries);
  m_ticks = ticks;
}

}  // namespace dojo::rl
