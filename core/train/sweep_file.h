#pragma once
// A sweep file: a base run config (as in a study file) plus a search space over ParamSpec keys, the
// objective, direction, sampler, pruner and budget of an Optuna hyperparameter search. Read from
// YAML with every mistake reported by file, line and key; planSweep checks the space against the
// scene's and algorithm's ParamSpecs before any trial runs.

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/train/run_config.h"
#include "core/train/study_file.h"

namespace dojo::core {

/// The kind of a searched parameter.
enum class SweepParamType { Float, Int, Categorical };

/// One searched parameter of the space.
struct SweepParam {
  /// The config key as written, qualified or bare ("algorithm.learning_rate").
  std::string key;
  /// float / int / categorical.
  SweepParamType type = SweepParamType::Float;
  /// Bounds of float and int parameters (inclusive).
  double low = 0.0;
  double high = 0.0;
  /// Sample on a log scale (float and int; low > 0).
  bool log = false;
  /// Grid step of float and int parameters; 0: none (int parameters then step by 1).
  double step = 0.0;
  /// The choices of a categorical parameter, as YAML value text ("tanh", "[64, 64]").
  std::vector<std::string> choices;
  /// Conditional parameters: sampled only when the categorical parameter `whenKey` (earlier in the
  /// space) took one of `whenValues`; empty `whenKey`: always.
  std::string whenKey;
  std::vector<std::string> whenValues;
  /// Where the parameter was written.
  InputLocation where;
};

/// How Optuna proposes trials.
enum class SweepSampler { Tpe, Random, Grid };
/// How Optuna stops unpromising trials early from their evaluations.
enum class SweepPruner { None, Median, SuccessiveHalving };

/// The sampler, pruner and objective names as written in sweep files ("tpe", "median", "eval_best").
const char* sweepSamplerName(SweepSampler sampler);
const char* sweepPrunerName(SweepPruner pruner);
const char* sweepParamTypeName(SweepParamType type);

/// A parsed, structure-checked sweep file.
struct SweepFile {
  /// The file read.
  std::filesystem::path path;
  /// The sweep's base as a one-seed study: name, description, base_config, base, use_presets,
  /// seeds = {seed}. planSweep resolves it like a study cell.
  StudyFile base;
  /// The searched parameters in file order.
  std::vector<SweepParam> space;
  /// The objective: a run metric (eval_best / eval_last of an eval.csv column, a summary.json field,
  /// metrics_final / metrics_mean / metrics_sum of a metrics.csv column).
  StudyMetric objective{"objective", MetricSource::EvalBest, "mean_return"};
  /// The eval.csv column reported to the pruner after each evaluation (default: the objective's
  /// column when it is an eval metric, else mean_return).
  std::string intermediateColumn = "mean_return";
  /// True: maximize the objective; false: minimize it.
  bool maximize = true;
  /// Sampler and its seed (its random stream) and, for TPE, random trials before modelling.
  SweepSampler sampler = SweepSampler::Tpe;
  long long samplerSeed = 0;
  int startupTrials = 10;
  /// Pruner with its trials before pruning starts and its warm-up steps (median) or minimum
  /// resource in steps (successive halving).
  SweepPruner pruner = SweepPruner::Median;
  int prunerStartupTrials = 5;
  long long prunerWarmupSteps = 0;
  /// Budget: trials that end COMPLETE or PRUNED (failed ones are retried and do not count).
  int trials = 20;
  /// Budget in seconds per invocation of the workers; 0: none.
  double timeout = 0.0;
  /// How often a trial whose worker died is retried.
  int maxRetries = 3;
};

/// Reads and structure-checks a sweep file; throws InputError naming file, line and key.
SweepFile readSweepFile(const std::filesystem::path& path, const std::filesystem::path& resourceDir = {});

/// As readSweepFile for text in memory, named `fileName` in errors, living in `folder`.
SweepFile parseSweepText(const std::string& text, const std::string& fileName, const std::filesystem::path& folder,
                         const std::filesystem::path& resourceDir = {});

/// A validated sweep: its file and the base run config every trial starts from.
struct SweepPlan {
  SweepFile file;
  /// The resolved base config (defaults, preset, base_config, base, seed); a trial is this config
  /// with its sampled values applied as `--set key=value`.
  RunConfig baseConfig;
};

/// Validates a sweep against the ParamSpecs: resolves the base, then every parameter at each end
/// of its range (each choice of a categorical), and builds the env and learners once with all
/// parameters at their lows and once at their highs. Errors name the sweep file's line and key.
SweepPlan planSweep(const Catalog& catalog, const SweepFile& file, const std::filesystem::path& presetDir);

/// The value text `--set key=<text>` gets for a float or int parameter value.
std::string sweepValueText(const SweepParam& param, double value);

/// The sweep as JSON for the worker program (scripts/sweep_worker.py): name, objective, direction,
/// sampler, pruner, budget, space; `extra` is raw JSON fields appended (paths, storage, executable).
std::string sweepSpecJson(const SweepPlan& plan, const std::string& extraFields);

}  // namespace dojo::core
