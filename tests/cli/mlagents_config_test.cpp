// robodojo train --mlagents-config end to end: the shipped Crawler trainer config on cartpole, the
// printed mapping, the run's config and logs, ignored keys and --set after the mapping.
#include <gtest/gtest.h>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

const std::string kCrawler = std::string(DOJO_SOURCE_DIR) + "/resources/configs/crawler/mlagents_crawler.yaml";

// The Crawler config on cartpole, with a rollout small enough for two updates in a test.
std::vector<std::string> crawlerOnCartpole(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"train",         "--mlagents-config", kCrawler, "--scene",    "cartpole",
                                   "--set",         "n_envs=2",          "--set",  "n_steps=64", "--set",
                                   "batch_size=64", "--steps",           "256",    "--set",      "eval_every=0",
                                   "--set",         "checkpoint_every=0"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(CliMlAgents, TrainsTheCrawlerConfigOnCartpole) {
  ScratchDir dir;
  const ProcessResult result = runRobodojo(crawlerOnCartpole({"--out", "run"}), dir.path());
  ASSERT_EQ(result.exitCode, 0) << result.err << result.out;
  EXPECT_TRUE(result.err.empty()) << result.err;

  // The mapping table comes first, one line per key (compared with its column padding squeezed).
  EXPECT_EQ(result.out.rfind("ML-Agents config " + kCrawler + ", behaviour Crawler:", 0), 0u) << result.out;
  std::string squeezed;
  for (char c : result.out)
    if (c != ' ' || squeezed.empty() || squeezed.back() != ' ') squeezed += c;
  for (const char* part :
       {"hyperparameters.buffer_size", "-> algorithm.n_steps", "hyperparameters.batch_size", "-> algorithm.batch_size",
        "hyperparameters.beta", "-> algorithm.ent_coef_schedule", "network_settings.num_layers",
        "-> algorithm.net_arch_vf = [512, 512, 512]", "reward_signals.extrinsic.strength", "-> reward.alive",
        "time_horizon", "summary_freq", "-> trainer.log_every = 30000", "max_steps", "-> trainer.steps = 10000000",
        "(ML-Agents PPO)", "-> algorithm.activation_fn = swish"})
    EXPECT_NE(squeezed.find(part), std::string::npos) << part << "\n" << result.out;

  // The run: ML-Agents' values, then --set and --steps on top.
  const std::string config = readText(dir / "run" / "config.yaml");
  for (const char* line : {"activation_fn: swish", "mlagents_init: true", "gamma: 0.995", "ent_coef_schedule: linear",
                           "clip_range_floor: 0.1", "n_steps: 64", "batch_size: 64", "steps: 256", "n_envs: 2",
                           "behaviour_name: Crawler", "normalize_observation: true", "net_arch_pi: [512, 512, 512]"})
    EXPECT_NE(config.find(line), std::string::npos) << line << "\n" << config;

  // The behaviour name reaches the logs; the scheduled β has its train.csv column.
  const auto metrics = readLines(dir / "run" / "metrics.csv");
  ASSERT_GE(metrics.size(), 2u);
  EXPECT_NE(metrics[1].find(",Crawler,"), std::string::npos) << metrics[1];
  const auto train = readLines(dir / "run" / "train.csv");
  ASSERT_EQ(train.size(), 3u);  // header and two updates of 128 samples
  EXPECT_NE(train[0].find("train/ent_coef"), std::string::npos) << train[0];

  // config.yaml alone reproduces the run.
  const ProcessResult again = runRobodojo({"train", "run/config.yaml", "--out", "again"}, dir.path());
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(again.out.find("ML-Agents config"), std::string::npos);
  const auto againMetrics = readLines(dir / "again" / "metrics.csv");
  ASSERT_EQ(againMetrics.size(), metrics.size());
  // The same episodes: step, episode, behaviour, agent, return and length (wall_time differs).
  const auto leading = [](const std::string& row) {
    std::size_t at = 0;
    for (int field = 0; field < 6 && at != std::string::npos; ++field) at = row.find(',', at + 1);
    return row.substr(0, at);
  };
  for (std::size_t i = 1; i < metrics.size(); ++i) EXPECT_EQ(leading(metrics[i]), leading(againMetrics[i]));
}

TEST(CliMlAgents, IgnoresUnsupportedKeysOnRequest) {
  ScratchDir dir;
  writeText(dir / "lstm.yaml",
            "behaviors:\n  Walker:\n    network_settings:\n      hidden_units: 16\n      memory: {memory_size: 8}\n"
            "    hyperparameters: {buffer_size: 64, batch_size: 32}\n");
  const ProcessResult refused =
      runRobodojo({"train", "--mlagents-config", "lstm.yaml", "--scene", "pendulum"}, dir.path());
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("lstm.yaml:5:7: behaviors.Walker.network_settings.memory: not supported"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "runs"));

  const ProcessResult ignored = runRobodojo({"train", "--mlagents-config", "lstm.yaml", "--scene", "pendulum",
                                             "--mlagents-ignore-unsupported", "--steps", "128", "--out", "run"},
                                            dir.path());
  ASSERT_EQ(ignored.exitCode, 0) << ignored.err;
  EXPECT_NE(ignored.out.find("ignored: lstm.yaml:5:7: behaviors.Walker.network_settings.memory: recurrent"),
            std::string::npos)
      << ignored.out;
  const std::string config = readText(dir / "run" / "config.yaml");
  EXPECT_NE(config.find("net_arch_pi: [16, 16]"), std::string::npos) << config;
  EXPECT_NE(config.find("n_steps: 16"), std::string::npos) << config;  // 64 samples over the preset's 4 agents
  EXPECT_NE(config.find("behaviour_name: Walker"), std::string::npos) << config;
}

TEST(CliMlAgents, PicksABehaviourAndTheLayerRule) {
  ScratchDir dir;
  writeText(dir / "two.yaml",
            "behaviors:\n  Small:\n    network_settings: {hidden_units: 8, num_layers: 1}\n"
            "    hyperparameters: {buffer_size: 32, batch_size: 16}\n  Big:\n    max_steps: 5\n");
  const ProcessResult result =
      runRobodojo({"train", "--mlagents-config", "two.yaml", "--behavior", "Small", "--mlagents-num-layers", "exact",
                   "--scene", "cartpole", "--steps", "64", "--out", "run"},
                  dir.path());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("behaviour Small"), std::string::npos);
  const std::string config = readText(dir / "run" / "config.yaml");
  EXPECT_NE(config.find("net_arch_pi: [8]"), std::string::npos) << config;
  const ProcessResult badRule = runRobodojo({"train", "--mlagents-config", "two.yaml", "--behavior", "Small",
                                             "--mlagents-num-layers", "some", "--scene", "cartpole"},
                                            dir.path());
  EXPECT_EQ(badRule.exitCode, 2);
  EXPECT_NE(badRule.err.find("--mlagents-num-layers: unknown rule 'some'"), std::string::npos) << badRule.err;
}

}  // namespace
}  // namespace dojo::cli_test
