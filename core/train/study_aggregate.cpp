// Study aggregation: per run, each metric from summary.json, metrics.csv or eval.csv (the logs read
// by run_log_reader); per cell, mean ± 2σ (or 2 standard errors) over the finished seeds; per cell,
// a binned mean learning curve.
#include "core/train/study_aggregate.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/params/yaml_load.h"
#include "core/train/csv_text.h"
#include "core/train/json_text.h"
#include "core/train/run_log_reader.h"

namespace dojo::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A finite number from a field, or nothing for empty or non-numeric text.
std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The finite numbers of one run log column, in row order; nothing when the log lacks the column.
std::optional<std::vector<double>> finiteColumn(const std::filesystem::path& runDir, RunLog log,
                                                const std::string& column) {
  auto values = readRunLog(runDir, log).numbers(column);
  if (values) std::erase_if(*values, [](double v) { return !std::isfinite(v); });
  return values;
}

// The goal metrics of the crawler study (t_g, n_s, Δn_s): from metrics.csv rows whose success
// column is > 0, in file order (the episodes' end order).
std::optional<double> goalMetric(const std::filesystem::path& runDir, const StudyMetric& metric) {
  constexpr std::size_t kWindow = 100;
  const CsvTable table = readRunLog(runDir, RunLog::Metrics);
  const int flag = table.column(metric.column);
  const int length = table.column("length");
  const int step = table.column("step");
  const int wall = table.column("wall_time");
  if (flag < 0 || length < 0 || step < 0 || wall < 0) return std::nullopt;
  std::vector<std::size_t> successes;
  for (std::size_t row = 0; row < table.rowCount(); ++row) {
    const auto value = table.number(row, flag);
    if (value && *value > 0.0) successes.push_back(row);
  }
  if (successes.empty()) return std::nullopt;
  if (metric.source == MetricSource::FirstSuccessWall) return table.number(successes.front(), wall);
  if (metric.source == MetricSource::FirstSuccessStep) return table.number(successes.front(), step);
  // Mean length over rows [from, to) of the successes.
  auto meanLength = [&](std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t k = from; k < to; ++k) sum += table.number(successes[k], length).value_or(0.0);
    return sum / static_cast<double>(to - from);
  };
  const std::size_t n = successes.size();
  const double last = meanLength(n > kWindow ? n - kWindow : 0, n);
  if (metric.source == MetricSource::SuccessLengthLast) return last;
  const double first = meanLength(0, std::min(n, kWindow));
  if (!(first > 0.0)) return std::nullopt;
  return (last / first - 1.0) * 100.0;
}

// A summary.json field: the key as written, else a dotted path into nested objects.
std::optional<double> summaryField(const std::filesystem::path& path, const std::string& key) {
  YAML::Node root;
  try {
    root = loadYamlText(readWholeFile(path), path.string());
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!root.IsMap()) return std::nullopt;
  YAML::Node node = root[key];
  if (!node) {
    node = root;
    std::stringstream parts(key);
    for (std::string part; std::getline(parts, part, '.');) {
      if (!node.IsMap() || !node[part]) return std::nullopt;
      node = node[part];
    }
  }
  if (!node.IsScalar()) return std::nullopt;
  return number(node.Scalar());
}

// Numbers for the Markdown table: up to 4 significant digits, whole numbers from 10^4 on.
std::string shortNumber(double value) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  if (std::fabs(value) >= 1e4 && std::fabs(value) < 1e12)
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  else
    std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string csvNumber(double value) { return std::isfinite(value) ? formatNumber(value) : ""; }

}  // namespace

