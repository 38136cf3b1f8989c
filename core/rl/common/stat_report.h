#pragma once
// StatReport: a learner's train.csv statistics, declared once with how each is reduced over a
// report interval (log_interval steps or update phases), so updateStatKeys(), the interval sums
// and their checkpointed state all come from one place.

#include <string>
#include <vector>

#include "core/base/binary_io.h"
#include "core/rl/common/algorithm.h"

namespace dojo::rl {

/// How a statistic's reported value is formed from the samples of one interval.
enum class StatReduction {
  Mean,        ///< the samples' sum (from 0, in recording order) divided by their count, 0 without samples
  MeanOrLast,  ///< the mean, or the last sample of an earlier interval when this one had none
  Sum,         ///< the samples' sum
  Last         ///< the last sample recorded (counters, current values such as σ)
};

/// Declared statistics with their interval accumulators. A learner declares its keys in its
/// constructor (the order is the train.csv column order), records samples with add(), counts the
/// interval's steps or phases with tick(), and take() returns the reduced values and starts the
/// next interval.
class StatReport {
 public:
  /// Declares a statistic and returns its index for add().
  int declare(std::string key, StatReduction reduction = StatReduction::Mean);

  /// Records one sample of statistic `stat`.
  void add(int stat, double value) {
    Entry& entry = m_entries[static_cast<std::size_t>(stat)];
    entry.sum += value;
    entry.last = value;
    ++entry.count;
  }
  /// Records one sample of every statistic, `values` in declaration order.
  void addAll(const std::vector<double>& values);
  /// Adds interval sums saved by an older layout: statistic k gets sums[k] as `samples` samples.
  void addSums(const std::vector<double>& sums, long long samples);
  /// Sets statistic `stat`'s interval to `samples` samples summing to `sum` (older layouts).
  void restore(int stat, double sum, long long samples) {
    m_entries[static_cast<std::size_t>(stat)].sum = sum;
    m_entries[static_cast<std::size_t>(stat)].count = samples;
  }
  /// Counts one step (online learners) or update phase (off-policy) of the interval.
  void tick() { ++m_ticks; }
  /// Steps or phases counted since the last take().
  long long ticks() const { return m_ticks; }
  /// Samples of `stat` since the last take().
  long long samples(int stat) const { return m_entries[static_cast<std::size_t>(stat)].count; }

  /// The number of declared statistics.
  std::size_t size() const { return m_entries.size(); }
  /// The declared keys in order (the learner's updateStatKeys()).
  std::vector<std::string> keys() const;
  /// The keys paired with `values` (declaration order), unreduced: a single sample reported as is.
  UpdateStats label(const std::vector<double>& values) const;
  /// The interval's reduced values, keyed in declaration order; then starts the next interval.
  UpdateStats take();
  /// Forgets the interval in progress (sums, counts, ticks); Last and MeanOrLast values stay.
  void reset();

  /// Writes the interval in progress: ticks, then per statistic its key, sum, count and last sample.
  void save(core::BinaryWriter& out) const;
  /// Reads save() of a report with the same keys; throws InputError otherwise and changes nothing.
  void load(core::BinaryReader& in);

 private:
  struct Entry {
    std::string key;
    StatReduction reduction = StatReduction::Mean;
    double sum = 0.0;
    long long count = 0;
    double last = 0.0;
  };
  std::vector<Entry> m_entries;
  long long m_ticks = 0;
};

}  // namespace dojo::rl
