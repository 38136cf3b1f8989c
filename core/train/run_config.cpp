#include "core/train/run_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "core/base/atomic_file.h"
#include "core/base/text_match.h"
#include "core/env/env_factory.h"
#include "core/params/yaml_load.h"
#include "core/rl/common/algorithm.h"
#include "core/train/encoder_observation.h"
#include "core/train/eval_scene_overrides.h"
#include "core/train/run_size_limits.h"

namespace dojo::core {
namespace {

InputLocation locate(const YAML::Node& node, const std::string& file, const std::string& key) {
  InputLocation where{file, 0, 0, key};
  if (node.IsDefined() && node.Mark().line >= 0) {
    where.line = node.Mark().line + 1;
    where.column = node.Mark().column + 1;
  }
  return where;
}

std::string joined(const std::vector<std::string>& words, const std::string& separator = ", ") {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

// One run YAML document split into its parts, with its structure (not yet its values) checked.
struct RunDocument {  // NOLINT(bugprone-exception-escape): as SceneDescription (core/sim/scene_file.h)
  std::string file;
  YAML::Node sceneId, sceneParams, algorithmId, algorithmParams, rewardWeights, trainer;
};

// Checks that `node` is a mapping whose keys are all in `allowed`; returns nothing, throws on the first bad key.
void checkMapping(const YAML::Node& node, const std::string& file, const std::string& path,
                  const std::vector<std::string>& allowed, const std::string& what) {
  if (!node.IsMap())
    throw InputError(locate(node, file, path), "expected a mapping with " + what + ": " + joined(allowed));
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string qualified = path.empty() ? key : path + "." + key;
      throw InputError(locate(item.first, file, qualified), "unknown " + std::string(path.empty() ? "section" : "key") +
                                                                didYouMean(key, allowed) +
                                                                "; expected one of: " + joined(allowed));
    }
  }
}

RunDocument parseDocument(const std::string& text, const std::string& file) {
  // Parse the YAML itself; a syntax error carries its own line and column.
  YAML::Node root;
  try {
    root = loadYamlText(text, file);
  } catch (const YAML::Exception& e) {
    InputLocation where{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0, ""};
    throw InputError(where, "invalid YAML: " + e.msg);
  }
  RunDocument doc;
  doc.file = file;
  if (!root.IsDefined() || root.IsNull()) return doc;

  // Then the section structure: scene {id, params}, algorithm {id, params}, reward {weights}, trainer {...}.
  checkMapping(root, file, "", RunConfig::sectionNames(), "sections");
  auto sectionNode = [&](const char* name, const std::vector<std::string>& keys) {
    YAML::Node node = root[name];
    if (!node.IsDefined() || node.IsNull()) return YAML::Node();
    if (!keys.empty()) checkMapping(node, file, name, keys, "keys");
    return node;
  };
  if (YAML::Node scene = sectionNode("scene", {"id", "params"})) {
    doc.sceneId = scene["id"];
    doc.sceneParams = scene["params"];
  }
  if (YAML::Node algorithm = sectionNode("algorithm", {"id", "params"})) {
    doc.algorithmId = algorithm["id"];
    doc.algorithmParams = algorithm["params"];
  }
  if (YAML::Node reward = sectionNode("reward", {"weights"})) doc.rewardWeights = reward["weights"];
  doc.trainer = sectionNode("trainer", {});
  for (const auto& [node, key] : {std::pair{&doc.sceneId, "scene.id"}, std::pair{&doc.algorithmId, "algorithm.id"}})
    if (node->IsDefined() && !node->IsNull() && !node->IsScalar())
      throw InputError(locate(*node, file, key), "expected an id such as 'cartpole'");
  return doc;
}

RunDocument loadDocument(const std::filesystem::path& path) {
  std::string text;
  try {
    text = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError({path.string()}, std::filesystem::exists(path) ? "cannot read file" : "no such file");
  }
  return parseDocument(text, path.string());
}

bool present(const YAML::Node& node) { return node.IsDefined() && !node.IsNull(); }

// Splits an override key into section and key; accepts the YAML paths scene.params.x and reward.weights.x too.
std::pair<std::string, std::string> splitQualified(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return {"", key};
  std::string section = key.substr(0, dot);
  std::string rest = key.substr(dot + 1);
  for (const char* infix : {"params.", "weights."})
    if (rest.rfind(infix, 0) == 0 && rest.size() > std::string(infix).size())
      rest = rest.substr(std::string(infix).size());
  return {section, rest};
}

// Spaces of each behaviour of a scene, found by creating it once.
struct SceneProbe {
  std::vector<RewardTermSpec> terms;
  std::vector<std::pair<Space, Space>> spaces;  // observation, action per behaviour
};

SceneProbe probeScene(const SceneEntry& scene, const ParamSet& params) {
  SceneProbe probe;
  if (scene.create) {
    // Through the pipeline's single-env path, so the spaces are the preprocessed ones.
    const auto env = makeEnv(scene, params);
    probe.terms = env->rewardTerms();
    probe.spaces.emplace_back(env->observationSpace(), env->actionSpace());
    return probe;
  }
  // Scenes that build their own batch env: the union of their behaviours' terms.
  const auto env = scene.createBatch(params, 1);
  for (int b = 0; b < env->numBehaviours(); ++b) {
    const BehaviourInfo& info = env->behaviour(b);
    for (const auto& term : info.rewardTerms) {
      const bool known =
          std::any_of(probe.terms.begin(), probe.terms.end(), [&](const auto& t) { return t.key == term.key; });
      if (!known) probe.terms.push_back(term);
    }
    probe.spaces.emplace_back(info.observationSpace, info.actionSpace);
  }
  return probe;
}

// The location of an override in error messages: "--set algorithm.learning_rate".
InputLocation overrideWhere(const ConfigOverride& o) {
  return {"", 0, 0, o.flag == "--set" ? "--set " + o.key : o.flag};
}

// An id chosen by flag, override or file, with where it came from.
struct ChosenId {
  std::string id;
  InputLocation where;
};

ChosenId chooseId(const std::string& flagValue, const char* flag, const std::vector<ConfigOverride>& overrides,
                  const char* qualified, const RunDocument& doc, const YAML::Node& fileNode) {
  ChosenId chosen;
  if (present(fileNode)) chosen = {fileNode.Scalar(), locate(fileNode, doc.file, qualified)};
  for (const auto& o : overrides)
    if (o.key == qualified) chosen = {o.value, overrideWhere(o)};
  if (!flagValue.empty()) chosen = {flagValue, {"", 0, 0, flag}};
  return chosen;
}

// The hint after "cannot act": a bounded Box can be cut into pads for the discrete learners.
std::string discretizeHint(const Space& action, const ActionDiscretization& discretization) {
  if (action.kind != Space::Kind::Box || discretization.active() || !action.low.allFinite() || !action.high.allFinite())
    return "";
  return "; discrete learners can act on the Box through trainer.discretize_pads (2 to 33)";
}

}  // namespace

