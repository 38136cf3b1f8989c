#include "core/train/run_log_schema.h"

#include <algorithm>

namespace dojo::core {

const char* runLogFileName(RunLog log) {
  switch (log) {
    case RunLog::Metrics:
      return "metrics.csv";
    case RunLog::Train:
      return "train.csv";
    case RunLog::Eval:
      return "eval.csv";
    case RunLog::Events:
      return "events.jsonl";
  }
  return "?";
}

std::string metricKeyOf(RunLog log, std::string_view column) {
  // The fixed metric columns, by the table.
  for (const MetricColumn& entry : kMetricColumns)
    if (entry.log == log && entry.column == column) return std::string(entry.metricKey);
  // Reward terms keep their column name.
  if (log == RunLog::Metrics) return column.starts_with(kRewardColumnPrefix) ? std::string(column) : std::string();
  // Every train.csv column after the fixed ones is a statistic, under train/ unless namespaced.
  if (log == RunLog::Train) {
    for (const std::string_view fixed : {kColumnStep, kColumnUpdate, kColumnBehaviour, kColumnWallTime})
      if (column == fixed) return {};
    if (column.empty()) return {};
    return column.find('/') != std::string_view::npos ? std::string(column) : "train/" + std::string(column);
  }
  return {};
}

std::string behaviourMetricKey(std::string_view key, std::string_view behaviour, bool severalBehaviours) {
  return severalBehaviours ? std::string(key) + "/" + std::string(behaviour) : std::string(key);
}

RunLogSchema::RunLogSchema(const std::vector<BehaviourInfo>& behaviours, std::vector<std::string> statKeys,
                           bool curriculum)
    : m_curriculum(curriculum), m_statKeys(std::move(statKeys)) {
  // The union of every behaviour's reward terms, in first-seen order, and where each behaviour's land.
  for (const BehaviourInfo& info : behaviours) {
    m_definesSuccess = m_definesSuccess || info.definesSuccess;
    std::vector<int>& columns = m_termColumns.emplace_back();
    for (const auto& term : info.rewardTerms) {
      auto it = std::find(m_rewardTerms.begin(), m_rewardTerms.end(), term.key);
      if (it == m_rewardTerms.end()) it = m_rewardTerms.insert(m_rewardTerms.end(), term.key);
      columns.push_back(static_cast<int>(it - m_rewardTerms.begin()));
    }
  }
}

std::vector<std::string> RunLogSchema::columns(RunLog log) const {
  std::vector<std::string> out;
  switch (log) {
    case RunLog::Metrics:
      // step, episode, behaviour, agent, return, length, [success], [curriculum_level], wall_time, reward/<term>...
      out = {std::string(kColumnStep),  std::string(kColumnEpisode), std::string(kColumnBehaviour),
             std::string(kColumnAgent), std::string(kColumnReturn),  std::string(kColumnLength)};
      if (m_definesSuccess) out.emplace_back(kColumnSuccess);
      if (m_curriculum) out.emplace_back(kColumnCurriculumLevel);
      out.emplace_back(kColumnWallTime);
      for (const auto& term : m_rewardTerms) out.push_back(std::string(kRewardColumnPrefix) + term);
      break;
    case RunLog::Train:
      // step, update, behaviour, wall_time, <statistics>...
      out = {std::string(kColumnStep), std::string(kColumnUpdate), std::string(kColumnBehaviour),
             std::string(kColumnWallTime)};
      out.insert(out.end(), m_statKeys.begin(), m_statKeys.end());
      break;
    case RunLog::Eval:
      // step, mean_return, std_return, mean_length, [success_rate]
      out = {std::string(kColumnStep), std::string(kColumnMeanReturn), std::string(kColumnStdReturn),
             std::string(kColumnMeanLength)};
      if (m_definesSuccess) out.emplace_back(kColumnSuccessRate);
      break;
    case RunLog::Events:
      break;
  }
  return out;
}

}  // namespace dojo::core
