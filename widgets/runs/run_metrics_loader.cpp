#include "widgets/runs/run_metrics_loader.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "widgets/runs/run_event_log.h"
#include "widgets/runs/run_record.h"

namespace dojo::widgets {
namespace {

// A CSV table: the header and the rows of complete lines, each with its 1-based line number.
struct CsvTable {
  QStringList header;
  std::vector<std::pair<int, QStringList>> rows;
};

// Splits one CSV line (RFC 4180 quoting).
QStringList splitCsv(const QString& line) {
  QStringList fields;
  QString field;
  bool quoted = false;
  for (qsizetype i = 0; i < line.size(); ++i) {
    const QChar c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields << field;
      field.clear();
    } else {
      field += c;
    }
  }
  fields << field;
  return fields;
}

// Reads a CSV log; a missing file is an empty table, a torn last line is dropped.
bool readCsv(const QString& path, CsvTable& table, QString* error) {
  QFile file(path);
  if (!file.exists()) return true;
  if (!file.open(QIODevice::ReadOnly)) {
    if (error) *error = QString("%1: %2").arg(path, file.errorString());
    return false;
  }
  const QList<QByteArray> lines = file.readAll().split('\n');
  for (qsizetype i = 0; i + 1 < lines.size(); ++i) {
    const QString line = QString::fromUtf8(lines[i]).trimmed();
    if (line.isEmpty()) continue;
    if (table.header.isEmpty()) {
      table.header = splitCsv(line);
      continue;
    }
    QStringList fields = splitCsv(line);
    if (fields.size() != table.header.size()) {
      if (error)
        *error = QString("%1 line %2: %3 fields, the header has %4")
                     .arg(path)
                     .arg(i + 1)
                     .arg(fields.size())
                     .arg(table.header.size());
      return false;
    }
    table.rows.emplace_back(static_cast<int>(i + 1), std::move(fields));
  }
  return true;
}

// A numeric field ("nan", "inf" accepted); false with *error naming file, line and column.
bool number(const QString& text, const QString& path, int line, const QString& column, double& out, QString* error) {
  bool ok = false;
  out = text.toDouble(&ok);
  if (!ok) {
    const QString t = text.trimmed().toLower();
    if (t == "nan")
      out = std::numeric_limits<double>::quiet_NaN(), ok = true;
    else if (t == "inf")
      out = std::numeric_limits<double>::infinity(), ok = true;
    else if (t == "-inf")
      out = -std::numeric_limits<double>::infinity(), ok = true;
  }
  if (!ok && error)
    *error = QString("%1 line %2: '%3' is not a number (column %4)").arg(path).arg(line).arg(text, column);
  return ok;
}

// The index of a required column; false with *error when the header lacks it.
bool column(const CsvTable& table, const QString& name, const QString& path, int& out, QString* error) {
  out = static_cast<int>(table.header.indexOf(name));
  if (out < 0 && error) *error = QString("%1: the header has no '%2' column").arg(path, name);
  return out >= 0;
}

}  // namespace

