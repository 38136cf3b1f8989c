#include "core/train/run_log_reader.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "core/base/folder_path.h"
#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// A field that must hold a number (an axis: step, episode, wall_time).
double requiredNumber(const CsvTable& table, std::size_t row, int column) {
  if (const auto value = table.number(row, column)) return *value;
  throw InputError(
      {table.path().string(), table.line(row), column + 1, table.header()[static_cast<std::size_t>(column)]},
      "expected a number, the field is empty");
}

// Adds the behaviour names of a log's rows to `names` (a log without the column adds none).
void collectBehaviours(const CsvTable& table, std::set<std::string>& names) {
  const int c = table.column(kColumnBehaviour);
  if (c < 0) return;
  for (std::size_t r = 0; r < table.rowCount(); ++r) names.insert(table.field(r, c));
}

// Every metric column of a table: {column, metric key}.
std::vector<std::pair<int, std::string>> metricColumns(const CsvTable& table, RunLog log) {
  std::vector<std::pair<int, std::string>> out;
  for (std::size_t c = 0; c < table.header().size(); ++c)
    if (std::string key = metricKeyOf(log, table.header()[c]); !key.empty())
      out.emplace_back(static_cast<int>(c), std::move(key));
  return out;
}

}  // namespace

CsvTable readRunLog(const std::filesystem::path& runDir, RunLog log) {
  return CsvTable::read(folderPath(runDir) / runLogFileName(log));
}

std::vector<RunMetricSeries> readRunMetricSeries(const std::filesystem::path& runDir) {
  std::map<std::string, std::vector<RunMetricPoint>> points;
  const CsvTable metrics = readRunLog(runDir, RunLog::Metrics);
  const CsvTable train = readRunLog(runDir, RunLog::Train);
  const CsvTable eval = readRunLog(runDir, RunLog::Eval);

  // Keys get the behaviour suffix when the logs name several behaviours.
  std::set<std::string> behaviours;
  collectBehaviours(metrics, behaviours);
  collectBehaviours(train, behaviours);
  const bool several = behaviours.size() > 1;

  // metrics.csv: per episode, every metric column of the row's behaviour (empty: a term it lacks).
  std::vector<std::pair<double, double>> episodeAt;  // (step, wall time) of each episode end
  if (!metrics.header().empty()) {
    const int step = metrics.requireColumn(kColumnStep), episode = metrics.requireColumn(kColumnEpisode);
    const int behaviour = metrics.requireColumn(kColumnBehaviour), wall = metrics.requireColumn(kColumnWallTime);
    metrics.requireColumn(kColumnReturn);
    metrics.requireColumn(kColumnLength);
    const auto columns = metricColumns(metrics, RunLog::Metrics);
    for (std::size_t r = 0; r < metrics.rowCount(); ++r) {
      RunMetricPoint point{requiredNumber(metrics, r, step), requiredNumber(metrics, r, episode),
                           requiredNumber(metrics, r, wall), 0.0};
      episodeAt.emplace_back(point.step, point.wallTime);
      for (const auto& [c, key] : columns) {
        const auto value = metrics.number(r, c);
        if (!value) continue;
        point.value = *value;
        points[behaviourMetricKey(key, metrics.field(r, behaviour), several)].push_back(point);
      }
    }
  }
  // Episodes finished and the wall time of the last of them, at a step.
  std::sort(episodeAt.begin(), episodeAt.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  auto episodesBy = [&](double s) {
    const auto it =
        std::upper_bound(episodeAt.begin(), episodeAt.end(), s, [](double v, const auto& e) { return v < e.first; });
    return std::pair(static_cast<double>(it - episodeAt.begin()),
                     it == episodeAt.begin() ? 0.0 : std::prev(it)->second);
  };

  // train.csv: per update, every statistic column.
  if (!train.header().empty()) {
    const int step = train.requireColumn(kColumnStep), behaviour = train.requireColumn(kColumnBehaviour);
    const int wall = train.requireColumn(kColumnWallTime);
    const auto columns = metricColumns(train, RunLog::Train);
    for (std::size_t r = 0; r < train.rowCount(); ++r) {
      RunMetricPoint point{requiredNumber(train, r, step), 0.0, requiredNumber(train, r, wall), 0.0};
      point.episode = episodesBy(point.step).first;
      for (const auto& [c, key] : columns) {
        const auto value = train.number(r, c);
        if (!value) continue;
        point.value = *value;
        points[behaviourMetricKey(key, train.field(r, behaviour), several)].push_back(point);
      }
    }
  }

  // eval.csv: per evaluation (over all behaviours, so without a suffix).
  if (!eval.header().empty()) {
    const int step = eval.requireColumn(kColumnStep);
    eval.requireColumn(kColumnMeanReturn);
    const auto columns = metricColumns(eval, RunLog::Eval);
    for (std::size_t r = 0; r < eval.rowCount(); ++r) {
      RunMetricPoint point{requiredNumber(eval, r, step), 0.0, 0.0, 0.0};
      std::tie(point.episode, point.wallTime) = episodesBy(point.step);
      for (const auto& [c, key] : columns) {
        const auto value = eval.number(r, c);
        if (!value) continue;
        point.value = *value;
        points[key].push_back(point);
      }
    }
  }

  // Points in step order per key (a resumed run's rows already are).
  std::vector<RunMetricSeries> out;
  for (auto& [key, series] : points) {
    std::stable_sort(series.begin(), series.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
    out.push_back({key, std::move(series)});
  }
  return out;
}

}  // namespace dojo::core
