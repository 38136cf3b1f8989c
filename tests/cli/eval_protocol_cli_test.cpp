// `robodojo eval` as the evaluation protocol: a fixed, seeded episode sequence (the same output
// twice), --set scene parameters applied to the evaluation only, the success rate with its 95 %
// Wilson interval in --json and text (checked against the formula by hand), bad flags exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

const char* kRoom =
    "#####\n"
    "#S..#\n"
    "#...#\n"
    "#..G#\n"
    "#####\n";

// A short DQN run in the room (the maze defines success: reaching G).
std::string mazeRun(const std::filesystem::path& mazeFile) {
  return "scene:\n  id: maze\n  params: {maze_file: '" + mazeFile.string() +
         "', frame_stack: 2, task: '1', max_episode_steps: 30}\n"
         "algorithm:\n  id: dqn\n  params: {learning_starts: 50, train_freq: 1, buffer_size: 1000, net_arch: [16]}\n"
         "trainer:\n  seed: 3\n  steps: 400\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n";
}

double numberField(const std::string& json, const std::string& name) {
  std::smatch match;
  if (!std::regex_search(json, match, std::regex("\"" + name + "\":([-0-9.eE+]+)"))) return NAN;
  return std::stod(match[1].str());
}

// The Wilson score interval by its textbook formula, z = 1.959964.
std::pair<double, double> wilson(double k, double n) {
  const double z = 1.959963984540054, p = k / n, d = 1 + z * z / n;
  const double c = (p + z * z / (2 * n)) / d, h = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
  return {std::max(0.0, c - h), std::min(1.0, c + h)};
}

void expectBadInput(const ProcessResult& result, const std::string& text) {
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find(text), std::string::npos) << result.err;
}

TEST(CliEvalProtocol, FixedSequenceWilsonIntervalAndSceneOverrides) {
  ScratchDir dir;
  writeText(dir / "room.txt", kRoom);
  writeText(dir / "run.yaml", mazeRun(dir / "room.txt"));
  ASSERT_EQ(runRobodojo({"train", "run.yaml", "--out", "run"}, dir.path()).exitCode, 0);

  // JSON: counts, rate and interval agree with the formula; the same command gives the same line.
  const ProcessResult json = runRobodojo({"eval", "run", "--episodes", "25", "--seed", "5", "--json"}, dir.path());
  ASSERT_EQ(json.exitCode, 0) << json.err;
  EXPECT_NE(json.out.find("\"episodes\":25"), std::string::npos) << json.out;
  const double k = numberField(json.out, "successes");
  ASSERT_TRUE(std::isfinite(k)) << json.out;
  EXPECT_DOUBLE_EQ(numberField(json.out, "success_rate"), k / 25.0);
  const auto [low, high] = wilson(k, 25.0);
  EXPECT_NEAR(numberField(json.out, "success_low"), low, 1e-12) << json.out;
  EXPECT_NEAR(numberField(json.out, "success_high"), high, 1e-12) << json.out;
  EXPECT_TRUE(std::isfinite(numberField(json.out, "std_return")));
  EXPECT_EQ(runRobodojo({"eval", "run", "--episodes", "25", "--seed", "5", "--json"}, dir.path()).out, json.out);

  // --set changes the evaluation's scene: one-step episodes never reach the goal three cells away.
  const ProcessResult shortEpisodes =
      runRobodojo({"eval", "run", "--episodes", "20", "--set", "scene.max_episode_steps=1", "--json"}, dir.path());
  ASSERT_EQ(shortEpisodes.exitCode, 0) << shortEpisodes.err;
  EXPECT_DOUBLE_EQ(numberField(shortEpisodes.out, "mean_length"), 1.0) << shortEpisodes.out;
  EXPECT_DOUBLE_EQ(numberField(shortEpisodes.out, "successes"), 0.0);
  EXPECT_DOUBLE_EQ(numberField(shortEpisodes.out, "success_low"), 0.0);
  EXPECT_NEAR(numberField(shortEpisodes.out, "success_high"), 3.8414588206941254 / 23.8414588206941254, 1e-12);

  // Text: the rate, the count and the interval in percent.
  const ProcessResult text =
      runRobodojo({"eval", "run", "--episodes", "20", "--set", "max_episode_steps=1"}, dir.path());
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("success:     0.0% (0/20), 95% Wilson interval [0.0%, 16.1%]"), std::string::npos)
      << text.out;

  // Bad flags: one line naming the flag, exit 2.
  expectBadInput(runRobodojo({"eval", "run", "--set", "scene.max_episod_steps=1"}, dir.path()), "max_episod_steps");
  expectBadInput(runRobodojo({"eval", "run", "--set", "learning_rate=0.1"}, dir.path()), "--set learning_rate");
  expectBadInput(runRobodojo({"eval", "run", "--set", "max_episode_steps"}, dir.path()), "key=value");
  expectBadInput(runRobodojo({"eval", "run", "--episodes", "0"}, dir.path()), "--episodes");
}

}  // namespace
}  // namespace dojo::cli_test