ConfigOverride parseOverride(const std::string& text, const std::string& flag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({"", 0, 0, flag + " " + text}, "expected key=value, such as algorithm.learning_rate=3e-4");
  return {text.substr(0, eq), text.substr(eq + 1), flag};
}

const std::vector<std::string>& RunConfig::sectionNames() {
  static const std::vector<std::string> names = {"scene", "algorithm", "reward", "trainer"};
  return names;
}

ParamSet& RunConfig::section(const std::string& name, const InputLocation& where) {
  return const_cast<ParamSet&>(static_cast<const RunConfig&>(*this).section(name, where));
}

const ParamSet& RunConfig::section(const std::string& name, const InputLocation& where) const {
  if (name == "scene") return scene;
  if (name == "algorithm") return algorithm;
  if (name == "reward") return reward;
  if (name == "trainer") return trainer;
  throw InputError(where, "unknown section '" + name + "'" + didYouMean(name, sectionNames()) +
                              "; expected one of: " + joined(sectionNames()));
}

std::string RunConfig::toYaml() const {
  // Build the four sections in file order; empty parameter lists are written as {}.
  auto mapping = [](const ParamSet& set) {
    YAML::Node node(YAML::NodeType::Map);
    set.writeYaml(node);
    return node;
  };
  YAML::Node root(YAML::NodeType::Map);
  root["scene"]["id"] = sceneId;
  root["scene"]["params"] = mapping(scene);
  root["algorithm"]["id"] = algorithmId;
  root["algorithm"]["params"] = mapping(algorithm);
  root["reward"]["weights"] = mapping(reward);
  root["trainer"] = mapping(trainer);
  YAML::Emitter out;
  out << root;
  return std::string("# Resolved run config: every key of every section, as used by the run.\n") + out.c_str() + "\n";
}

