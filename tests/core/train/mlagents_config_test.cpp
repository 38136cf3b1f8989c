// The ML-Agents trainer-config import: every key of the shipped crawler configs value by value,
// defaults, refused and ignored keys with their lines, behaviours, --set after the mapping, the table.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "core/base/atomic_file.h"
#include "core/train/mlagents_config.h"
#include "tests/core/train/test_scene_catalog.h"

namespace dojo::core {
namespace {

using testing::testSceneCatalog;

const std::filesystem::path kCrawlerConfigs = std::filesystem::path(DOJO_SOURCE_DIR) / "resources/configs/crawler";

// A resolved run of the counting test scene with ppo and `nEnvs` agents.
RunConfig baseConfig(int nEnvs = 25) {
  RunConfigSources sources;
  sources.sceneId = "counting";
  sources.algorithmId = "ppo";
  sources.overrides = {{"trainer.n_envs", std::to_string(nEnvs)}};
  return resolveRunConfig(testSceneCatalog(), sources);
}

std::vector<long long> ints(const RunConfig& config, const std::string& key) {
  return std::get<std::vector<long long>>(config.algorithm.value(key));
}
std::string text(const ParamSet& set, const std::string& key) { return std::get<std::string>(set.value(key)); }
bool flag(const ParamSet& set, const std::string& key) { return std::get<bool>(set.value(key)); }
long long integer(const ParamSet& set, const std::string& key) { return std::get<long long>(set.value(key)); }

// Every leaf key of the file below the behaviour ("hyperparameters.batch_size"), with its line.
std::vector<std::pair<std::string, int>> leafKeys(const YAML::Node& node, const std::string& prefix) {
  std::vector<std::pair<std::string, int>> keys;
  for (const auto& item : node) {
    const std::string key = prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
    if (item.second.IsMap())
      for (auto& leaf : leafKeys(item.second, key)) keys.push_back(leaf);
    else
      keys.emplace_back(key, item.first.Mark().line + 1);
  }
  return keys;
}

// The rows for an ML-Agents key.
std::vector<MlAgentsMapping> rowsOf(const MlAgentsImport& import, const std::string& key) {
  std::vector<MlAgentsMapping> rows;
  for (const auto& row : import.rows)
    if (row.mlagentsKey == key) rows.push_back(row);
  return rows;
}

// Every key of a shipped file has a row at its own line; nothing is ignored.
void expectEveryKeyMapped(const std::filesystem::path& file, const MlAgentsImport& import) {
  const YAML::Node root = YAML::Load(readWholeFile(file));
  const auto keys = leafKeys(root["behaviors"]["Crawler"], "");
  ASSERT_GE(keys.size(), 16u);
  for (const auto& [key, line] : keys) {
    const auto rows = rowsOf(import, key);
    ASSERT_FALSE(rows.empty()) << key << " of " << file;
    for (const auto& row : rows) {
      EXPECT_EQ(row.where.line, line) << key;
      EXPECT_EQ(row.where.file, file.string());
      EXPECT_EQ(row.where.key, "behaviors.Crawler." + key);
      EXPECT_EQ(row.mlagentsValue.rfind("(default)", 0), std::string::npos) << key;
    }
  }
  EXPECT_TRUE(import.ignored.empty());
}

TEST(MlAgentsConfig, CrawlerConfigMapsEveryKeyValueByValue) {
  RunConfig config = baseConfig(25);
  const auto file = kCrawlerConfigs / "mlagents_crawler.yaml";
  const MlAgentsImport import = applyMlAgentsFile(config, file, {});
  expectEveryKeyMapped(file, import);
  EXPECT_EQ(import.behaviourName, "Crawler");

  // hyperparameters: the spec §3.4 table with 25 agents.
  EXPECT_EQ(integer(config.algorithm, "n_steps"), 820);  // 820 × 25 = 20,500 ≥ 20,480
  EXPECT_EQ(integer(config.algorithm, "batch_size"), 2050);
  EXPECT_DOUBLE_EQ(config.algorithm.number("learning_rate"), 3e-4);
  EXPECT_EQ(text(config.algorithm, "lr_schedule"), "linear");
  EXPECT_DOUBLE_EQ(config.algorithm.number("lr_floor"), 1e-10);
  EXPECT_DOUBLE_EQ(config.algorithm.number("ent_coef"), 0.005);
  EXPECT_EQ(text(config.algorithm, "ent_coef_schedule"), "linear");
  EXPECT_DOUBLE_EQ(config.algorithm.number("ent_coef_floor"), 1e-5);
  EXPECT_DOUBLE_EQ(config.algorithm.number("clip_range"), 0.2);
  EXPECT_EQ(text(config.algorithm, "clip_range_schedule"), "linear");
  EXPECT_DOUBLE_EQ(config.algorithm.number("clip_range_floor"), 0.1);
  EXPECT_DOUBLE_EQ(config.algorithm.number("gae_lambda"), 0.95);
  EXPECT_EQ(integer(config.algorithm, "n_epochs"), 3);
  // network_settings: 512 × 3, separate actor and critic, observation normalization.
  EXPECT_EQ(ints(config, "net_arch_pi"), (std::vector<long long>{512, 512, 512}));
  EXPECT_EQ(ints(config, "net_arch_vf"), (std::vector<long long>{512, 512, 512}));
  EXPECT_TRUE(flag(config.trainer, "normalize_observation"));
  EXPECT_DOUBLE_EQ(config.trainer.number("clip_obs"), 5.0);
  // reward_signals.extrinsic and the trainer keys.
  EXPECT_DOUBLE_EQ(config.algorithm.number("gamma"), 0.995);
  EXPECT_DOUBLE_EQ(config.reward.number("action"), 1.0);  // strength 1.0 keeps the weights
  EXPECT_EQ(integer(config.trainer, "steps"), 10000000);
  EXPECT_EQ(integer(config.trainer, "log_every"), 30000);
  EXPECT_EQ(integer(config.trainer, "n_envs"), 25);
  EXPECT_EQ(text(config.trainer, "behaviour_name"), "Crawler");
  // What ML-Agents' PPO implies.
  EXPECT_EQ(text(config.algorithm, "activation_fn"), "swish");
  EXPECT_TRUE(flag(config.algorithm, "mlagents_init"));
  EXPECT_DOUBLE_EQ(config.algorithm.number("max_grad_norm"), 0.0);
  EXPECT_DOUBLE_EQ(config.algorithm.number("vf_coef"), 0.5);
  EXPECT_DOUBLE_EQ(config.algorithm.number("log_std_init"), 0.0);
  EXPECT_EQ(config.algorithmId, "ppo");
}

// The seed's runs and its study-2 cycles differ in one key each.
TEST(MlAgentsConfig, SeedVariantsMapTheirKeys) {
  struct Variant {
    const char* file;
    double gamma;
    std::vector<long long> arch;
  };
  const std::vector<Variant> variants = {
      {"mlagents_crawler_seed.yaml", 0.995, {512, 512, 512}},
      {"mlagents_crawler_seed_gamma08.yaml", 0.8, {512, 512, 512}},
      {"mlagents_crawler_seed_1layer.yaml", 0.995, {512, 512}},  // max(1, 2) layers
      {"mlagents_crawler_seed_32units.yaml", 0.995, {32, 32, 32}},
  };
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.file);
    RunConfig config = baseConfig(25);
    const auto file = kCrawlerConfigs / v.file;
    const MlAgentsImport import = applyMlAgentsFile(config, file, {});
    expectEveryKeyMapped(file, import);
    EXPECT_EQ(integer(config.trainer, "steps"), 5000000);
    EXPECT_DOUBLE_EQ(config.algorithm.number("gamma"), v.gamma);
    EXPECT_EQ(ints(config, "net_arch_pi"), v.arch);
    EXPECT_EQ(ints(config, "net_arch_vf"), v.arch);
    EXPECT_EQ(integer(config.algorithm, "n_steps"), 820);
    EXPECT_EQ(integer(config.algorithm, "batch_size"), 2050);
  }
  // The earlier LinearEncoder's exact count, on request.
  RunConfig exact = baseConfig(25);
  MlAgentsImportOptions options;
  options.layerRule = MlAgentsLayerRule::Exact;
  applyMlAgentsFile(exact, kCrawlerConfigs / "mlagents_crawler_seed_1layer.yaml", options);
  EXPECT_EQ(ints(exact, "net_arch_pi"), (std::vector<long long>{512}));
}

