#include "widgets/runs/run_metrics_loader.h"

#include <QDir>

#include "core/base/input_error.h"
#include "core/train/run_log_reader.h"
#include "widgets/runs/run_event_log.h"
#include "widgets/runs/run_record.h"

namespace dojo::widgets {

bool loadRunMetrics(const QString& runDir, const QString& runId, MetricBatch& out, QString* error) {
  out = MetricBatch{};
  out.runId = runId;
  const QDir dir(runDir);

  // The CSV logs, read and keyed by core's one reader; here they only become Qt types.
  std::vector<core::RunMetricSeries> series;
  try {
    series = core::readRunMetricSeries(std::filesystem::path(runDir.toStdString()));
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  for (core::RunMetricSeries& s : series) {
    MetricBatch::KeyPoints& keyPoints = out.series.emplace_back();
    keyPoints.key = QString::fromStdString(s.key);
    keyPoints.points.reserve(s.points.size());
    for (const core::RunMetricPoint& p : s.points) keyPoints.points.push_back({p.step, p.episode, p.wallTime, p.value});
  }

  // events.jsonl: the param edits become markers; malformed lines are an error like any other.
  const RunEventLog events = RunEventLog::read(dir.filePath("events.jsonl"));
  if (!events.problems.isEmpty()) {
    if (error) *error = dir.filePath("events.jsonl") + ": " + events.problems.first();
    return false;
  }
  for (const RunEvent& event : events.events)
    if (auto marker = eventMarker(event)) out.events.push_back(*marker);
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