std::pair<std::string, std::string> qualifyKey(const RunConfig& config, const std::string& key,
                                               const InputLocation& where, const std::vector<std::string>& sections) {
  const std::vector<std::string>& allowed = sections.empty() ? RunConfig::sectionNames() : sections;
  auto [section, bare] = splitQualified(key);
  // A dotted key of its own (trainer's curriculum.window) is a bare key, not a section and key.
  if (!section.empty() && std::find(allowed.begin(), allowed.end(), section) == allowed.end() &&
      std::any_of(allowed.begin(), allowed.end(),
                  [&](const std::string& name) { return config.section(name).has(key); })) {
    section.clear();
    bare = key;
  }

  // A qualified key names its section, which must be one of the allowed ones.
  if (!section.empty()) {
    if (std::find(allowed.begin(), allowed.end(), section) == allowed.end())
      throw InputError(where, "unknown section '" + section + "'" + didYouMean(section, allowed) +
                                  "; expected one of: " + joined(allowed));
    const ParamSet& set = config.section(section, where);
    if (!set.has(bare))
      throw InputError(where, "unknown parameter '" + bare + "' of section " + section + didYouMean(bare, set.keys()));
    return {section, bare};
  }

  // A bare key must occur in exactly one section.
  std::vector<std::string> candidates, everything;
  for (const auto& name : allowed) {
    const ParamSet& set = config.section(name);
    if (set.has(bare)) candidates.push_back(name + "." + bare);
    for (const auto& k : set.keys()) {
      everything.push_back(k);
      everything.push_back(name + "." + k);
    }
  }
  if (candidates.empty()) throw InputError(where, "unknown parameter '" + bare + "'" + didYouMean(bare, everything));
  if (candidates.size() > 1)
    throw InputError(where, "ambiguous key '" + bare + "': qualify it as one of " + joined(candidates));
  return splitQualified(candidates.front());
}

void applyOverride(RunConfig& config, const ConfigOverride& o, const std::vector<std::string>& sections) {
  const InputLocation where = overrideWhere(o);
  // scene.id and algorithm.id are chosen before parameters are known; they are handled by the resolver.
  if (o.key == "scene.id" || o.key == "algorithm.id") return;
  const auto [section, key] = qualifyKey(config, o.key, where, sections);
  config.section(section).setFromText(key, o.value, where);
}

std::vector<RewardTermSpec> sceneRewardTerms(const SceneEntry& scene, const ParamSet& params) {
  return probeScene(scene, params).terms;
}

