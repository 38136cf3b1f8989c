// Sweep files: YAML → SweepFile → SweepPlan. The base part (name, description, base_config, base,
// use_presets) is read by the study-file reader, so both formats share one meaning and one set of
// messages; the search-space part is read here.
#include "core/train/sweep_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/text_match.h"
#include "core/params/yaml_fields.h"
#include "core/params/yaml_load.h"
#include "core/train/json_text.h"
#include "core/train/study_plan.h"

namespace dojo::core {
namespace {

const std::vector<std::string> kBaseKeys = {"name", "description", "base_config", "base", "use_presets"};
const std::vector<std::string> kSweepKeys = {"space",  "objective", "direction", "sampler",    "pruner",
                                             "trials", "timeout",   "seed",      "max_retries"};
const std::vector<std::string> kParamKeys = {"type", "low", "high", "log", "step", "choices", "when"};
const std::vector<std::string> kObjectiveKeys = {"source", "column", "intermediate"};
const std::vector<std::string> kSamplerKeys = {"name", "seed", "startup_trials"};
const std::vector<std::string> kPrunerKeys = {"name", "startup_trials", "warmup_steps"};
const std::vector<std::string> kTypeNames = {"float", "int", "categorical"};
const std::vector<std::string> kSamplerNames = {"tpe", "random", "grid"};
const std::vector<std::string> kPrunerNames = {"none", "median", "successive_halving"};
const std::vector<std::string> kSourceNames = {"summary",      "metrics_final", "metrics_sum",
                                               "metrics_mean", "eval_last",     "eval_best"};
const std::vector<std::string> kDirectionNames = {"maximize", "minimize"};

// The reading context: the file's name for locations.
struct Reader : core::YamlFieldReader {
  // A non-empty scalar.
  std::string scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) throw InputError(at(node, key), "expected a single value");
    return node.Scalar();
  }

  // A value as YAML text for --set: scalars as written (quoted ones stay quoted), sequences in flow style.
  std::string valueText(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) {
      if (node.Tag() != "!") return node.Scalar();
      YAML::Emitter quoted;
      quoted << YAML::DoubleQuoted << node.Scalar();
      return quoted.c_str();
    }
    if (node.IsSequence()) {
      YAML::Emitter flow;
      flow << YAML::Flow << node;
      return flow.c_str();
    }
    throw InputError(at(node, key), "expected a value or a list");
  }
};

YAML::Node loadYaml(const std::string& text, const std::string& file) {
  try {
    return loadYamlText(text, file);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0, ""},
                     "invalid YAML: " + e.msg);
  }
}

// The text with the lines of the sweep-only top-level keys blanked, so the study reader sees only
// the base part and still reports the original line numbers.
std::string basePartText(const std::string& text, const YAML::Node& root, const Reader& r) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // Start line of every top-level key, in order; a sweep key's block runs to the next key.
  std::vector<std::pair<int, bool>> starts;
  for (const auto& item : root) {
    const bool sweepKey = std::find(kSweepKeys.begin(), kSweepKeys.end(), item.first.Scalar()) != kSweepKeys.end();
    starts.emplace_back(item.first.Mark().line, sweepKey);
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (i > 0 && starts[i].first <= starts[i - 1].first)
      throw InputError(r.at(root, ""), "write the sweep file's top-level keys in block style, one per line");
    if (!starts[i].second) continue;
    const int end = i + 1 < starts.size() ? starts[i + 1].first : static_cast<int>(lines.size());
    for (int l = starts[i].first; l < end && l < static_cast<int>(lines.size()); ++l) lines[l].clear();
  }
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

