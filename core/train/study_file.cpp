// Study files: YAML → StudyFile. Only the study's own structure is checked here; the overrides it
// collects are checked against the scenes' and algorithms' ParamSpecs by planStudy.
#include "core/train/study_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "core/base/atomic_file.h"
#include "core/base/text_match.h"
#include "core/params/yaml_fields.h"
#include "core/params/yaml_load.h"

namespace dojo::core {
namespace {

const std::vector<std::string> kTopKeys = {"name",   "description", "base_config", "base",    "seeds",
                                           "jobs",   "use_presets", "axes",        "metrics", "default_metrics",
                                           "spread", "curve"};
const std::vector<std::string> kLevelKeys = {"scene", "algorithm", "config", "set", "seeds"};
const std::vector<std::string> kMetricKeys = {"name", "source", "column"};
const std::vector<std::string> kCurveKeys = {"column", "points", "x", "window"};
const std::vector<std::string> kCurveAxisNames = {"steps", "episodes"};
const std::vector<std::string> kSourceNames = {"summary",
                                               "metrics_final",
                                               "metrics_sum",
                                               "metrics_mean",
                                               "eval_last",
                                               "eval_best",
                                               "metrics_max",
                                               "first_success_wall",
                                               "first_success_step",
                                               "success_length_last",
                                               "success_length_change"};
const std::vector<std::string> kSpreadNames = {"2sigma", "2sem", "1sigma"};

// The reading context: file name, folder and placeholder values.
struct Reader : core::YamlFieldReader {
  std::filesystem::path folder;
  std::filesystem::path resourceDir;

  // A scalar with ${resources} and ${study} expanded.
  std::string scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) throw InputError(at(node, key), "expected a single value");
    return expand(node.Scalar(), at(node, key));
  }

  // A name usable in folder names: letters, digits, '_', '-', '.' (and '/' when `slash`).
  std::string name(const YAML::Node& node, const std::string& key, bool slash = false) const {
    std::string text = node.IsScalar() ? node.Scalar() : std::string();
    const bool ok = !text.empty() && text != "." && text != ".." && std::all_of(text.begin(), text.end(), [&](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || (slash && c == '/');
    });
    if (!ok)
      throw InputError(at(node, key), "'" + text + "' is not a valid name: use letters, digits, '_', '-' and '.'" +
                                          std::string(slash ? " and '/'" : ""));
    return text;
  }

  // Replaces ${resources} and ${study} in a value.
  std::string expand(std::string text, const InputLocation& where) const {
    auto replace = [&](const std::string& token, const std::filesystem::path& with) {
      for (auto pos = text.find(token); pos != std::string::npos; pos = text.find(token, pos + 1)) {
        if (with.empty()) throw InputError(where, token + " is not known here (no resource folder given)");
        text.replace(pos, token.size(), with.string());
      }
    };
    replace("${resources}", resourceDir);
    replace("${study}", folder.empty() ? std::filesystem::path(".") : folder);
    return text;
  }

  // A scalar as YAML text for the resolver; quoted scalars stay quoted, so "a #b" remains a string.
  std::string scalarText(const YAML::Node& node, const std::string& key) const {
    std::string text = expand(node.Scalar(), at(node, key));
    if (node.Tag() != "!") return text;
    YAML::Emitter quoted;
    quoted << YAML::DoubleQuoted << text;
    return quoted.c_str();
  }