RunConfig resolveRunConfig(const Catalog& catalog, const RunConfigSources& sources) {
  // The user's document (file or text), structure-checked before anything else.
  RunDocument doc;
  if (sources.text)
    doc = parseDocument(*sources.text, sources.textName);
  else if (!sources.file.empty())
    doc = loadDocument(sources.file);

  // The scene id: --scene, else --set scene.id, else the file's scene.id.
  RunConfig config;
  const ChosenId sceneChoice = chooseId(sources.sceneId, "--scene", sources.overrides, "scene.id", doc, doc.sceneId);
  if (sceneChoice.id.empty())
    throw InputError({doc.file, 0, 0, "scene.id"},
                     "no scene given: pass --scene ID or set scene.id in the config file");
  const SceneEntry& scene = catalog.scene(sceneChoice.id, sceneChoice.where);
  config.sceneId = scene.id;

  // The algorithm id: --algo, else --set algorithm.id, else the file's, else the scene's default.
  ChosenId algoChoice =
      chooseId(sources.algorithmId, "--algo", sources.overrides, "algorithm.id", doc, doc.algorithmId);
  if (algoChoice.id.empty()) algoChoice = {scene.defaultAlgorithm, {doc.file, 0, 0, "algorithm.id"}};
  if (algoChoice.id.empty())
    throw InputError({doc.file, 0, 0, "algorithm.id"}, "no algorithm given and scene '" + scene.id +
                                                           "' has no default: pass --algo ID or set algorithm.id");
  const rl::AlgorithmEntry& algorithm = catalog.algorithm(algoChoice.id, algoChoice.where);
  config.algorithmId = algorithm.id;

  // The preset for this scene and algorithm, when the folder has one.
  RunDocument preset;
  if (!sources.presetDir.empty()) {
    const auto presetPath = sources.presetDir / scene.id / (algorithm.id + ".yaml");
    if (std::filesystem::exists(presetPath)) preset = loadDocument(presetPath);
  }

  // Each section: spec defaults, then the preset, then the user's document.
  auto layer = [](ParamSet& set, const RunDocument& from, const YAML::Node& node, const std::string& prefix) {
    if (present(node)) set.setFromYaml(node, from.file, prefix);
  };
  config.scene = ParamSet(scene.paramSpecs ? scene.paramSpecs() : std::vector<ParamSpec>{});
  layer(config.scene, preset, preset.sceneParams, "scene.params.");
  layer(config.scene, doc, doc.sceneParams, "scene.params.");

  // A scene's own cross-key check names only the key; point it at the document's line when it is there.
  SceneProbe probe;
  try {
    probe = probeScene(scene, config.scene);
  } catch (const InputError& e) {
    const std::string prefix = "scene.params.";
    const std::string& key = e.where().key;
    if (!e.where().file.empty() || key.rfind(prefix, 0) != 0) throw;
    const std::string bare = key.substr(prefix.size());
    for (const RunDocument* from : {&doc, &preset})
      if (present(from->sceneParams) && present(from->sceneParams[bare]))
        throw InputError(locate(from->sceneParams[bare], from->file, key), e.message());
    throw;
  }
  config.reward = ParamSet(rewardWeightSpecs(probe.terms));
  layer(config.reward, preset, preset.rewardWeights, "reward.weights.");
  layer(config.reward, doc, doc.rewardWeights, "reward.weights.");

  config.algorithm = ParamSet(algorithm.paramSpecs ? algorithm.paramSpecs() : std::vector<ParamSpec>{});
  layer(config.algorithm, preset, preset.algorithmParams, "algorithm.params.");
  layer(config.algorithm, doc, doc.algorithmParams, "algorithm.params.");

  config.trainer = ParamSet(paramSpecsOf<TrainerConfig>());
  layer(config.trainer, preset, preset.trainer, "trainer.");
  layer(config.trainer, doc, doc.trainer, "trainer.");

  // Command-line overrides last, in the order given.
  for (const auto& o : sources.overrides) applyOverride(config, o);

  // A curriculum needs a scene that declares one; the error names where it was switched on.
  if (config.trainerConfig().curriculum.enabled && scene.curriculum.empty()) {
    const char* key = "trainer.curriculum.enabled";
    InputLocation where{doc.file, 0, 0, key};
    if (present(doc.trainer) && present(doc.trainer["curriculum.enabled"]))
      where = locate(doc.trainer["curriculum.enabled"], doc.file, key);
    for (const auto& o : sources.overrides)
      if (o.key == key || o.key == "curriculum.enabled") where = overrideWhere(o);
    throw InputError(where, "scene '" + scene.id + "' declares no curriculum parameters; set it to false");
  }

  // The evaluation's scene parameters must be valid scene parameters; errors name where they were set.
  {
    InputLocation where{doc.file, 0, 0, "trainer.eval_set"};
    if (present(doc.trainer) && present(doc.trainer["eval_set"]))
      where = locate(doc.trainer["eval_set"], doc.file, "trainer.eval_set");
    for (const auto& o : sources.overrides)
      if (o.key == "trainer.eval_set" || o.key == "eval_set") where = {"", 0, 0, "--set " + o.key};
    validateEvalSceneOverrides(config, where);
  }

  // The algorithm must be able to act in every behaviour's spaces: the observations as `observation:
  // encoder` makes them (which also checks the encoder file now, before anything is written), the
  // discretized actions when the run discretizes them (a bad discretization is reported where it was set).
  const ActionDiscretization discretization = config.trainerConfig().actionDiscretization;
  // Errors of these checks name only a key ("trainer.encoder_file", see also run_size_limits.h); they
  // are reported where the setting was written: the last --set of it, else the file's line, else the preset's.
  auto whereWritten = [&](const std::string& key) {
    const auto dot = key.find('.');
    const std::string section = key.substr(0, dot), bare = key.substr(dot + 1);
    InputLocation where{doc.file, 0, 0, key};
    if (section == "scene") {
      if (present(doc.sceneParams)) where = locate(doc.sceneParams, doc.file, key);
      return where;
    }
    const char* infix = section == "algorithm" ? "params." : "";
    for (const RunDocument* from : {&preset, &doc}) {
      const YAML::Node& node = section == "algorithm" ? from->algorithmParams : from->trainer;
      if (present(node) && present(node[bare])) where = locate(node[bare], from->file, section + "." + infix + bare);
    }
    for (const auto& o : sources.overrides)
      if (o.key == key || o.key == bare) where = overrideWhere(o);
    return where;
  };
  std::vector<std::pair<Space, Space>> observed;
  try {
    observed = observedSpaces(config.trainerConfig().observation, scene, probe.spaces);
    checkRunSizeLimits(config, observed);
  } catch (const InputError& e) {
    if (!e.where().file.empty() || e.where().key.find('.') == std::string::npos) throw;
    throw InputError(whereWritten(e.where().key), e.message());
  }
  if (algorithm.supports)
    for (const auto& [observation, sceneAction] : observed) {
      Space action;
      try {
        action = discretizedSpace(sceneAction, discretization);
      } catch (const InputError& error) {
        const char* key = "trainer.discretize_pads";
        InputLocation where{doc.file, 0, 0, key};
        if (present(doc.trainer) && present(doc.trainer["discretize_pads"]))
          where = locate(doc.trainer["discretize_pads"], doc.file, key);
        for (const auto& o : sources.overrides)
          if (o.key == key || o.key == "discretize_pads") where = overrideWhere(o);
        throw InputError(where, error.message());
      }
      if (!algorithm.supports(observation, action))
        throw InputError(algoChoice.where, "algorithm '" + algorithm.id + "' cannot act in scene '" + scene.id +
                                               "' (observations " + observation.describe() + ", actions " +
                                               action.describe() + ")" + discretizeHint(action, discretization));
    }
  return config;
}

RunConfig resolveSceneConfig(const Catalog& catalog, const std::string& sceneId, const InputLocation& sceneWhere,
                             const std::vector<ConfigOverride>& overrides) {
  // Defaults of the scene and its reward terms, then the overrides of those two sections.
  const SceneEntry& scene = catalog.scene(sceneId, sceneWhere);
  RunConfig config;
  config.sceneId = scene.id;
  config.scene = ParamSet(scene.paramSpecs ? scene.paramSpecs() : std::vector<ParamSpec>{});
  config.reward = ParamSet(rewardWeightSpecs(sceneRewardTerms(scene, config.scene)));
  for (const auto& o : overrides) {
    if (o.key == "scene.id") continue;
    applyOverride(config, o, {"scene", "reward"});
  }
  return config;
}

}  // namespace dojo::core
