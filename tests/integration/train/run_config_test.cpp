// RunConfig: precedence of defaults, preset, file and overrides; --set qualification; errors.
#include "core/train/run_config.h"

#include <gtest/gtest.h>

#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;

// A preset folder holding cartpole/ppo.yaml with recognisable values.
void writePreset(const ScratchDir& dir) {
  std::filesystem::create_directories(dir / "cartpole");
  writeFileAtomically(dir / "cartpole" / "ppo.yaml",
                      "scene: {id: cartpole, params: {max_episode_steps: 321}}\n"
                      "algorithm: {id: ppo, params: {n_steps: 64, n_epochs: 3}}\n"
                      "trainer: {steps: 777, n_envs: 3}\n");
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RunConfig, PresetThenFileThenOverridesWinKeyByKey) {
  ScratchDir presets;
  writePreset(presets);
  ScratchDir files;
  writeFileAtomically(files / "run.yaml",
                      "scene: {id: cartpole}\nalgorithm: {params: {n_steps: 32}}\ntrainer: {seed: 5}\n");

  RunConfigSources sources;
  sources.file = files / "run.yaml";
  sources.presetDir = presets.path();
  sources.overrides = {parseOverride("n_epochs=7"), {"trainer.steps", "1000", "--steps"}};
  const RunConfig config = resolveRunConfig(testing::catalog(), sources);

  EXPECT_EQ(config.sceneId, "cartpole");
  EXPECT_EQ(config.algorithmId, "ppo");                                          // the scene's default algorithm
  EXPECT_EQ(std::get<long long>(config.scene.value("max_episode_steps")), 321);  // preset
  EXPECT_EQ(std::get<long long>(config.algorithm.value("n_steps")), 32);         // file over preset
  EXPECT_EQ(std::get<long long>(config.algorithm.value("n_epochs")), 7);         // override over preset
  EXPECT_EQ(config.trainerConfig().steps, 1000);                                 // flag over preset
  EXPECT_EQ(config.trainerConfig().nEnvs, 3);                                    // preset
  EXPECT_EQ(config.trainerConfig().seed, 5);                                     // file
  EXPECT_DOUBLE_EQ(config.reward.number("alive"), 1.0);                          // spec default
}

TEST(RunConfig, FlagsChooseSceneAndAlgorithmOverTheFile) {
  ScratchDir files;
  writeFileAtomically(files / "run.yaml", "scene: {id: pendulum}\nalgorithm: {id: sac}\n");
  RunConfigSources sources;
  sources.file = files / "run.yaml";
  sources.sceneId = "cartpole";
  sources.algorithmId = "dqn";
  const RunConfig config = resolveRunConfig(testing::catalog(), sources);
  EXPECT_EQ(config.sceneId, "cartpole");
  EXPECT_EQ(config.algorithmId, "dqn");
}

TEST(RunConfig, SetAcceptsQualifiedYamlPathAndBareKeys) {
  RunConfig config = testing::configFromText(testing::catalog(), testing::smallRunYaml());
  applyOverride(config, parseOverride("algorithm.learning_rate=0.002"));
  applyOverride(config, parseOverride("algorithm.params.n_epochs=4"));
  applyOverride(config, parseOverride("scene.params.max_episode_steps=90"));
  applyOverride(config, parseOverride("reward.weights.alive=0.5"));
  applyOverride(config, parseOverride("alive=0.25"));
  applyOverride(config, parseOverride("seed=11"));
  EXPECT_DOUBLE_EQ(config.algorithm.number("learning_rate"), 0.002);
  EXPECT_EQ(std::get<long long>(config.algorithm.value("n_epochs")), 4);
  EXPECT_EQ(std::get<long long>(config.scene.value("max_episode_steps")), 90);
  EXPECT_DOUBLE_EQ(config.reward.number("alive"), 0.25);
  EXPECT_EQ(config.trainerConfig().seed, 11);
}

TEST(RunConfig, AmbiguousBareKeyListsTheCandidates) {
  // Two sections that share a key: a bare --set must be refused and name both qualified keys.
  ParamSpec spec;
  spec.key = "gamma";
  spec.type = ParamType::Float;
  spec.defaultValue = 0.5;
  RunConfig config;
  config.scene = ParamSet({spec});
  config.algorithm = ParamSet({spec});
  config.trainer = ParamSet(paramSpecsOf<TrainerConfig>());
  const std::string message = errorOf([&] { applyOverride(config, parseOverride("gamma=0.9")); });
  EXPECT_NE(message.find("--set gamma: ambiguous key 'gamma'"), std::string::npos) << message;
  EXPECT_NE(message.find("scene.gamma"), std::string::npos) << message;
  EXPECT_NE(message.find("algorithm.gamma"), std::string::npos) << message;
  applyOverride(config, parseOverride("algorithm.gamma=0.9"));
  EXPECT_DOUBLE_EQ(config.algorithm.number("gamma"), 0.9);
  EXPECT_DOUBLE_EQ(config.scene.number("gamma"), 0.5);
}