  // Every leaf of a mapping as an override "prefix.key"; sequences become flow YAML text.
  void flatten(const YAML::Node& node, const std::string& prefix, const std::string& path,
               std::vector<StudyOverride>& out) const {
    for (const auto& item : node) {
      const std::string key = item.first.Scalar();
      const std::string qualified = prefix.empty() ? key : prefix + "." + key;
      const std::string where = path.empty() ? key : path + "." + key;
      const YAML::Node& value = item.second;
      if (!value.IsDefined() || value.IsNull()) continue;
      if (value.IsMap()) {
        flatten(value, qualified, where, out);
      } else if (value.IsSequence()) {
        YAML::Emitter flow;
        flow << YAML::Flow << value;
        out.push_back({qualified, expand(flow.c_str(), at(value, where)), at(value, where)});
      } else {
        out.push_back({qualified, scalarText(value, where), at(value, where)});
      }
    }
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

// A run config file named by `base_config` or a level's `config`, as overrides located in that file.
std::vector<StudyOverride> configFileOverrides(const Reader& study, const YAML::Node& node, const std::string& key) {
  std::filesystem::path path = study.scalar(node, key);
  if (path.is_relative() && !study.folder.empty()) path = study.folder / path;
  std::string text;
  try {
    text = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError(study.at(node, key), "cannot read run config '" + path.string() + "'");
  }
  Reader file{{path.string()}, path.parent_path(), study.resourceDir};
  const YAML::Node root = loadYaml(text, file.file);
  std::vector<StudyOverride> out;
  if (!root.IsDefined() || root.IsNull()) return out;
  if (!root.IsMap())
    throw InputError(file.at(root, ""),
                     "expected a run config mapping with sections scene, algorithm, reward, trainer");
  file.flatten(root, "", "", out);
  return out;
}

StudyLevel parseLevel(const Reader& r, const YAML::Node& nameNode, const YAML::Node& body, const std::string& path) {
  StudyLevel level;
  level.name = r.name(nameNode, path);
  if (!body.IsDefined() || body.IsNull()) return level;
  r.checkKeys(body, path, kLevelKeys);
  // A run config file (kept apart: it goes under the base), then the ids, then the explicit overrides.
  if (body["config"]) level.configOverrides = configFileOverrides(r, body["config"], path + ".config");
  if (body["seeds"]) level.seedCount = static_cast<int>(r.integer(body["seeds"], path + ".seeds", 1, 100000));
  for (const char* id : {"scene", "algorithm"})
    if (const YAML::Node node = body[id])
      level.overrides.push_back(
          {std::string(id) + ".id", r.scalar(node, path + "." + id), r.at(node, path + "." + id)});
  if (const YAML::Node set = body["set"]) {
    if (!set.IsMap()) throw InputError(r.at(set, path + ".set"), "expected a mapping of parameter: value");
    r.flatten(set, "", path + ".set", level.overrides);
  }
  return level;
}

std::vector<StudyAxis> parseAxes(const Reader& r, const YAML::Node& node) {
  if (!node.IsMap()) throw InputError(r.at(node, "axes"), "expected a mapping of axis name → {level name: level}");
  std::vector<StudyAxis> axes;
  std::set<std::string> axisNames;
  for (const auto& axisItem : node) {
    StudyAxis axis;
    axis.name = r.name(axisItem.first, "axes");
    const std::string path = "axes." + axis.name;
    if (!axisNames.insert(axis.name).second) throw InputError(r.at(axisItem.first, path), "axis given twice");
    if (axis.name == "cell" || axis.name == "n")
      throw InputError(r.at(axisItem.first, path),
                       "'" + axis.name + "' is reserved for a column of the aggregate table");
    if (!axisItem.second.IsMap() || axisItem.second.size() == 0)
      throw InputError(r.at(axisItem.second, path),
                       "expected a mapping of level name → {scene, algorithm, config, set}");
    std::set<std::string> levelNames;
    for (const auto& levelItem : axisItem.second) {
      const std::string levelPath = path + "." + levelItem.first.Scalar();
      axis.levels.push_back(parseLevel(r, levelItem.first, levelItem.second, levelPath));
      if (!levelNames.insert(axis.levels.back().name).second)
        throw InputError(r.at(levelItem.first, levelPath), "level given twice");
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<long long> parseSeeds(const Reader& r, const YAML::Node& node) {
  constexpr long long kMaxSeed = 4611686018427387904LL;  // 2^62, as trainer.seed
  std::vector<long long> seeds;
  if (node.IsScalar()) {
    const long long count = r.integer(node, "seeds", 1, 100000);
    for (long long s = 1; s <= count; ++s) seeds.push_back(s);
    return seeds;
  }
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(r.at(node, "seeds"), "expected a count (3 means seeds 1, 2, 3) or a list of seeds");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const long long seed = r.integer(node[i], "seeds", 0, kMaxSeed);
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
      throw InputError(r.at(node[i], "seeds"), "seed " + std::to_string(seed) + " given twice");
    seeds.push_back(seed);
  }
  return seeds;
}

std::vector<StudyMetric> parseMetrics(const Reader& r, const YAML::Node& node) {
  if (!node.IsSequence()) throw InputError(r.at(node, "metrics"), "expected a list of {name, source, column}");
  std::vector<StudyMetric> metrics;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string path = "metrics[" + std::to_string(i) + "]";
    r.checkKeys(item, path, kMetricKeys);
    StudyMetric metric;
    if (!item["source"])
      throw InputError(r.at(item, path + ".source"), "missing; expected one of: " + core::joinedNames(kSourceNames));
    if (!item["column"])
      throw InputError(r.at(item, path + ".column"), "missing: the summary.json field or CSV column to read");
    const std::string source = r.scalar(item["source"], path + ".source");
    const auto found = std::find(kSourceNames.begin(), kSourceNames.end(), source);
    if (found == kSourceNames.end())
      throw InputError(r.at(item["source"], path + ".source"),
                       "unknown source '" + source + "'" + didYouMean(source, kSourceNames) +
                           "; expected one of: " + core::joinedNames(kSourceNames));
    metric.source = static_cast<MetricSource>(found - kSourceNames.begin());
    metric.column = r.scalar(item["column"], path + ".column");
    metric.name =
        item["name"] ? r.name(item["name"], path + ".name", true) : r.name(item["column"], path + ".column", true);
    metrics.push_back(metric);
  }
  return metrics;
}

}  // namespace

const char* metricSourceName(MetricSource source) { return kSourceNames[static_cast<std::size_t>(source)].c_str(); }

std::vector<StudyMetric> defaultStudyMetrics() {
  return {{"final_eval_return", MetricSource::EvalLast, "mean_return"},
          {"best_eval_return", MetricSource::EvalBest, "mean_return"},
          {"final_train_return", MetricSource::Summary, "final_mean_return"},
          {"episodes", MetricSource::Summary, "episodes"},
          {"steps", MetricSource::Summary, "steps"},
          {"compute_time_s", MetricSource::Summary, "wall_time"}};
}

StudyFile parseStudyText(const std::string& text, const std::string& fileName, const std::filesystem::path& folder,
                         const std::filesystem::path& resourceDir) {
  const Reader r{{fileName}, folder, resourceDir};
  const YAML::Node root = loadYaml(text, fileName);
  StudyFile study;
  study.path = fileName;
  study.name = std::filesystem::path(fileName).stem().string();
  if (!root.IsDefined() || root.IsNull())
    throw InputError({fileName}, "empty study file: expected at least `seeds` and `axes` or `base`");
  r.checkKeys(root, "", kTopKeys);

  // Naming and scheduling.
  if (root["name"]) study.name = r.name(root["name"], "name");
  if (root["description"]) study.description = r.scalar(root["description"], "description");
  if (root["jobs"]) study.jobs = static_cast<int>(r.integer(root["jobs"], "jobs", 0, 1024));
  if (root["use_presets"]) study.usePresets = r.boolean(root["use_presets"], "use_presets");
  if (!root["seeds"])
    throw InputError(r.at(root, "seeds"), "missing: give a count (3 means seeds 1, 2, 3) or a list of seeds");
  study.seeds = parseSeeds(r, root["seeds"]);

  // What every cell starts from: a run config file, then inline run-config sections.
  if (root["base_config"]) study.baseConfig = configFileOverrides(r, root["base_config"], "base_config");
  if (const YAML::Node base = root["base"]; base && !base.IsNull()) {
    r.checkKeys(base, "base", RunConfig::sectionNames());
    r.flatten(base, "", "base", study.base);
  }
  if (root["axes"] && !root["axes"].IsNull()) study.axes = parseAxes(r, root["axes"]);

  // The aggregate: metrics (defaults first unless turned off), spread and curves.
  const bool defaults = root["default_metrics"] ? r.boolean(root["default_metrics"], "default_metrics") : true;
  if (defaults) study.metrics = defaultStudyMetrics();
  if (root["metrics"]) {
    for (auto& metric : parseMetrics(r, root["metrics"])) {
      const bool taken =
          std::any_of(study.metrics.begin(), study.metrics.end(), [&](const auto& m) { return m.name == metric.name; });
      if (taken) throw InputError(r.at(root["metrics"], "metrics"), "metric name '" + metric.name + "' is used twice");
      study.metrics.push_back(metric);
    }
  }
  if (study.metrics.empty())
    throw InputError(r.at(root, "metrics"), "no metrics: list some or leave default_metrics on");
  if (root["spread"]) {
    const std::string spread = r.scalar(root["spread"], "spread");
    const auto found = std::find(kSpreadNames.begin(), kSpreadNames.end(), spread);
    if (found == kSpreadNames.end())
      throw InputError(r.at(root["spread"], "spread"), "unknown spread '" + spread + "'" +
                                                           didYouMean(spread, kSpreadNames) +
                                                           "; expected one of: " + core::joinedNames(kSpreadNames));
    const StudySpread spreads[] = {StudySpread::TwoSigma, StudySpread::TwoSem, StudySpread::OneSigma};
    study.spread = spreads[found - kSpreadNames.begin()];
  }
  if (const YAML::Node curve = root["curve"]) {
    r.checkKeys(curve, "curve", kCurveKeys);
    if (curve["column"]) study.curve.column = r.scalar(curve["column"], "curve.column");
    if (curve["points"]) study.curve.points = static_cast<int>(r.integer(curve["points"], "curve.points", 1, 100000));
    if (curve["window"]) study.curve.window = static_cast<int>(r.integer(curve["window"], "curve.window", 0, 100000));
    if (curve["x"]) {
      const std::string x = r.scalar(curve["x"], "curve.x");
      const auto found = std::find(kCurveAxisNames.begin(), kCurveAxisNames.end(), x);
      if (found == kCurveAxisNames.end())
        throw InputError(r.at(curve["x"], "curve.x"), "unknown axis '" + x + "'" + didYouMean(x, kCurveAxisNames) +
                                                          "; expected one of: " + core::joinedNames(kCurveAxisNames));
      study.curve.x = found == kCurveAxisNames.begin() ? CurveAxis::Steps : CurveAxis::Episodes;
    }
  }
  return study;
}

StudyFile readStudyFile(const std::filesystem::path& path, const std::filesystem::path& resourceDir) {
  std::string text;
  try {
    text = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError({path.string()}, std::filesystem::exists(path) ? "cannot read file" : "no such file");
  }
  return parseStudyText(text, path.string(), path.parent_path(), resourceDir);
}

}  // namespace dojo::core
