#pragma once
// ML-Agents trainer configs (config/ppo/<Env>.yaml): read one behaviour's settings and map every key
// onto a RoboDojo run config (algorithm ppo, trainer, reward), as the crawler spec's table says.

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// How ML-Agents' network_settings.num_layers becomes a count of hidden layers.
enum class MlAgentsLayerRule {
  AtLeastTwo,  ///< the newer LinearEncoder: first layer, num_layers − 2 middle ones, a last one (1 → 2)
  Exact        ///< the earlier LinearEncoder: first layer and num_layers − 1 more (1 → 1)
};

/// The YAML/flag names of MlAgentsLayerRule ("at_least_two", "exact").
const std::vector<std::pair<std::string, MlAgentsLayerRule>>& mlAgentsLayerRuleNames();
/// Hidden layers LinearEncoder builds for `numLayers` ≥ 1 under `rule`.
int mlAgentsHiddenLayers(int numLayers, MlAgentsLayerRule rule);

/// Choices of the import that are not in the ML-Agents file.
struct MlAgentsImportOptions {
  /// The behaviour to import (--behavior); empty: the file's only one.
  std::string behaviour;
  /// List keys ML-Agents knows but RoboDojo does not reproduce as ignored instead of refusing them.
  bool ignoreUnsupported = false;
  /// num_layers semantics.
  MlAgentsLayerRule layerRule = MlAgentsLayerRule::AtLeastTwo;
};

/// One row of the mapping: an ML-Agents key (or "(ML-Agents PPO)" for an implied setting) and what it set.
struct MlAgentsMapping {
  /// Key relative to the behaviour ("hyperparameters.batch_size"), "behaviors.<name>" or "env_settings.seed".
  std::string mlagentsKey;
  /// Its value as read ("(default) 0.99" when the file leaves it out and ML-Agents' default applies).
  std::string mlagentsValue;
  /// Our qualified key ("algorithm.n_steps"), or empty when the key sets nothing (a note only).
  std::string ourKey;
  /// Our value, as YAML text.
  std::string ourValue;
  /// How the two relate, when not one to one.
  std::string note;
  /// Where the ML-Agents key is (file, line, column, full key path); line 0 for defaults and implied rows.
  InputLocation where;
};

/// A key of the file that was not reproduced (with --mlagents-ignore-unsupported).
struct MlAgentsIgnored {
  /// File, line and full key path.
  InputLocation where;
  /// Why it is not reproduced.
  std::string reason;
};

/// The result of reading an ML-Agents trainer config.
struct MlAgentsImport {
  /// The file as given.
  std::string file;
  /// The imported behaviour's name (kept as the run's trainer.behaviour_name).
  std::string behaviourName;
  /// Every mapped key (behaviour, trainer_type, hyperparameters, network, reward, trainer keys, env_settings),
  /// then the implied settings.
  std::vector<MlAgentsMapping> rows;
  /// Unsupported keys left out.
  std::vector<MlAgentsIgnored> ignored;
};

/// Reads the ML-Agents YAML `text` (named `file` in errors) with the duplicate-refusing loader and maps
/// the chosen behaviour onto `config` (already resolved: its trainer.n_envs splits buffer_size into
/// n_steps per agent; its reward weights are scaled by the extrinsic strength). Throws InputError
/// naming file, line and key for malformed YAML, unknown keys, wrong types, values out of our ranges,
/// an unsupported key (unless options.ignoreUnsupported) and a missing or ambiguous behaviour.
/// `config` is changed only when the whole import succeeds.
MlAgentsImport applyMlAgentsText(RunConfig& config, const std::string& text, const std::string& file,
                                 const MlAgentsImportOptions& options);

/// applyMlAgentsText on a file's contents; a missing or unreadable file is an InputError.
MlAgentsImport applyMlAgentsFile(RunConfig& config, const std::filesystem::path& file,
                                 const MlAgentsImportOptions& options);

/// Resolves a run from `sources` with algorithm ppo (sources.algorithmId must be empty or "ppo"),
/// applies the ML-Agents file, then applies `sources.overrides` again so --set, --steps and --seed
/// win over the mapping. `import` receives the mapping.
RunConfig resolveMlAgentsRunConfig(const Catalog& catalog, RunConfigSources sources,
                                   const std::filesystem::path& mlagentsFile, const MlAgentsImportOptions& options,
                                   MlAgentsImport& import);

/// The mapping as an aligned text table (a header line, one line per row, then the ignored keys).
std::string formatMlAgentsMapping(const MlAgentsImport& import);

}  // namespace dojo::core