SweepParam parseParam(const Reader& r, const YAML::Node& keyNode, const YAML::Node& body,
                      const std::vector<SweepParam>& earlier) {
  SweepParam p;
  p.key = r.scalar(keyNode, "space");
  const std::string path = "space." + p.key;
  p.where = r.at(keyNode, p.key);
  r.checkKeys(body, path, kParamKeys);
  if (!body["type"])
    throw InputError(r.at(body, path + ".type"), "missing; expected one of: " + core::joinedNames(kTypeNames));
  p.type = static_cast<SweepParamType>(r.choice(body["type"], path + ".type", kTypeNames));

  // Categorical: a non-empty list of distinct choices, and nothing numeric.
  if (p.type == SweepParamType::Categorical) {
    for (const char* numeric : {"low", "high", "log", "step"})
      if (body[numeric])
        throw InputError(r.at(body[numeric], path + "." + numeric), "a categorical parameter takes only `choices`");
    const YAML::Node choices = body["choices"];
    if (!choices || !choices.IsSequence() || choices.size() == 0)
      throw InputError(r.at(choices ? choices : body, path + ".choices"), "expected a non-empty list of choices");
    for (std::size_t i = 0; i < choices.size(); ++i) {
      std::string text = r.valueText(choices[i], path + ".choices");
      if (std::find(p.choices.begin(), p.choices.end(), text) != p.choices.end())
        throw InputError(r.at(choices[i], path + ".choices"), "choice '" + text + "' given twice");
      p.choices.push_back(std::move(text));
    }
  } else {
    // Float and int: low ≤ high, log only above zero, a positive step that is not combined with log.
    if (body["choices"])
      throw InputError(r.at(body["choices"], path + ".choices"), "only categorical parameters take choices");
    for (const char* bound : {"low", "high"})
      if (!body[bound]) throw InputError(r.at(body, path + "." + bound), "missing: the range's bounds are required");
    const bool isInt = p.type == SweepParamType::Int;
    const long long kIntLimit = 1000000000000LL;
    p.low = isInt ? static_cast<double>(r.integer(body["low"], path + ".low", -kIntLimit, kIntLimit))
                  : r.number(body["low"], path + ".low");
    p.high = isInt ? static_cast<double>(r.integer(body["high"], path + ".high", -kIntLimit, kIntLimit))
                   : r.number(body["high"], path + ".high");
    if (p.low > p.high)
      throw InputError(r.at(body["high"], path + ".high"),
                       "invalid range: high " + formatNumber(p.high) + " is below low " + formatNumber(p.low));
    if (body["log"]) p.log = r.boolean(body["log"], path + ".log");
    if (p.log && p.low <= 0.0)
      throw InputError(r.at(body["low"], path + ".low"), "invalid range: a log range needs low > 0");
    if (body["step"]) {
      p.step = isInt ? static_cast<double>(r.integer(body["step"], path + ".step", 1, kIntLimit))
                     : r.number(body["step"], path + ".step");
      if (p.step <= 0.0) throw InputError(r.at(body["step"], path + ".step"), "invalid step: must be above 0");
      if (p.log) throw InputError(r.at(body["step"], path + ".step"), "a log range cannot have a step");
    }
  }

  // Conditional: `when: {other_key: value | [values]}` on an earlier categorical parameter.
  if (const YAML::Node when = body["when"]) {
    if (!when.IsMap() || when.size() != 1)
      throw InputError(r.at(when, path + ".when"),
                       "expected one `key: value` (or `key: [values]`) of an earlier categorical parameter");
    const auto item = *when.begin();
    p.whenKey = item.first.Scalar();
    const auto parent =
        std::find_if(earlier.begin(), earlier.end(), [&](const SweepParam& e) { return e.key == p.whenKey; });
    if (parent == earlier.end() || parent->type != SweepParamType::Categorical)
      throw InputError(r.at(item.first, path + ".when"),
                       "'" + p.whenKey + "' is not a categorical parameter written earlier in the space");
    std::vector<YAML::Node> values;
    if (item.second.IsSequence())
      for (const auto& v : item.second) values.push_back(v);
    else
      values.push_back(item.second);
    for (const auto& v : values) {
      const std::string text = r.valueText(v, path + ".when");
      if (std::find(parent->choices.begin(), parent->choices.end(), text) == parent->choices.end())
        throw InputError(r.at(v, path + ".when"), "'" + text + "' is not a choice of " + p.whenKey + " (" +
                                                      core::joinedNames(parent->choices) + ")");
      p.whenValues.push_back(text);
    }
  }
  return p;
}