TEST(MlAgentsConfig, NumLayersSemantics) {
  EXPECT_EQ(mlAgentsHiddenLayers(1, MlAgentsLayerRule::AtLeastTwo), 2);
  EXPECT_EQ(mlAgentsHiddenLayers(2, MlAgentsLayerRule::AtLeastTwo), 2);
  EXPECT_EQ(mlAgentsHiddenLayers(3, MlAgentsLayerRule::AtLeastTwo), 3);
  EXPECT_EQ(mlAgentsHiddenLayers(1, MlAgentsLayerRule::Exact), 1);
  EXPECT_EQ(mlAgentsHiddenLayers(3, MlAgentsLayerRule::Exact), 3);
}

// The rollout split follows n_envs: 8 agents take 2560 steps each and keep 10 minibatches.
TEST(MlAgentsConfig, BufferSizeIsSplitOverTheAgents) {
  RunConfig config = baseConfig(8);
  applyMlAgentsFile(config, kCrawlerConfigs / "mlagents_crawler.yaml", {});
  EXPECT_EQ(integer(config.algorithm, "n_steps"), 2560);
  EXPECT_EQ(integer(config.algorithm, "batch_size"), 2048);
}

// Keys the file leaves out take ML-Agents' defaults, shown as such.
TEST(MlAgentsConfig, MissingKeysTakeMlAgentsDefaults) {
  RunConfig config = baseConfig(4);
  const MlAgentsImport import =
      applyMlAgentsText(config, "behaviors:\n  Walker:\n    trainer_type: ppo\n", "w.yaml", {});
  EXPECT_EQ(integer(config.algorithm, "n_steps"), 2560);     // 10240 / 4
  EXPECT_EQ(integer(config.algorithm, "batch_size"), 1024);  // 10 minibatches
  EXPECT_EQ(ints(config, "net_arch_pi"), (std::vector<long long>{128, 128}));
  EXPECT_DOUBLE_EQ(config.algorithm.number("gamma"), 0.99);
  EXPECT_EQ(integer(config.trainer, "steps"), 500000);
  EXPECT_FALSE(flag(config.trainer, "normalize_observation"));
  EXPECT_EQ(text(config.algorithm, "clip_range_schedule"), "linear");
  const auto rows = rowsOf(import, "hyperparameters.buffer_size");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows.front().mlagentsValue, "(default) 10240");
  EXPECT_EQ(rows.front().where.line, 0);
  EXPECT_EQ(text(config.trainer, "behaviour_name"), "Walker");
}

