#pragma once
// RunLogWriter: the text of every header and row of a run's metrics.csv, train.csv and eval.csv.

#include <array>
#include <string>
#include <string_view>

#include "core/train/run_log_schema.h"
#include "core/train/session_callback.h"

namespace dojo::core {

/// Formats the lines of one run's CSV logs from its schema (the caller appends them): text fields
/// are quoted when they hold a comma or a quote, numbers have the fewest digits that read back
/// exactly, wall_time has 3 decimals, and a column a row lacks (a reward term its behaviour does
/// not have) stays empty. Same records give the same bytes, so resumed runs match.
class RunLogWriter {
 public:
  /// A writer for the logs of `schema`; `algorithmId` names the learner in internal errors.
  RunLogWriter(RunLogSchema schema, std::string algorithmId);

  /// The schema the lines follow.
  const RunLogSchema& schema() const { return m_schema; }
  /// The header line of each log, indexed by RunLog ("" for events.jsonl, which has none).
  std::array<std::string, kRunLogCount> headers() const;
  /// One metrics.csv row: step, episode, behaviour, agent, return, length, [success], wall_time, terms.
  std::string episodeRow(const EpisodeRecord& record) const;
  /// One train.csv row: step, update, behaviour, wall_time, then the statistics. Throws
  /// std::logic_error (an internal error, not bad input) when the statistics' keys are not the
  /// declared columns in their order, instead of writing a misaligned row.
  std::string updateRow(const UpdateRecord& record) const;
  /// One eval.csv row: step, mean_return, std_return, mean_length, [success_rate].
  std::string evalRow(const EvalResult& result) const;

 private:
  RunLogSchema m_schema;
  std::string m_algorithmId;
};

}  // namespace dojo::core