void parseSweepPart(const Reader& r, const YAML::Node& root, SweepFile& sweep) {
  // The space: at least one parameter, each key once.
  const YAML::Node space = root["space"];
  if (!space || !space.IsMap() || space.size() == 0)
    throw InputError(r.at(space ? space : root, "space"),
                     "missing or empty: give a mapping of config key → {type, low, high | choices}");
  for (const auto& item : space) {
    SweepParam p = parseParam(r, item.first, item.second, sweep.space);
    if (std::any_of(sweep.space.begin(), sweep.space.end(), [&](const SweepParam& e) { return e.key == p.key; }))
      throw InputError(p.where, "parameter given twice");
    sweep.space.push_back(std::move(p));
  }

  // The objective and what the pruner sees.
  if (const YAML::Node objective = root["objective"]) {
    r.checkKeys(objective, "objective", kObjectiveKeys);
    if (objective["source"])
      sweep.objective.source =
          static_cast<MetricSource>(r.choice(objective["source"], "objective.source", kSourceNames));
    if (objective["column"]) sweep.objective.column = r.scalar(objective["column"], "objective.column");
    const bool evalSource =
        sweep.objective.source == MetricSource::EvalBest || sweep.objective.source == MetricSource::EvalLast;
    sweep.intermediateColumn = evalSource ? sweep.objective.column : "mean_return";
    if (objective["intermediate"])
      sweep.intermediateColumn = r.scalar(objective["intermediate"], "objective.intermediate");
  }
  if (root["direction"]) sweep.maximize = r.choice(root["direction"], "direction", kDirectionNames) == 0;

  // Sampler and pruner: a name, or a mapping with the name and its settings.
  if (const YAML::Node sampler = root["sampler"]) {
    const YAML::Node name = sampler.IsMap() ? sampler["name"] : sampler;
    if (sampler.IsMap()) r.checkKeys(sampler, "sampler", kSamplerKeys);
    if (!name)
      throw InputError(r.at(sampler, "sampler.name"), "missing; expected one of: " + core::joinedNames(kSamplerNames));
    sweep.sampler = static_cast<SweepSampler>(r.choice(name, "sampler", kSamplerNames));
    if (sampler.IsMap() && sampler["seed"])
      sweep.samplerSeed = r.integer(sampler["seed"], "sampler.seed", 0, 4294967295LL);
    if (sampler.IsMap() && sampler["startup_trials"])
      sweep.startupTrials = static_cast<int>(r.integer(sampler["startup_trials"], "sampler.startup_trials", 0, 100000));
  }
  if (const YAML::Node pruner = root["pruner"]) {
    const YAML::Node name = pruner.IsMap() ? pruner["name"] : pruner;
    if (pruner.IsMap()) r.checkKeys(pruner, "pruner", kPrunerKeys);
    if (!name)
      throw InputError(r.at(pruner, "pruner.name"), "missing; expected one of: " + core::joinedNames(kPrunerNames));
    sweep.pruner = static_cast<SweepPruner>(r.choice(name, "pruner", kPrunerNames));
    if (pruner.IsMap() && pruner["startup_trials"])
      sweep.prunerStartupTrials =
          static_cast<int>(r.integer(pruner["startup_trials"], "pruner.startup_trials", 0, 100000));
    if (pruner.IsMap() && pruner["warmup_steps"])
      sweep.prunerWarmupSteps = r.integer(pruner["warmup_steps"], "pruner.warmup_steps", 0, 1000000000000LL);
  }

  // Budget and retries.
  if (root["trials"]) sweep.trials = static_cast<int>(r.integer(root["trials"], "trials", 1, 100000));
  if (root["timeout"]) {
    sweep.timeout = r.number(root["timeout"], "timeout");
    if (sweep.timeout < 0.0)
      throw InputError(r.at(root["timeout"], "timeout"), "must be 0 (none) or a number of seconds");
  }
  if (root["max_retries"]) sweep.maxRetries = static_cast<int>(r.integer(root["max_retries"], "max_retries", 0, 100));

  // A grid needs a finite set of values per parameter.
  if (sweep.sampler == SweepSampler::Grid)
    for (const auto& p : sweep.space) {
      if (p.type == SweepParamType::Float && p.step == 0.0)
        throw InputError(p.where, "the grid sampler needs a `step` for float parameters (or make it categorical)");
      if (!p.whenKey.empty())
        throw InputError(p.where, "the grid sampler cannot search conditional parameters (`when`)");
    }
}

// The values a parameter is probed with: both ends of a range, every choice of a categorical.
std::vector<std::string> probeValues(const SweepParam& p) {
  if (p.type == SweepParamType::Categorical) return p.choices;
  return {sweepValueText(p, p.low), sweepValueText(p, p.high)};
}

std::string jsonStrings(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + jsonString(items[i]);
  return out + "]";
}

}  // namespace

const char* sweepSamplerName(SweepSampler sampler) { return kSamplerNames[static_cast<std::size_t>(sampler)].c_str(); }
const char* sweepPrunerName(SweepPruner pruner) { return kPrunerNames[static_cast<std::size_t>(pruner)].c_str(); }
const char* sweepParamTypeName(SweepParamType type) { return kTypeNames[static_cast<std::size_t>(type)].c_str(); }

std::string sweepValueText(const SweepParam& param, double value) {
  if (param.type == SweepParamType::Int) return std::to_string(std::llround(value));
  return formatNumber(value);
}