// β and ε schedules follow an explicit learning_rate_schedule, as ML-Agents' settings do.
TEST(MlAgentsConfig, BetaAndEpsilonSchedulesFollowTheLearningRate) {
  RunConfig config = baseConfig(1);
  applyMlAgentsText(config,
                    "behaviors:\n  B:\n    hyperparameters:\n      learning_rate_schedule: constant\n"
                    "      epsilon_schedule: linear\n",
                    "b.yaml", {});
  EXPECT_EQ(text(config.algorithm, "lr_schedule"), "constant");
  EXPECT_EQ(text(config.algorithm, "ent_coef_schedule"), "constant");
  EXPECT_EQ(text(config.algorithm, "clip_range_schedule"), "linear");
}

TEST(MlAgentsConfig, StrengthScalesEveryRewardWeight) {
  RunConfig config = baseConfig(1);
  const double action = config.reward.number("action"), one = config.reward.number("one");
  applyMlAgentsText(config, "behaviors:\n  B:\n    reward_signals:\n      extrinsic: {gamma: 0.9, strength: 2.5}\n",
                    "s.yaml", {});
  EXPECT_DOUBLE_EQ(config.reward.number("action"), 2.5 * action);
  EXPECT_DOUBLE_EQ(config.reward.number("one"), 2.5 * one);
  EXPECT_DOUBLE_EQ(config.algorithm.number("gamma"), 0.9);
}

// The error's location: the file, the 1-based line of the key, and its full path.
void expectRefused(const std::string& yaml, int line, const std::string& key, const std::string& words,
                   const MlAgentsImportOptions& options = {}) {
  RunConfig config = baseConfig(2);
  const RunConfig before = config;
  try {
    applyMlAgentsText(config, yaml, "bad.yaml", options);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.yaml") << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().key, key) << e.what();
    EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
  }
  EXPECT_EQ(config.toYaml(), before.toYaml());  // nothing changed
}

