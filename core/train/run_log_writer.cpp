#include "core/train/run_log_writer.h"

#include <cstdio>
#include <stdexcept>

#include "core/train/csv_text.h"
#include "core/train/json_text.h"

namespace dojo::core {
namespace {

// Wall time as written: seconds with 3 decimals.
std::string seconds3(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", seconds);
  return buffer;
}

// "a, b, c" for an error message.
std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& key : keys) out += (out.empty() ? "" : ", ") + key;
  return out.empty() ? "none" : out;
}

}  // namespace

RunLogWriter::RunLogWriter(RunLogSchema schema, std::string algorithmId)
    : m_schema(std::move(schema)), m_algorithmId(std::move(algorithmId)) {}

std::array<std::string, kRunLogCount> RunLogWriter::headers() const {
  std::array<std::string, kRunLogCount> out;
  for (int i = 0; i < kRunLogCount; ++i) out[static_cast<std::size_t>(i)] = csvLine(m_schema.columns(RunLog(i)));
  return out;
}

std::string RunLogWriter::episodeRow(const EpisodeRecord& record) const {
  // The fixed columns.
  const EpisodeSummary& summary = record.summary;
  std::string row = std::to_string(record.step) + "," + std::to_string(record.episode) + "," +
                    csvField(record.behaviourName) + "," + std::to_string(summary.agent) + "," +
                    formatNumber(summary.episodeReturn) + "," + std::to_string(summary.length);
  if (m_schema.definesSuccess()) row += summary.success ? ",1" : ",0";
  if (m_schema.hasCurriculum()) row += "," + formatNumber(record.curriculumLevel.value_or(0.0));
  row += "," + seconds3(record.wallTime);

  // The behaviour's term sums in their columns; the other terms' columns stay empty.
  std::vector<std::string> terms(m_schema.rewardTerms().size());
  const std::vector<int>& columns = m_schema.termColumns(record.behaviour);
  for (std::size_t k = 0; k < columns.size() && static_cast<Eigen::Index>(k) < summary.termSums.size(); ++k)
    terms[static_cast<std::size_t>(columns[k])] = formatNumber(summary.termSums[static_cast<Eigen::Index>(k)]);
  for (const auto& term : terms) row += "," + term;
  return row;
}

std::string RunLogWriter::updateRow(const UpdateRecord& record) const {
  // The statistics must be the declared columns, in order: anything else would shift the row.
  const std::vector<std::string>& declared = m_schema.statKeys();
  bool same = record.stats.size() == declared.size();
  for (std::size_t i = 0; same && i < declared.size(); ++i) same = record.stats[i].first == declared[i];
  if (!same) {
    std::vector<std::string> reported;
    for (const auto& [key, value] : record.stats) reported.push_back(key);
    throw std::logic_error("train.csv: the " + m_algorithmId + " learner of behaviour '" + record.behaviourName +
                           "' reported the statistics (" + joined(reported) + ") at update " +
                           std::to_string(record.update) + " but declared the columns (" + joined(declared) +
                           ") in updateStatKeys(); update() must report exactly those keys, in that order");
  }

  // step, update, behaviour, wall_time, then the values.
  std::string row = std::to_string(record.step) + "," + std::to_string(record.update) + "," +
                    csvField(record.behaviourName) + "," + seconds3(record.wallTime);
  for (const auto& [key, value] : record.stats) row += "," + formatNumber(value);
  return row;
}

std::string RunLogWriter::evalRow(const EvalResult& result) const {
  std::string row = std::to_string(result.step) + "," + formatNumber(result.meanReturn) + "," +
                    formatNumber(result.stdReturn) + "," + formatNumber(result.meanLength);
  if (m_schema.definesSuccess()) row += "," + formatNumber(result.successRate);
  return row;
}

}  // namespace dojo::core