MetricStats meanAndSpread(const std::vector<double>& values, StudySpread spread) {
  MetricStats stats;
  stats.n = static_cast<int>(values.size());
  if (values.empty()) return {kNaN, kNaN, 0};
  double sum = 0.0;
  for (double v : values) sum += v;
  stats.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return stats;
  // Sample standard deviation (n − 1): once, doubled, or doubled and divided by √n (standard error).
  double squares = 0.0;
  for (double v : values) squares += (v - stats.mean) * (v - stats.mean);
  const double sigma = std::sqrt(squares / static_cast<double>(values.size() - 1));
  if (spread == StudySpread::OneSigma)
    stats.spread = sigma;
  else
    stats.spread = 2.0 * sigma / (spread == StudySpread::TwoSem ? std::sqrt(static_cast<double>(values.size())) : 1.0);
  return stats;
}

bool runFinished(const std::filesystem::path& runDir) {
  try {
    const YAML::Node root = loadYamlText(readWholeFile(runDir / "summary.json"), (runDir / "summary.json").string());
    return root.IsMap() && root["status"] && root["status"].IsScalar() && root["status"].Scalar() == "finished";
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<double> readRunMetric(const std::filesystem::path& runDir, const StudyMetric& metric) {
  switch (metric.source) {
    case MetricSource::Summary:
      return summaryField(runDir / "summary.json", metric.column);
    case MetricSource::MetricsFinal:
    case MetricSource::MetricsSum:
    case MetricSource::MetricsMean: {
      const auto values = finiteColumn(runDir, RunLog::Metrics, metric.column);
      if (!values) return std::nullopt;
      double sum = 0.0;
      for (double v : *values) sum += v;
      if (metric.source == MetricSource::MetricsSum) return sum;
      if (values->empty()) return std::nullopt;
      if (metric.source == MetricSource::MetricsFinal) return values->back();
      return sum / static_cast<double>(values->size());
    }
    case MetricSource::MetricsMax: {
      const auto values = finiteColumn(runDir, RunLog::Metrics, metric.column);
      if (!values || values->empty()) return std::nullopt;
      return *std::max_element(values->begin(), values->end());
    }
    case MetricSource::FirstSuccessWall:
    case MetricSource::FirstSuccessStep:
    case MetricSource::SuccessLengthLast:
    case MetricSource::SuccessLengthChange:
      return goalMetric(runDir, metric);
    case MetricSource::EvalLast:
    case MetricSource::EvalBest: {
      const auto values = finiteColumn(runDir, RunLog::Eval, metric.column);
      if (!values || values->empty()) return std::nullopt;
      if (metric.source == MetricSource::EvalLast) return values->back();
      return *std::max_element(values->begin(), values->end());
    }
  }
  return std::nullopt;
}

StudyAggregate aggregateStudy(const StudyPlan& plan, const std::filesystem::path& studyDir) {
  StudyAggregate aggregate;
  for (const auto& axis : plan.file.axes) aggregate.axes.push_back(axis.name);
  aggregate.metrics = plan.file.metrics;
  aggregate.spread = plan.file.spread;

  // Per cell: every metric of every finished run, then mean ± spread.
  for (std::size_t c = 0; c < plan.cells.size(); ++c) {
    CellAggregate row;
    row.cell = plan.cells[c].name;
    row.levels = plan.cells[c].levels;
    std::vector<std::vector<double>> values(plan.file.metrics.size());
    for (const auto& run : plan.runs) {
      if (run.cell != static_cast<int>(c)) continue;
      ++row.plannedRuns;
      const auto dir = studyDir / run.folder;
      if (!runFinished(dir)) continue;
      ++row.finishedRuns;
      for (std::size_t m = 0; m < plan.file.metrics.size(); ++m)
        if (const auto v = readRunMetric(dir, plan.file.metrics[m])) values[m].push_back(*v);
    }
    for (const auto& v : values) row.metrics.push_back(meanAndSpread(v, plan.file.spread));
    aggregate.cells.push_back(std::move(row));
  }
  return aggregate;
}

std::string aggregateCsv(const StudyAggregate& aggregate) {
  std::string out = "cell";
  for (const auto& axis : aggregate.axes) out += "," + csvField(axis);
  out += ",runs";
  for (const auto& metric : aggregate.metrics)
    out += "," + csvField(metric.name + "_mean") + "," + csvField(metric.name + "_pm") + "," +
           csvField(metric.name + "_n");
  out += "\n";
  for (const auto& row : aggregate.cells) {
    out += csvField(row.cell);
    for (const auto& level : row.levels) out += "," + csvField(level);
    out += "," + std::to_string(row.finishedRuns);
    for (const auto& stats : row.metrics)
      out += "," + csvNumber(stats.mean) + "," + csvNumber(stats.spread) + "," + std::to_string(stats.n);
    out += "\n";
  }
  return out;
}

std::string aggregateMarkdown(const StudyAggregate& aggregate, const std::string& title,
                              const std::string& description) {
  // Title, description and a note on what ± means.
  std::string out = "# " + title + "\n\n";
  if (!description.empty()) out += description + "\n\n";
  const char* spreadText = aggregate.spread == StudySpread::TwoSem     ? "2 standard errors"
                           : aggregate.spread == StudySpread::OneSigma ? "1σ (sample standard deviation)"
                                                                       : "2σ (sample standard deviation)";
  out += std::string("Mean ± ") + spreadText +
         " over the finished seeds of each cell; `runs` counts finished runs of those planned, and a value computed "
         "from fewer runs says so as (n=k).\n\n";

  // Header and alignment rows: text columns left, numbers right.
  std::string header = "| cell |", rule = "| --- |";
  for (const auto& axis : aggregate.axes) {
    header += " " + axis + " |";
    rule += " --- |";
  }
  header += " runs |";
  rule += " ---: |";
  for (const auto& metric : aggregate.metrics) {
    header += " " + metric.name + " |";
    rule += " ---: |";
  }
  out += header + "\n" + rule + "\n";

  // One row per cell.
  for (const auto& row : aggregate.cells) {
    std::string line = "| " + row.cell + " |";
    for (const auto& level : row.levels) line += " " + level + " |";
    line += " " + std::to_string(row.finishedRuns) + "/" + std::to_string(row.plannedRuns) + " |";
    for (const auto& stats : row.metrics) {
      std::string cell = stats.n == 0 ? "n/a" : shortNumber(stats.mean) + " ± " + shortNumber(stats.spread);
      if (stats.n > 0 && stats.n != row.finishedRuns) cell += " (n=" + std::to_string(stats.n) + ")";
      line += " " + cell + " |";
    }
    out += line + "\n";
  }
  return out;
}

namespace {

// One run's curve column as (x, value) per episode row in order: x is the env step or the episode
// number (1, 2, ...), the value the row's own or the running mean over the last `window` rows.
std::vector<std::pair<long long, double>> runSeries(const std::filesystem::path& dir, const StudyCurve& curve) {
  std::vector<std::pair<long long, double>> series;
  const CsvTable table = readRunLog(dir, RunLog::Metrics);
  const int stepColumn = table.column(kColumnStep), valueColumn = table.column(curve.column);
  if (stepColumn < 0 || valueColumn < 0) return series;
  std::vector<double> recent;  // the values of the current window, oldest first (a ring)
  double windowSum = 0.0;
  long long episodes = 0;
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto step = table.number(r, stepColumn);
    const auto value = table.number(r, valueColumn);
    if (!step || !value || !std::isfinite(*step) || !std::isfinite(*value)) continue;
    ++episodes;
    double y = *value;
    if (curve.window > 0) {
      const auto slot = static_cast<std::size_t>((episodes - 1) % curve.window);
      if (recent.size() < static_cast<std::size_t>(curve.window)) {
        recent.push_back(y);
      } else {
        windowSum -= recent[slot];
        recent[slot] = y;
      }
      windowSum += y;
      y = windowSum / static_cast<double>(recent.size());
    }
    series.emplace_back(curve.x == CurveAxis::Episodes ? episodes : static_cast<long long>(*step), y);
  }
  return series;
}

}  // namespace

std::vector<CurvePoint> meanCurve(const std::vector<std::filesystem::path>& runDirs, const StudyCurve& curve,
                                  long long totalSteps, StudySpread spread) {
  std::vector<std::vector<std::pair<long long, double>>> runs;
  runs.reserve(runDirs.size());
  for (const auto& dir : runDirs) runs.push_back(runSeries(dir, curve));

  // The x range: trainer.steps, or the most episodes of any run.
  long long total = totalSteps;
  if (curve.x == CurveAxis::Episodes) {
    total = 0;
    for (const auto& run : runs) total = std::max(total, run.empty() ? 0LL : run.back().first);
  }
  total = std::max(1LL, total);
  const int bins = curve.points;
  auto binEnd = [&](int j) { return (total * (j + 1) + bins - 1) / bins; };

  // Per run and bin: without a window, the mean over the episodes ending in the bin, carried forward
  // over empty bins; with one, the running mean at the bin's last episode. On the episode axis a run
  // has no value past its last episode.
  std::vector<std::vector<double>> perRun;
  for (const auto& run : runs) {
    if (run.empty()) continue;
    std::vector<double> values(static_cast<std::size_t>(bins), kNaN);
    std::size_t next = 0;
    double last = kNaN;
    for (int j = 0; j < bins; ++j) {
      double sum = 0.0;
      int count = 0;
      while (next < run.size() && run[next].first <= binEnd(j)) {
        sum += run[next].second;
        last = run[next].second;
        ++count;
        ++next;
      }
      if (curve.x == CurveAxis::Episodes && run.back().first < binEnd(j)) break;
      if (curve.window == 0 && count > 0) last = sum / count;
      values[static_cast<std::size_t>(j)] = last;
    }
    perRun.push_back(std::move(values));
  }

  // Across runs: mean ± spread per bin, leaving out bins where no run has a value.
  std::vector<CurvePoint> points;
  for (int j = 0; j < bins; ++j) {
    std::vector<double> atBin;
    for (const auto& run : perRun)
      if (std::isfinite(run[static_cast<std::size_t>(j)])) atBin.push_back(run[static_cast<std::size_t>(j)]);
    if (atBin.empty()) continue;
    const MetricStats stats = meanAndSpread(atBin, spread);
    points.push_back({binEnd(j), stats.mean, stats.mean - stats.spread, stats.mean + stats.spread, stats.n});
  }
  return points;
}

StudyAggregate readAggregateCsv(const std::filesystem::path& path) {
  // The header: cell, the axes, runs, then one triple per metric.
  if (!std::filesystem::exists(path)) throw InputError({path.string()}, "no such file");
  const CsvTable table = CsvTable::read(path);
  const std::vector<std::string>& header = table.header();
  const auto runs = std::find(header.begin(), header.end(), "runs");
  if (header.empty() || header.front() != "cell" || runs == header.end())
    throw InputError({path.string(), 1, 0, ""},
                     "not a study aggregate: expected a header cell,<axes>,runs,<metric>_mean,...");
  StudyAggregate aggregate;
  aggregate.axes.assign(header.begin() + 1, runs);
  const std::size_t first = static_cast<std::size_t>(runs - header.begin()) + 1;
  if ((header.size() - first) % 3 != 0)
    throw InputError({path.string(), 1, 0, ""}, "metric columns must come in _mean, _pm, _n triples");
  for (std::size_t c = first; c < header.size(); c += 3) {
    const std::string& mean = header[c];
    if (mean.size() < 6 || mean.compare(mean.size() - 5, 5, "_mean") != 0)
      throw InputError({path.string(), 1, static_cast<int>(c + 1), mean}, "expected a <metric>_mean column");
    aggregate.metrics.push_back({mean.substr(0, mean.size() - 5), MetricSource::Summary, ""});
  }

  // One row per cell (the table checked the field counts); empty values are NaN.
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const int line = table.line(r);
    CellAggregate cell;
    cell.cell = table.field(r, 0);
    for (std::size_t c = 1; c + 1 < first; ++c) cell.levels.push_back(table.field(r, static_cast<int>(c)));
    const auto count = table.number(r, static_cast<int>(first - 1));
    if (!count) throw InputError({path.string(), line, static_cast<int>(first), "runs"}, "expected a run count");
    cell.finishedRuns = static_cast<int>(*count);
    cell.plannedRuns = cell.finishedRuns;
    for (std::size_t c = first; c < header.size(); c += 3) {
      const auto n = table.number(r, static_cast<int>(c + 2));
      if (!n) throw InputError({path.string(), line, static_cast<int>(c + 3), header[c + 2]}, "expected a count");
      cell.metrics.push_back({table.number(r, static_cast<int>(c)).value_or(kNaN),
                              table.number(r, static_cast<int>(c + 1)).value_or(kNaN), static_cast<int>(*n)});
    }
    aggregate.cells.push_back(std::move(cell));
  }
  return aggregate;
}