TEST(MlAgentsConfig, UnknownKeysAreRefusedWithLineAndKey) {
  expectRefused("behaviors:\n  C:\n    hyperparameters:\n      batch_size: 64\n      learning_rat: 0.1\n", 5,
                "behaviors.C.hyperparameters.learning_rat", "did you mean 'learning_rate'");
  expectRefused("behaviors:\n  C:\n    max_step: 10\n", 3, "behaviors.C.max_step", "unknown ML-Agents key");
  expectRefused("behavior:\n  C: {}\n", 1, "behavior", "did you mean 'behaviors'");
  expectRefused("behaviors:\n  C:\n    reward_signals:\n      extrinsic:\n        gama: 0.9\n", 5,
                "behaviors.C.reward_signals.extrinsic.gama", "did you mean 'gamma'");
  // Unknown keys stay errors when unsupported ones are ignored.
  MlAgentsImportOptions ignoring;
  ignoring.ignoreUnsupported = true;
  expectRefused("behaviors:\n  C:\n    max_step: 10\n", 3, "behaviors.C.max_step", "unknown ML-Agents key", ignoring);
}

TEST(MlAgentsConfig, BadValuesAreRefusedAtTheirLine) {
  expectRefused("behaviors:\n  C:\n    reward_signals:\n      extrinsic:\n        gamma: 1.5\n", 5,
                "behaviors.C.reward_signals.extrinsic.gamma", "1");
  expectRefused("behaviors:\n  C:\n    network_settings:\n      hidden_units: wide\n", 4,
                "behaviors.C.network_settings.hidden_units", "expected a number");
  expectRefused("behaviors:\n  C:\n    max_steps: 1.5\n", 3, "behaviors.C.max_steps", "expected an integer");
  expectRefused("behaviors:\n  C:\n    hyperparameters:\n      learning_rate_schedule: cosine\n", 4,
                "behaviors.C.hyperparameters.learning_rate_schedule", "expected linear or constant");
  expectRefused("behaviors:\n  C:\n    trainer_type: sac\n", 3, "behaviors.C.trainer_type", "only ppo");
  expectRefused("behaviors:\n  C:\n    max_steps: 10\n    max_steps: 20\n", 4, "behaviors.C.max_steps", "");
  expectRefused("behaviors:\n  C:\n    reward_signals:\n      curiosity: {strength: 0.1}\n", 3,
                "behaviors.C.reward_signals", "no extrinsic reward signal",
                MlAgentsImportOptions{.ignoreUnsupported = true});
}

TEST(MlAgentsConfig, UnsupportedKeysAreRefusedOrListedAsIgnored) {
  const std::string yaml =
      "behaviors:\n  C:\n    network_settings:\n      memory: {memory_size: 128}\n      hidden_units: 64\n"
      "    self_play: {window: 10}\nenv_settings:\n  seed: 7\n  num_envs: 4\n";
  // The behaviour's own keys are checked before its groups: self_play is the first refused.
  expectRefused(yaml, 6, "behaviors.C.self_play", "--mlagents-ignore-unsupported");
  expectRefused("behaviors:\n  C:\n    network_settings:\n      memory: {memory_size: 128}\n", 4,
                "behaviors.C.network_settings.memory", "not supported: recurrent");
  RunConfig config = baseConfig(2);
  MlAgentsImportOptions options;
  options.ignoreUnsupported = true;
  const MlAgentsImport import = applyMlAgentsText(config, yaml, "u.yaml", options);
  ASSERT_EQ(import.ignored.size(), 3u);
  EXPECT_EQ(import.ignored[0].where.key, "behaviors.C.self_play");
  EXPECT_EQ(import.ignored[0].where.line, 6);
  EXPECT_EQ(import.ignored[1].where.key, "behaviors.C.network_settings.memory");
  EXPECT_EQ(import.ignored[1].where.line, 4);
  EXPECT_EQ(import.ignored[2].where.key, "env_settings.num_envs");
  EXPECT_EQ(ints(config, "net_arch_pi"), (std::vector<long long>{64, 64}));
  EXPECT_EQ(integer(config.trainer, "seed"), 7);
  const std::string table = formatMlAgentsMapping(import);
  EXPECT_NE(table.find("ignored: u.yaml:4:7: behaviors.C.network_settings.memory: recurrent"), std::string::npos)
      << table;
}

