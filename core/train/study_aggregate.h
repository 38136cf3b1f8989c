#pragma once
// A study's results: each metric read from every finished run, reduced to mean ± spread per cell
// and written as aggregate.csv / aggregate.md, plus per-cell mean learning curves.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/train/study_plan.h"

namespace dojo::core {

/// Mean and spread of one metric over the finished seeds of a cell.
struct MetricStats {
  /// Mean over the runs that have a value (NaN when none has).
  double mean = 0.0;
  /// The ± half-width: 2σ (sample standard deviation) or 2σ/√n, per the study's spread; 0 for n = 1.
  double spread = 0.0;
  /// Runs that had a value.
  int n = 0;
};

/// Mean and ± spread of `values` (n = 0: NaN mean and spread).
MetricStats meanAndSpread(const std::vector<double>& values, StudySpread spread);

/// One metric of one run folder, or nothing when the file, field or column is missing or empty.
std::optional<double> readRunMetric(const std::filesystem::path& runDir, const StudyMetric& metric);

/// True when the run folder's summary.json says "finished".
bool runFinished(const std::filesystem::path& runDir);

/// One row of the aggregate table.
struct CellAggregate {
  /// The cell's name.
  std::string cell;
  /// Its level of every axis.
  std::vector<std::string> levels;
  /// Finished runs of the cell.
  int finishedRuns = 0;
  /// Runs the study plans for it.
  int plannedRuns = 0;
  /// One entry per study metric, in the study's order.
  std::vector<MetricStats> metrics;
};

/// The aggregate table of a study.
struct StudyAggregate {
  /// The axis names (the level columns).
  std::vector<std::string> axes;
  /// The metrics (the value columns).
  std::vector<StudyMetric> metrics;
  /// The spread reported.
  StudySpread spread = StudySpread::TwoSigma;
  /// One row per cell, in grid order.
  std::vector<CellAggregate> cells;
};

/// Reads every finished run of `plan` under `studyDir` and reduces each metric per cell.
StudyAggregate aggregateStudy(const StudyPlan& plan, const std::filesystem::path& studyDir);

/// aggregate.csv text: cell, one column per axis, runs, then <metric>_mean, <metric>_pm, <metric>_n.
std::string aggregateCsv(const StudyAggregate& aggregate);
/// aggregate.md text: a title, the description and a Markdown table of "mean ± spread" per metric.
std::string aggregateMarkdown(const StudyAggregate& aggregate, const std::string& title,
                              const std::string& description);

/// One point of a cell's mean learning curve.
struct CurvePoint {
  /// The end of the bin on the curve's x axis (env steps summed over agents, or episodes).
  long long step = 0;
  /// Mean over runs of each run's bin value (the mean of the column over the episodes that ended
  /// in the bin, or the run's previous bin value when none did).
  double mean = 0.0;
  /// mean − spread.
  double lo = 0.0;
  /// mean + spread.
  double hi = 0.0;
  /// Runs with a value at this step.
  int n = 0;
};

/// The mean curve of a metrics.csv column over `runDirs`, in `curve.points` bins of `totalSteps`;
/// bins before any run has a value are left out.
std::vector<CurvePoint> meanCurve(const std::vector<std::filesystem::path>& runDirs, const StudyCurve& curve,
                                  long long totalSteps, StudySpread spread);

/// Reads an aggregate.csv back (for viewers such as the studio): axes are the columns between
/// `cell` and `runs`, metrics the <name>_mean/_pm/_n triples (their sources are not stored, so
/// only names are filled in). Throws InputError naming the file and line when it is malformed.
StudyAggregate readAggregateCsv(const std::filesystem::path& path);

/// Reads a curves/<cell>.csv file back; throws InputError naming the file and line when malformed.
std::vector<CurvePoint> readCurveCsv(const std::filesystem::path& path, std::string* xAxis = nullptr);

/// Writes aggregate.csv, aggregate.md and curves/<cell>.csv (step,mean,lo,hi,n) for the finished
/// runs of `plan` atomically into `studyDir`; returns the aggregate.
StudyAggregate writeStudyResults(const StudyPlan& plan, const std::filesystem::path& studyDir);

}  // namespace dojo::core