std::vector<CurvePoint> readCurveCsv(const std::filesystem::path& path, std::string* xAxis) {
  if (!std::filesystem::exists(path)) throw InputError({path.string()}, "no such file");
  const CsvTable table = CsvTable::read(path);
  const std::vector<std::string> tail = {"mean", "lo", "hi", "n"};
  const auto& header = table.header();
  if (header.size() != 5 || (header[0] != "step" && header[0] != "episode") ||
      !std::equal(tail.begin(), tail.end(), header.begin() + 1))
    throw InputError({path.string(), 1, 0, ""},
                     "not a study curve: expected the header step,mean,lo,hi,n or episode,mean,lo,hi,n");
  if (xAxis) *xAxis = header[0];
  std::vector<CurvePoint> points;
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    std::optional<double> v[5];
    for (int c = 0; c < 5; ++c) v[c] = table.number(r, c);
    if (!v[0] || !v[1] || !v[2] || !v[3] || !v[4])
      throw InputError({path.string(), table.line(r), 0, ""}, "expected five numbers x,mean,lo,hi,n");
    points.push_back({static_cast<long long>(*v[0]), *v[1], *v[2], *v[3], static_cast<int>(*v[4])});
  }
  return points;
}

StudyAggregate writeStudyResults(const StudyPlan& plan, const std::filesystem::path& studyDir) {
  // The table, as CSV and as Markdown.
  StudyAggregate aggregate = aggregateStudy(plan, studyDir);
  writeFileAtomically(studyDir / "aggregate.csv", aggregateCsv(aggregate));
  writeFileAtomically(studyDir / "aggregate.md",
                      aggregateMarkdown(aggregate, "Study " + plan.file.name, plan.file.description));

  // One mean curve per cell over its finished runs.
  std::filesystem::create_directories(studyDir / "curves");
  for (std::size_t c = 0; c < plan.cells.size(); ++c) {
    std::vector<std::filesystem::path> dirs;
    for (const auto& run : plan.runs)
      if (run.cell == static_cast<int>(c) && runFinished(studyDir / run.folder)) dirs.push_back(studyDir / run.folder);
    const long long total = plan.cells[c].config.trainerConfig().steps;
    std::string text = plan.file.curve.x == CurveAxis::Episodes ? "episode,mean,lo,hi,n\n" : "step,mean,lo,hi,n\n";
    for (const auto& p : meanCurve(dirs, plan.file.curve, total, plan.file.spread))
      text += std::to_string(p.step) + "," + formatNumber(p.mean) + "," + formatNumber(p.lo) + "," +
              formatNumber(p.hi) + "," + std::to_string(p.n) + "\n";
    writeFileAtomically(studyDir / "curves" / (plan.cells[c].name + ".csv"), text);
  }
  return aggregate;
}

}  // namespace dojo::core