TEST(MlAgentsConfig, SeveralBehavioursNeedAChoice) {
  const std::string yaml = "behaviors:\n  Left: {max_steps: 100}\n  Right: {max_steps: 200}\n";
  expectRefused(yaml, 1, "behaviors", "several behaviours (Left, Right): pick one with --behavior NAME");
  RunConfig config = baseConfig(1);
  MlAgentsImportOptions options;
  options.behaviour = "Right";
  const MlAgentsImport import = applyMlAgentsText(config, yaml, "two.yaml", options);
  EXPECT_EQ(import.behaviourName, "Right");
  EXPECT_EQ(integer(config.trainer, "steps"), 200);
  EXPECT_EQ(text(config.trainer, "behaviour_name"), "Right");
  options.behaviour = "Rigth";
  RunConfig other = baseConfig(1);
  try {
    applyMlAgentsText(other, yaml, "two.yaml", options);
    ADD_FAILURE() << "accepted an unknown behaviour";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "--behavior");
    EXPECT_NE(e.message().find("did you mean 'Right'"), std::string::npos) << e.what();
  }
}

TEST(MlAgentsConfig, PrintsTheMappingAsATable) {
  RunConfig config = baseConfig(25);
  const MlAgentsImport import = applyMlAgentsFile(config, kCrawlerConfigs / "mlagents_crawler.yaml", {});
  const std::string table = formatMlAgentsMapping(import);
  EXPECT_NE(table.find("behaviour Crawler"), std::string::npos) << table;
  for (const char* part : {"hyperparameters.buffer_size", "20480", "algorithm.n_steps", "820",
                           "network_settings.num_layers", "algorithm.net_arch_pi", "[512, 512, 512]",
                           "reward_signals.extrinsic.gamma", "algorithm.gamma", "0.995", "(ML-Agents PPO)", "swish"})
    EXPECT_NE(table.find(part), std::string::npos) << part;
  // One line per row, each "key = value -> key = value".
  std::size_t lines = 0;
  for (std::size_t at = table.find('\n'); at != std::string::npos; at = table.find('\n', at + 1)) ++lines;
  EXPECT_EQ(lines, import.rows.size() + 2);  // title and header
  EXPECT_NE(table.find("hyperparameters.buffer_size"), std::string::npos);
  const auto line = table.substr(table.find("  hyperparameters.buffer_size"));
  const auto end = line.find('\n');
  const std::string row = line.substr(0, end);
  EXPECT_LT(row.find(" = 20480"), row.find(" -> algorithm.n_steps"));
  EXPECT_LT(row.find(" -> algorithm.n_steps"), row.find(" = 820"));
}

// The whole resolution: preset/defaults, the mapping, then --set overrides win.
TEST(MlAgentsConfig, OverridesApplyAfterTheMapping) {
  RunConfigSources sources;
  sources.sceneId = "counting";
  sources.overrides = {{"n_envs", "25"}, {"algorithm.gamma", "0.9"}, {"trainer.steps", "64", "--steps"}};
  MlAgentsImport import;
  const RunConfig config =
      resolveMlAgentsRunConfig(testSceneCatalog(), sources, kCrawlerConfigs / "mlagents_crawler.yaml", {}, import);
  EXPECT_EQ(config.algorithmId, "ppo");
  EXPECT_DOUBLE_EQ(config.algorithm.number("gamma"), 0.9);
  EXPECT_EQ(integer(config.trainer, "steps"), 64);
  EXPECT_EQ(integer(config.algorithm, "n_steps"), 820);  // from n_envs 25, given by --set
  EXPECT_DOUBLE_EQ(config.algorithm.number("learning_rate"), 3e-4);

  sources.algorithmId = "sac";
  EXPECT_THROW(
      resolveMlAgentsRunConfig(testSceneCatalog(), sources, kCrawlerConfigs / "mlagents_crawler.yaml", {}, import),
      InputError);
  sources.algorithmId.clear();
  EXPECT_THROW(resolveMlAgentsRunConfig(testSceneCatalog(), sources, kCrawlerConfigs / "missing.yaml", {}, import),
               InputError);
}

}  // namespace
}  // namespace dojo::core