SweepFile parseSweepText(const std::string& text, const std::string& fileName, const std::filesystem::path& folder,
                         const std::filesystem::path& resourceDir) {
  const Reader r{{fileName}};
  const YAML::Node root = loadYaml(text, fileName);
  if (!root.IsDefined() || root.IsNull() || !root.IsMap())
    throw InputError({fileName}, "empty sweep file: expected at least `base` and `space`");
  std::vector<std::string> allowed = kBaseKeys;
  allowed.insert(allowed.end(), kSweepKeys.begin(), kSweepKeys.end());
  r.checkKeys(root, "", allowed);

  SweepFile sweep;
  sweep.path = fileName;
  long long seed = 1;
  if (root["seed"]) seed = r.integer(root["seed"], "seed", 0, 4611686018427387904LL);

  // The base part through the study reader (same keys, same errors, same line numbers), one seed.
  const std::string baseText = basePartText(text, root, r) + "seeds: [" + std::to_string(seed) + "]\n";
  sweep.base = parseStudyText(baseText, fileName, folder, resourceDir);
  parseSweepPart(r, root, sweep);
  return sweep;
}

SweepFile readSweepFile(const std::filesystem::path& path, const std::filesystem::path& resourceDir) {
  std::string text;
  try {
    text = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError({path.string()}, std::filesystem::exists(path) ? "cannot read file" : "no such file");
  }
  return parseSweepText(text, path.string(), path.parent_path(), resourceDir);
}

SweepPlan planSweep(const Catalog& catalog, const SweepFile& file, const std::filesystem::path& presetDir) {
  SweepPlan plan;
  plan.file = file;
  StudyPlanOptions options;
  options.presetDir = presetDir;

  // The base alone, built once: the config every trial starts from.
  plan.baseConfig = planStudy(catalog, file.base, options).cells.front().config;

  // Each parameter at each probe value on its own: unknown keys, wrong types and values outside
  // the ParamSpec's range are reported at the parameter's line.
  options.buildCheck = false;
  for (const auto& p : file.space) {
    if (p.key == "seed" || p.key == "trainer.seed")
      throw InputError(p.where, "trainer.seed is the sweep's `seed`; it cannot be searched");
    for (const auto& value : probeValues(p)) {
      StudyFile probe = file.base;
      probe.base.push_back({p.key, value, p.where});
      planStudy(catalog, probe, options);
    }
  }

  // All parameters at their first probe values, then at their last ones, built as a run would be.
  options.buildCheck = true;
  for (bool last : {false, true}) {
    StudyFile probe = file.base;
    for (const auto& p : file.space) {
      const auto values = probeValues(p);
      probe.base.push_back({p.key, last ? values.back() : values.front(), p.where});
    }
    planStudy(catalog, probe, options);
  }
  return plan;
}

std::string sweepSpecJson(const SweepPlan& plan, const std::string& extraFields) {
  const SweepFile& f = plan.file;
  std::string space = "[";
  for (std::size_t i = 0; i < f.space.size(); ++i) {
    const SweepParam& p = f.space[i];
    JsonObject param;
    param.string("key", p.key).string("type", sweepParamTypeName(p.type));
    if (p.type == SweepParamType::Categorical) {
      param.raw("choices", jsonStrings(p.choices));
    } else {
      param.number("low", p.low).number("high", p.high).boolean("log", p.log).number("step", p.step);
    }
    if (!p.whenKey.empty()) param.string("when_key", p.whenKey).raw("when_values", jsonStrings(p.whenValues));
    param.integer("line", p.where.line);
    space += (i ? "," : "") + param.str();
  }
  space += "]";

  JsonObject spec;
  spec.string("name", f.base.name)
      .string("description", f.base.description)
      .string("sweep_file", std::filesystem::absolute(f.path).lexically_normal().string())
      .string("scene", plan.baseConfig.sceneId)
      .string("algorithm", plan.baseConfig.algorithmId)
      .integer("steps", static_cast<long long>(plan.baseConfig.trainerConfig().steps))
      .string("direction", f.maximize ? "maximize" : "minimize")
      .string("objective_source", metricSourceName(f.objective.source))
      .string("objective_column", f.objective.column)
      .string("intermediate_column", f.intermediateColumn)
      .string("sampler", sweepSamplerName(f.sampler))
      .integer("sampler_seed", f.samplerSeed)
      .integer("startup_trials", f.startupTrials)
      .string("pruner", sweepPrunerName(f.pruner))
      .integer("pruner_startup_trials", f.prunerStartupTrials)
      .integer("pruner_warmup_steps", f.prunerWarmupSteps)
      .integer("trials", f.trials)
      .number("timeout", f.timeout)
      .integer("max_retries", f.maxRetries)
      .raw("space", space);
  std::string text = spec.str();
  if (!extraFields.empty()) text = text.substr(0, text.size() - 1) + "," + extraFields + "}";
  return text;
}

}  // namespace dojo::core
