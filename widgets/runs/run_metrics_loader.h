#pragma once
// Loading a run folder's logs (metrics.csv, train.csv, eval.csv, events.jsonl) into the plot model.

#include <QString>

#include "widgets/plots/metric_series_model.h"

namespace dojo::widgets {

/// Reads the logs of `runDir` into one batch for run `runId`: the CSV logs' metric series as
/// core::readRunMetricSeries gives them (the keys the studio uses live: rollout/ep_return,
/// rollout/ep_length, reward/<term>, train/..., eval/mean_return, eval/success_rate, suffixed with
/// "/<behaviour>" when the logs name several behaviours), and one marker per "param" event.
/// Missing files are empty; a malformed file gives false with *error naming the file, the line
/// and the problem ("<path>/metrics.csv:7: ..."; a torn last line after a crash is skipped).
bool loadRunMetrics(const QString& runDir, const QString& runId, MetricBatch& out, QString* error = nullptr);

/// Loads a run folder into `model` as run id = folder name, replacing what the model held for that
/// id; `displayName` (default: the id) names it in legends. False with *error as loadRunMetrics.
bool openRunInModel(MetricSeriesModel& model, const QString& runDir, const QString& displayName = {},
                    QString* error = nullptr);

}  // namespace dojo::widgets
