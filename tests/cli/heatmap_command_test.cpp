// `robodojo heatmap` end to end: a short DQN maze run's value map as CSV (every cell once, walls
// without a value, the same seed giving the same file); a non-maze run, a learner without value
// estimates, a missing run and a bad flag exit with 2 and one line naming the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

const char* kRoom =
    "#####\n"
    "#S..#\n"
    "#...#\n"
    "#..G#\n"
    "#####\n";

// A short maze run in the room with `algo` and its `params`.
std::string mazeRun(const std::filesystem::path& mazeFile, const std::string& algo, const std::string& params) {
  return "scene:\n  id: maze\n  params: {maze_file: '" + mazeFile.string() +
         "', frame_stack: 2, task: '1', max_episode_steps: 50}\n"
         "algorithm:\n  id: " +
         algo + "\n  params: " + params +
         "\n"
         "trainer:\n  seed: 3\n  steps: 400\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n";
}

// Expects exit code 2, exactly one stderr line, containing `text`.
void expectBadInput(const ProcessResult& result, const std::string& text) {
  EXPECT_EQ(result.signal, 0);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find(text), std::string::npos) << result.err;
}

TEST(CliHeatmap, DqnMazeRunGivesOneRowPerCell) {
  ScratchDir dir;
  writeText(dir / "room.txt", kRoom);
  writeText(dir / "dqn.yaml", mazeRun(dir / "room.txt", "dqn",
                                      "{learning_starts: 50, train_freq: 1, buffer_size: 1000, net_arch: [16]}"));
  const ProcessResult train = runRobodojo({"train", "dqn.yaml", "--out", "run"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;

  const ProcessResult heat =
      runRobodojo({"heatmap", "run", "--visits", "8", "--seed", "2", "--out", "heat.csv"}, dir.path());
  ASSERT_EQ(heat.exitCode, 0) << heat.err;
  EXPECT_NE(heat.out.find("heat.csv"), std::string::npos) << heat.out;
  const auto lines = readLines(dir / "heat.csv");
  ASSERT_EQ(lines.size(), 1u + 25u);
  EXPECT_EQ(lines[0], "row,col,cell,value");
  // Row-major: line 1 + 5r + c is cell (r, c) with its maze character; walls have no value.
  EXPECT_EQ(lines[1], "0,0,#,");
  EXPECT_EQ(lines[1 + 5 * 1 + 1].rfind("1,1,S,", 0), 0u) << lines[7];
  EXPECT_EQ(lines[1 + 5 * 3 + 3].rfind("3,3,G,", 0), 0u) << lines[19];
  int valued = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string value = lines[i].substr(lines[i].rfind(',') + 1);
    if (value.empty()) continue;
    EXPECT_TRUE(std::isfinite(std::stod(value))) << lines[i];
    ++valued;
  }
  EXPECT_EQ(valued, 9);

  // The same seed writes the same file.
  ASSERT_EQ(runRobodojo({"heatmap", "run", "--visits", "8", "--seed", "2", "--out", "again.csv"}, dir.path()).exitCode,
            0);
  EXPECT_EQ(readText(dir / "again.csv"), readText(dir / "heat.csv"));
}

TEST(CliHeatmap, RunsWithoutAMazeOrAValueEstimateExitTwo) {
  ScratchDir dir;
  writeText(dir / "room.txt", kRoom);
  writeText(dir / "ase.yaml", mazeRun(dir / "room.txt", "ase", "{}"));
  ASSERT_EQ(runRobodojo({"train", "ase.yaml", "--out", "ase_run"}, dir.path()).exitCode, 0);
  expectBadInput(runRobodojo({"heatmap", "ase_run", "--out", "h.csv"}, dir.path()), "no value estimate");

  writeText(dir / "cart.yaml",
            "scene:\n  id: cartpole\n  params: {max_episode_steps: 20}\n"
            "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 1}\n"
            "trainer:\n  seed: 1\n  steps: 64\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n");
  ASSERT_EQ(runRobodojo({"train", "cart.yaml", "--out", "cart_run"}, dir.path()).exitCode, 0);
  expectBadInput(runRobodojo({"heatmap", "cart_run", "--out", "h.csv"}, dir.path()), "maze run");

  expectBadInput(runRobodojo({"heatmap", "missing_run", "--out", "h.csv"}, dir.path()), "missing_run");
  expectBadInput(runRobodojo({"heatmap", "ase_run", "--visits", "0", "--out", "h.csv"}, dir.path()), "--visits");
  EXPECT_FALSE(std::filesystem::exists(dir / "h.csv"));
}

}  // namespace
}  // namespace dojo::cli_test
