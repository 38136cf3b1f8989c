#pragma once
// RunConfig: the one description of a run (scene, algorithm, reward weights, trainer), resolved
// from defaults, the scene's preset, a YAML file and command-line overrides, in that order.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/env/scene_registry.h"
#include "core/params/param_set.h"
#include "core/train/catalog.h"
#include "core/train/trainer_config.h"

namespace dojo::core {

/// One `key=value` override from the command line.
struct ConfigOverride {
  /// The key as given: qualified ("algorithm.learning_rate", "reward.alive") or bare when unambiguous.
  std::string key;
  /// The value text, parsed as YAML for the key's type ("3e-4", "[64, 64]", "true").
  std::string value;
  /// The flag that gave it ("--set", "--steps"), used in error messages.
  std::string flag = "--set";
};

/// Splits "key=value" as given to `flag`; throws InputError naming the flag when there is no '='.
ConfigOverride parseOverride(const std::string& text, const std::string& flag = "--set");

/// Where a run's config comes from; later sources override earlier ones key by key:
/// spec defaults, then the preset <presetDir>/<scene>/<algo>.yaml, then the file, then the overrides.
struct RunConfigSources {
  /// A run YAML file to read (empty: none).
  std::filesystem::path file;
  /// Run YAML text used instead of `file` (configs stored in checkpoints); `textName` names it in errors.
  std::optional<std::string> text;
  /// Name of `text` in error messages.
  std::string textName = "<config>";
  /// Scene id from --scene (empty: take the file's scene.id).
  std::string sceneId;
  /// Algorithm id from --algo (empty: the file's, else the scene's default algorithm).
  std::string algorithmId;
  /// Overrides (--set, --steps, --seed) applied in order after everything else.
  std::vector<ConfigOverride> overrides;
  /// Folder holding presets as <scene>/<algo>.yaml; empty: presets are not used.
  std::filesystem::path presetDir;
};

/// A fully resolved, validated run description: every key of every section has a value.
struct RunConfig {
  /// Registered scene id.
  std::string sceneId;
  /// Registered algorithm id.
  std::string algorithmId;
  /// The scene's parameters (section `scene.params`).
  ParamSet scene;
  /// The algorithm's hyperparameters (section `algorithm.params`).
  ParamSet algorithm;
  /// One weight per reward term of the scene (section `reward.weights`).
  ParamSet reward;
  /// The trainer settings (section `trainer`), specs from TrainerConfig.
  ParamSet trainer;

  /// The section names accepted by section() and in qualified keys, in file order.
  static const std::vector<std::string>& sectionNames();
  /// The ParamSet of a section name ("scene", "algorithm", "reward", "trainer"); throws
  /// InputError at `where` with a "did you mean" for any other name.
  ParamSet& section(const std::string& name, const InputLocation& where = {});
  /// Read-only section(), with the same errors.
  const ParamSet& section(const std::string& name, const InputLocation& where = {}) const;
  /// The trainer section as its config struct.
  TrainerConfig trainerConfig() const { return configFrom<TrainerConfig>(trainer); }
  /// The complete config as YAML text, every key present; resolving it again gives the same config.
  std::string toYaml() const;
};

/// Resolves and validates a run config; throws InputError naming file, line and key on any bad
/// input (malformed YAML, unknown section/key/scene/algorithm, wrong type, out of range, an
/// algorithm that cannot act in the scene's spaces). Scene and algorithm ids are looked up in `catalog`.
RunConfig resolveRunConfig(const Catalog& catalog, const RunConfigSources& sources);

/// Resolves a possibly bare key ("learning_rate") to {section, key} among `sections` (all when
/// empty); a bare key found in several sections is an error listing the qualified candidates.
std::pair<std::string, std::string> qualifyKey(const RunConfig& config, const std::string& key,
                                               const InputLocation& where,
                                               const std::vector<std::string>& sections = {});

/// Applies one override to a resolved config, restricted to `sections` (all when empty).
void applyOverride(RunConfig& config, const ConfigOverride& override, const std::vector<std::string>& sections = {});

/// The reward terms of a scene, found by creating one env with `params`.
std::vector<RewardTermSpec> sceneRewardTerms(const SceneEntry& scene, const ParamSet& params);

/// A config holding only a scene and its reward weights (defaults, then overrides of the sections
/// scene and reward); used where no learner is involved, such as `robodojo rollout --actions`.
/// The scene is looked up in `catalog`.
RunConfig resolveSceneConfig(const Catalog& catalog, const std::string& sceneId, const InputLocation& sceneWhere,
                             const std::vector<ConfigOverride>& overrides);

}  // namespace dojo::core
