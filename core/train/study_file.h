#pragma once
// A study file: a base run config plus a grid of named parameter variants (axes × levels) and a
// list of seeds, read from YAML with every mistake reported by file, line and key.

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// One `key=value` of a study file with the place it was written (a file, line and YAML path).
struct StudyOverride {
  /// Qualified or bare key ("algorithm.learning_rate", "scene.params.maze_file", "scene.id").
  std::string key;
  /// The value as YAML text ("3e-4", "[64, 64]"), with ${resources} and ${study} expanded.
  std::string value;
  /// Where it was written; errors about it name this place.
  InputLocation where;
};

/// One level of an axis: a named set of overrides, e.g. `dqn` or `lr_1e-3` or `maze2`.
struct StudyLevel {
  /// Level name; part of the cell name and of run folder names. Letters, digits, '_', '-', '.'.
  std::string name;
  /// The overrides read from its `config` run file (layered under the study's `base`).
  std::vector<StudyOverride> configOverrides;
  /// Its own overrides in file order: `scene`, `algorithm`, then the `set` entries (over `base`).
  std::vector<StudyOverride> overrides;
  /// `seeds: N`: a cell with this level runs only the study's first N seeds (0: all of them); a cell
  /// with several such levels takes the smallest (e.g. 3 Pong runs beside 10 CartPole runs).
  int seedCount = 0;
};

/// One axis of the grid: the cells are the Cartesian product of all axes' levels.
struct StudyAxis {
  /// Axis name, a column of the aggregate table (e.g. "method", "maze").
  std::string name;
  /// Its levels in file order (at least one).
  std::vector<StudyLevel> levels;
};

/// Where a metric's value is read from in a finished run folder.
enum class MetricSource {
  /// A field of summary.json; nested fields as "last_eval.mean_return".
  Summary,
  /// The last non-empty value of a metrics.csv column.
  MetricsFinal,
  /// The sum of a metrics.csv column over all episodes.
  MetricsSum,
  /// The mean of a metrics.csv column over all episodes.
  MetricsMean,
  /// A column of the last eval.csv row.
  EvalLast,
  /// The largest value of an eval.csv column.
  EvalBest,
  /// The largest value of a metrics.csv column (f_r: `return`).
  MetricsMax,
  /// t_g in wall seconds: metrics.csv `wall_time` of the first episode whose `column` (a success
  /// flag such as `success`) is > 0.
  FirstSuccessWall,
  /// t_g in env steps: metrics.csv `step` of that first episode.
  FirstSuccessStep,
  /// n_s: the mean `length` of the last 100 episodes whose `column` is > 0.
  SuccessLengthLast,
  /// Δn_s in %: (n_s over the last 100 successful episodes / over the first 100 − 1) · 100.
  SuccessLengthChange,
};

/// The study-file spelling of a source ("summary", "metrics_final", ...).
const char* metricSourceName(MetricSource source);

/// One aggregated quantity: read per run, then mean ± 2σ over the seeds of each cell.
struct StudyMetric {
  /// Name in the aggregate table (letters, digits, '_', '-', '.', '/').
  std::string name;
  /// Which file and reduction.
  MetricSource source = MetricSource::Summary;
  /// The summary.json field or CSV column.
  std::string column;
};

/// The metrics every study reports unless `default_metrics: false`: final and best eval return,
/// final training return, episodes, steps and compute time.
std::vector<StudyMetric> defaultStudyMetrics();

/// How the spread of a metric over seeds is reported.
enum class StudySpread {
  /// ± 2 × sample standard deviation (n − 1 denominator).
  TwoSigma,
  /// ± 2 × standard error of the mean (2σ / √n).
  TwoSem,
  /// ± 1 × sample standard deviation (the band of the gym study seed's figures).
  OneSigma,
};

/// What a learning curve's x axis counts.
enum class CurveAxis {
  /// Env steps (summed over agents), bins over trainer.steps.
  Steps,
  /// Episodes, bins over the most episodes any run of the cell has.
  Episodes,
};

/// The learning-curve files: one CSV per cell of a metrics.csv column binned by step or episode.
struct StudyCurve {
  /// metrics.csv column to average (default: the episode return).
  std::string column = "return";
  /// Number of bins over the x axis. Range 1..100000.
  int points = 100;
  /// The x axis (`x: steps | episodes`).
  CurveAxis x = CurveAxis::Steps;
  /// `window: N`: each run's value at a bin is the running mean of the column over its last N
  /// episodes ending there (the seed's "100-episode running mean"); 0: the mean over the bin's
  /// episodes. Range 0..100000.
  int window = 0;
};

/// A parsed, structure-checked study file; parameter keys and values are checked by planStudy.
struct StudyFile {
  /// The file read.
  std::filesystem::path path;
  /// The study's name (default: the file's stem); names the default output folder.
  std::string name;
  /// Free text shown at the top of aggregate.md.
  std::string description;
  /// The overrides read from the `base_config` run file (the lowest layer after presets).
  std::vector<StudyOverride> baseConfig;
  /// The inline `base` mapping as overrides (over every config file, under the levels' own).
  std::vector<StudyOverride> base;
  /// Seeds: each cell runs once per seed (trainer.seed). At least one, all distinct.
  std::vector<long long> seeds;
  /// Worker threads; 0 means the machine's hardware threads. Range 0..1024.
  int jobs = 0;
  /// Whether the preset <presets>/<scene>/<algo>.yaml is layered under each cell (default true).
  bool usePresets = true;
  /// The grid's axes in file order (none: a single cell named "base").
  std::vector<StudyAxis> axes;
  /// The metrics of the aggregate table, in column order.
  std::vector<StudyMetric> metrics;
  /// The spread reported next to each mean.
  StudySpread spread = StudySpread::TwoSigma;
  /// The learning-curve settings.
  StudyCurve curve;
};

/// Reads and structure-checks a study file; throws InputError naming file, line and key for bad
/// YAML, unknown keys (with "did you mean"), bad seeds, names, metrics or unreadable config files.
/// In values and `config` paths, ${resources} becomes `resourceDir` and ${study} the study file's
/// folder; relative `config` paths are taken from the study file's folder.
StudyFile readStudyFile(const std::filesystem::path& path, const std::filesystem::path& resourceDir = {});

/// As readStudyFile for text already in memory, named `fileName` in errors, living in `folder`.
StudyFile parseStudyText(const std::string& text, const std::string& fileName, const std::filesystem::path& folder,
                         const std::filesystem::path& resourceDir = {});

}  // namespace dojo::core
