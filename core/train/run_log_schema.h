#pragma once
// The one description of a run folder's CSV logs: file names, the fixed columns of metrics.csv,
// train.csv and eval.csv, how reward terms and learner statistics become columns, and how each
// column becomes a metric key in the studio's plots. The writer (RunLogWriter), every reader
// (run_log_reader.h) and the live plots (the studio's SessionBridge) take their names from here.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/env/agent_batch_env.h"

namespace dojo::core {

/// The append-only logs of a run, in the order their line counts are stored in checkpoints.
enum class RunLog { Metrics = 0, Train = 1, Eval = 2, Events = 3 };
/// Number of RunLog values.
inline constexpr int kRunLogCount = 4;

/// The file name of a log inside the run folder: metrics.csv, train.csv, eval.csv or events.jsonl.
const char* runLogFileName(RunLog log);

/// Column names shared by the logs (the fixed columns; see core/train/README.md for their meaning).
inline constexpr std::string_view kColumnStep = "step";
inline constexpr std::string_view kColumnEpisode = "episode";
inline constexpr std::string_view kColumnBehaviour = "behaviour";
inline constexpr std::string_view kColumnAgent = "agent";
inline constexpr std::string_view kColumnReturn = "return";
inline constexpr std::string_view kColumnLength = "length";
inline constexpr std::string_view kColumnSuccess = "success";
inline constexpr std::string_view kColumnCurriculumLevel = "curriculum_level";
inline constexpr std::string_view kColumnWallTime = "wall_time";
inline constexpr std::string_view kColumnUpdate = "update";
inline constexpr std::string_view kColumnMeanReturn = "mean_return";
inline constexpr std::string_view kColumnStdReturn = "std_return";
inline constexpr std::string_view kColumnMeanLength = "mean_length";
inline constexpr std::string_view kColumnSuccessRate = "success_rate";
/// metrics.csv names the column of reward term `k` "reward/k".
inline constexpr std::string_view kRewardColumnPrefix = "reward/";

/// One fixed column that the plots show, and the metric key it is shown under.
struct MetricColumn {
  /// The log holding the column.
  RunLog log;
  /// The column name in that log's header.
  std::string_view column;
  /// The metric key of its values (live and read back from the files).
  std::string_view metricKey;
};

/// The fixed columns that are metrics. Reward-term and statistic columns follow the rules of
/// metricKeyOf(); every other fixed column (step, episode, agent, wall_time, ...) is an axis or a label.
inline constexpr std::array<MetricColumn, 5> kMetricColumns = {{
    {RunLog::Metrics, kColumnReturn, "rollout/ep_return"},
    {RunLog::Metrics, kColumnLength, "rollout/ep_length"},
    {RunLog::Metrics, kColumnCurriculumLevel, "curriculum/level"},
    {RunLog::Eval, kColumnMeanReturn, "eval/mean_return"},
    {RunLog::Eval, kColumnSuccessRate, "eval/success_rate"},
}};

/// The metric key a column's values are plotted under, or "" when the column is no metric:
/// the kMetricColumns entries; metrics.csv's reward/<term> columns under their own name; every
/// train.csv column after the fixed ones under its own name when namespaced ("train/loss"), else
/// under "train/<name>".
std::string metricKeyOf(RunLog log, std::string_view column);

/// The key of one behaviour's metric: "<key>/<behaviour>" in a run with several behaviours, else `key`.
std::string behaviourMetricKey(std::string_view key, std::string_view behaviour, bool severalBehaviours);

/// The columns of one run's CSV logs, fixed when the run starts: metrics.csv gets a success column
/// when any behaviour defines success, a curriculum_level column when the run has a curriculum, and
/// one reward/<term> column per term of the union of the behaviours' terms (first-seen order);
/// train.csv one column per statistic the learners declare.
class RunLogSchema {
 public:
  /// The schema of a run whose env has `behaviours` and whose learners declare `statKeys`
  /// (their updateStatKeys(), the same for every behaviour of a run); `curriculum` when the run
  /// trains on a curriculum (trainer.curriculum.enabled).
  RunLogSchema(const std::vector<BehaviourInfo>& behaviours, std::vector<std::string> statKeys,
               bool curriculum = false);

  /// Whether metrics.csv has `success` and eval.csv `success_rate`.
  bool definesSuccess() const { return m_definesSuccess; }
  /// Whether metrics.csv has `curriculum_level`.
  bool hasCurriculum() const { return m_curriculum; }
  /// The reward terms with a metrics.csv column, in column order.
  const std::vector<std::string>& rewardTerms() const { return m_rewardTerms; }
  /// For behaviour `b`: the index in rewardTerms() of each of its terms, in its own term order.
  const std::vector<int>& termColumns(int b) const { return m_termColumns.at(static_cast<std::size_t>(b)); }
  /// The train.csv statistic columns (after step, update, behaviour, wall_time).
  const std::vector<std::string>& statKeys() const { return m_statKeys; }
  /// The header of a log, column by column (empty for events.jsonl, which has none).
  std::vector<std::string> columns(RunLog log) const;

 private:
  bool m_definesSuccess = false;
  bool m_curriculum = false;
  std::vector<std::string> m_rewardTerms;
  std::vector<std::vector<int>> m_termColumns;
  std::vector<std::string> m_statKeys;
};

}  // namespace dojo::core