bool loadRunMetrics(const QString& runDir, const QString& runId, MetricBatch& out, QString* error) {
  out = MetricBatch{};
  out.runId = runId;
  const QDir dir(runDir);
  std::map<QString, std::vector<MetricPoint>> points;

  // metrics.csv: one row per episode.
  const QString metricsPath = dir.filePath("metrics.csv");
  CsvTable metrics;
  if (!readCsv(metricsPath, metrics, error)) return false;
  std::vector<std::pair<double, double>> episodeAt;  // (step, wall time) of each episode end
  if (!metrics.header.isEmpty()) {
    int stepCol, episodeCol, behaviourCol, returnCol, lengthCol, wallCol;
    if (!column(metrics, "step", metricsPath, stepCol, error) ||
        !column(metrics, "episode", metricsPath, episodeCol, error) ||
        !column(metrics, "behaviour", metricsPath, behaviourCol, error) ||
        !column(metrics, "return", metricsPath, returnCol, error) ||
        !column(metrics, "length", metricsPath, lengthCol, error) ||
        !column(metrics, "wall_time", metricsPath, wallCol, error))
      return false;
    std::set<QString> behaviours;
    for (const auto& [line, fields] : metrics.rows) behaviours.insert(fields[behaviourCol]);
    const bool suffixed = behaviours.size() > 1;
    for (const auto& [line, fields] : metrics.rows) {
      const QString suffix = suffixed ? "/" + fields[behaviourCol] : QString();
      MetricPoint point;
      if (!number(fields[stepCol], metricsPath, line, "step", point.step, error) ||
          !number(fields[episodeCol], metricsPath, line, "episode", point.episode, error) ||
          !number(fields[wallCol], metricsPath, line, "wall_time", point.wallTime, error))
        return false;
      episodeAt.emplace_back(point.step, point.wallTime);
      for (int c = 0; c < metrics.header.size(); ++c) {
        const QString& name = metrics.header[c];
        QString key;
        if (c == returnCol)
          key = "rollout/ep_return";
        else if (c == lengthCol)
          key = "rollout/ep_length";
        else if (name.startsWith("reward/"))
          key = name;
        else
          continue;
        if (fields[c].isEmpty()) continue;  // a term this behaviour does not have
        if (!number(fields[c], metricsPath, line, name, point.value, error)) return false;
        points[key + suffix].push_back(point);
      }
    }
  }
  // Episodes finished and wall time at a step, for the train and eval rows.
  auto episodesBy = [&](double step) {
    const auto it =
        std::upper_bound(episodeAt.begin(), episodeAt.end(), step, [](double s, const auto& e) { return s < e.first; });
    const auto n = static_cast<double>(it - episodeAt.begin());
    return std::pair(n, it == episodeAt.begin() ? 0.0 : std::prev(it)->second);
  };

  // train.csv: one row per update, every statistic column.
  const QString trainPath = dir.filePath("train.csv");
  CsvTable train;
  if (!readCsv(trainPath, train, error)) return false;
  if (!train.header.isEmpty()) {
    int stepCol, behaviourCol, wallCol;
    if (!column(train, "step", trainPath, stepCol, error) ||
        !column(train, "behaviour", trainPath, behaviourCol, error) ||
        !column(train, "wall_time", trainPath, wallCol, error))
      return false;
    std::set<QString> behaviours;
    for (const auto& [line, fields] : train.rows) behaviours.insert(fields[behaviourCol]);
    for (const auto& [line, fields] : train.rows) {
      const QString suffix = behaviours.size() > 1 ? "/" + fields[behaviourCol] : QString();
      MetricPoint point;
      if (!number(fields[stepCol], trainPath, line, "step", point.step, error) ||
          !number(fields[wallCol], trainPath, line, "wall_time", point.wallTime, error))
        return false;
      point.episode = episodesBy(point.step).first;
      for (int c = 0; c < train.header.size(); ++c) {
        const QString& name = train.header[c];
        if (QStringList{"step", "update", "behaviour", "wall_time"}.contains(name) || fields[c].isEmpty()) continue;
        if (!number(fields[c], trainPath, line, name, point.value, error)) return false;
        points[(name.contains('/') ? name : "train/" + name) + suffix].push_back(point);
      }
    }
  }

  // eval.csv: one row per evaluation.
  const QString evalPath = dir.filePath("eval.csv");
  CsvTable eval;
  if (!readCsv(evalPath, eval, error)) return false;
  if (!eval.header.isEmpty()) {
    int stepCol, meanCol;
    if (!column(eval, "step", evalPath, stepCol, error) || !column(eval, "mean_return", evalPath, meanCol, error))
      return false;
    const int successCol = static_cast<int>(eval.header.indexOf("success_rate"));
    for (const auto& [line, fields] : eval.rows) {
      MetricPoint point;
      if (!number(fields[stepCol], evalPath, line, "step", point.step, error) ||
          !number(fields[meanCol], evalPath, line, "mean_return", point.value, error))
        return false;
      std::tie(point.episode, point.wallTime) = episodesBy(point.step);
      points["eval/mean_return"].push_back(point);
      if (successCol >= 0 && !fields[successCol].isEmpty()) {
        if (!number(fields[successCol], evalPath, line, "success_rate", point.value, error)) return false;
        points["eval/success_rate"].push_back(point);
      }
    }
  }

  // events.jsonl: the param edits become markers; malformed lines are an error like any other.
  const RunEventLog events = RunEventLog::read(dir.filePath("events.jsonl"));
  if (!events.problems.isEmpty()) {
    if (error) *error = dir.filePath("events.jsonl") + ": " + events.problems.first();
    return false;
  }
  for (const RunEvent& event : events.events)
    if (auto marker = eventMarker(event)) out.events.push_back(*marker);

  // Points in step order per key (a resumed run's rows already are).
  for (auto& [key, series] : points) {
    std::stable_sort(series.begin(), series.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
    out.series.push_back({key, std::move(series)});
  }
  return true;
}

bool openRunInModel(MetricSeriesModel& model, const QString& runDir, const QString& displayName, QString* error) {
  const QString id = runDisplayName(runDir);
  MetricBatch batch;
  if (!loadRunMetrics(runDir, id, batch, error)) return false;
  // Keep the run's colour when it is reloaded.
  QColor colour;
  if (model.hasRun(id)) {
    colour = model.runInfo(id).colour;
    model.removeRun(id);
  }
  model.addRun({id, displayName.isEmpty() ? id : displayName, colour, true});
  model.appendBatch(batch);
  return true;
}

}  // namespace dojo::widgets