TEST(RunConfig, UnknownNamesGetDidYouMeanWithFileLineAndKey) {
  EXPECT_EQ(errorOf([] { testing::configFromText(testing::catalog(), "scene: {id: cartpole}\ntrainr: {steps: 5}\n"); }),
            "test.yaml:2:1: trainr: unknown section (did you mean 'trainer'?); expected one of: scene, algorithm, "
            "reward, trainer");
  EXPECT_EQ(
      errorOf([] { testing::configFromText(testing::catalog(), "scene:\n  id: cartpole\ntrainer:\n  stepz: 5\n"); }),
      "test.yaml:4:3: trainer.stepz: unknown parameter (did you mean 'steps'?)");
  const std::string scene = errorOf([] { testing::configFromText(testing::catalog(), "scene:\n  id: cartpol\n"); });
  EXPECT_NE(scene.find("test.yaml:2:7: scene.id: unknown scene 'cartpol' (did you mean 'cartpole'?)"),
            std::string::npos)
      << scene;
  const std::string algo =
      errorOf([] { testing::configFromText(testing::catalog(), "scene: {id: cartpole}\nalgorithm:\n  id: ppx\n"); });
  EXPECT_NE(algo.find("test.yaml:3:7: algorithm.id: unknown algorithm 'ppx' (did you mean 'ppo'?)"), std::string::npos)
      << algo;
  const std::string bare = errorOf([] {
    testing::configFromText(testing::catalog(), "scene: {id: cartpole}\n", {parseOverride("lerning_rate=1")});
  });
  EXPECT_NE(bare.find("--set lerning_rate: unknown parameter 'lerning_rate' (did you mean 'learning_rate'?)"),
            std::string::npos)
      << bare;
}

TEST(RunConfig, BadValuesAndBadYamlAreInputErrors) {
  EXPECT_NE(errorOf([] {
              testing::configFromText(testing::catalog(), "scene: {id: cartpole}\ntrainer:\n  steps: -1\n");
            }).find("test.yaml:3:10: trainer.steps:"),
            std::string::npos);
  EXPECT_NE(errorOf([] { testing::configFromText(testing::catalog(), "scene: {id: cartpole\n"); }).find("test.yaml:"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              testing::configFromText(testing::catalog(), "scene: {id: cartpole}\nalgorithm: {id: sac}\n");
            }).find("cannot act"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] { testing::configFromText(testing::catalog(), "trainer: {steps: 5}\n"); }).find("no scene given"),
      std::string::npos);
  EXPECT_NE(errorOf([] { parseOverride("novalue"); }).find("--set novalue: expected key=value"), std::string::npos);
  RunConfigSources missing;
  missing.file = "/nonexistent/run.yaml";
  EXPECT_EQ(errorOf([&] { resolveRunConfig(testing::catalog(), missing); }), "/nonexistent/run.yaml: no such file");
}

TEST(RunConfig, ResolvedYamlListsEveryKeyAndRoundTrips) {
  const RunConfig config =
      testing::configFromText(testing::catalog(), testing::smallRunYaml(), {parseOverride("alive=0.75")});
  const std::string yaml = config.toYaml();
  for (const auto& key : config.algorithm.keys()) EXPECT_NE(yaml.find(key + ":"), std::string::npos) << key;
  for (const auto& key : config.trainer.keys()) EXPECT_NE(yaml.find(key + ":"), std::string::npos) << key;
  const RunConfig again = testing::configFromText(testing::catalog(), yaml);
  EXPECT_EQ(again.toYaml(), yaml);
  EXPECT_DOUBLE_EQ(again.reward.number("alive"), 0.75);
}

TEST(RunConfig, SceneConfigTakesOnlySceneAndRewardKeys) {
  const RunConfig config = resolveSceneConfig(testing::catalog(), "cartpole", {},
                                              {parseOverride("max_episode_steps=10"), parseOverride("alive=2")});
  EXPECT_EQ(std::get<long long>(config.scene.value("max_episode_steps")), 10);
  EXPECT_DOUBLE_EQ(config.reward.number("alive"), 2.0);
  EXPECT_NE(errorOf([] {
              resolveSceneConfig(testing::catalog(), "cartpole", {}, {parseOverride("learning_rate=1")});
            }).find("unknown parameter"),
            std::string::npos);
}

}  // namespace
}  // namespace dojo::core
