// Folder arguments with a trailing slash (as shell completion types them): every subcommand that
// takes a folder treats "run/" as "run" — train --out and --resume, eval, export, rollout --policy,
// heatmap, plots, plots --steps-to-goal, study --out and --aggregate-only.
#include <gtest/gtest.h>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

// A cartpole PPO run of `steps` that trains in well under a second, checkpointing every 200 steps.
std::string tinyRun(long long steps) {
  return "scene:\n  id: cartpole\n  params: {max_episode_steps: 50}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 2}\n"
         "trainer:\n  seed: 4\n  steps: " +
         std::to_string(steps) + "\n  n_envs: 2\n  eval_every: 200\n  eval_episodes: 2\n  checkpoint_every: 200\n";
}

// The name of the first replay file in a folder ("" when there is none).
std::string firstReplay(const std::filesystem::path& folder) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
    if (entry.path().extension() == ".dreplay") return entry.path().filename().string();
  return {};
}

TEST(CliFolders, RunFoldersWithATrailingSlash) {
  ScratchDir dir;
  writeText(dir / "tiny.yaml", tinyRun(400));

  // train --out run/ and --resume run/: the run is named "run" (its replays say so).
  const ProcessResult train = runRobodojo({"train", "tiny.yaml", "--out", "run/"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;
  const ProcessResult resume = runRobodojo({"train", "--resume", "run/", "--steps", "600"}, dir.path());
  ASSERT_EQ(resume.exitCode, 0) << resume.err;
  EXPECT_NE(readText(dir / "run" / "summary.json").find("\"steps\":600"), std::string::npos);
  const std::string replay = firstReplay(dir / "run" / "replays");
  ASSERT_FALSE(replay.empty());
  const ProcessResult info = runRobodojo({"replay", "run/replays/" + replay, "--info"}, dir.path());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_NE(info.out.find("run: run "), std::string::npos) << info.out;

  // eval, export and rollout --policy from run/.
  const ProcessResult eval = runRobodojo({"eval", "run/", "--episodes", "1", "--json"}, dir.path());
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_NE(eval.out.find("\"step\":600"), std::string::npos) << eval.out;
  const ProcessResult exported = runRobodojo({"export", "run/", "--out", "model.json"}, dir.path());
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "model.json"));
  const ProcessResult rollout =
      runRobodojo({"rollout", "--policy", "run/", "--seed", "3", "--max-steps", "5"}, dir.path());
  ASSERT_EQ(rollout.exitCode, 0) << rollout.err;

  // plots run/: every plot, not just the data files.
  if (!robodojoHasPlotsCommand()) GTEST_SKIP() << "built without the studio";
  const ProcessResult plots = runRobodojo({"plots", "run/", "--out", "figures/"}, dir.path());
  ASSERT_EQ(plots.exitCode, 0) << plots.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "rollout_ep_return.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "train_value_loss.png"));
  EXPECT_NE(readText(dir / "figures" / "rollout_ep_return.csv").find("\nrun,"), std::string::npos);
}

TEST(CliFolders, MazeRunFoldersWithATrailingSlash) {
  ScratchDir dir;
  writeText(dir / "room.txt", "#####\n#S..#\n#...#\n#..G#\n#####\n");
  writeText(dir / "dqn.yaml", "scene:\n  id: maze\n  params: {maze_file: '" + (dir / "room.txt").string() +
                                  "', frame_stack: 2, task: '1', max_episode_steps: 50}\n"
                                  "algorithm:\n  id: dqn\n  params: {learning_starts: 50, train_freq: 1, "
                                  "buffer_size: 1000, net_arch: [16]}\n"
                                  "trainer:\n  seed: 3\n  steps: 600\n  n_envs: 1\n  eval_every: 0\n"
                                  "  checkpoint_every: 0\n  log_every: 0\n");
  const ProcessResult train = runRobodojo({"train", "dqn.yaml", "--out", "maze/"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;

  // heatmap maze/.
  const ProcessResult heat = runRobodojo({"heatmap", "maze/", "--visits", "2", "--out", "heat.csv"}, dir.path());
  ASSERT_EQ(heat.exitCode, 0) << heat.err;
  EXPECT_EQ(readLines(dir / "heat.csv").size(), 26u);

  // plots --steps-to-goal maze/: one curve named after the folder.
  if (!robodojoHasPlotsCommand()) GTEST_SKIP() << "built without the studio";
  const ProcessResult figure =
      runRobodojo({"plots", "--steps-to-goal", "maze/", "--window", "2", "--out", "goal"}, dir.path());
  ASSERT_EQ(figure.exitCode, 0) << figure.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "goal" / "steps_to_goal.png"));
  EXPECT_NE(readText(dir / "goal" / "steps_to_goal.csv").find("maze"), std::string::npos)
      << readText(dir / "goal" / "steps_to_goal.csv");
}

TEST(CliFolders, StudyFoldersWithATrailingSlash) {
  ScratchDir dir;
  writeText(dir / "s.yaml",
            "name: tiny\nseeds: 1\nuse_presets: false\n"
            "base:\n  scene: {id: cartpole, params: {max_episode_steps: 50}}\n"
            "  trainer: {steps: 200, n_envs: 2, eval_every: 200, eval_episodes: 1, checkpoint_every: 200}\n"
            "axes:\n  method:\n    ppo: {algorithm: ppo, set: {n_steps: 32, batch_size: 32, n_epochs: 1}}\n");
  const ProcessResult study = runRobodojo({"study", "s.yaml", "--jobs", "1", "--out", "out/"}, dir.path());
  ASSERT_EQ(study.exitCode, 0) << study.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "runs" / "ppo" / "seed1" / "summary.json"));
  std::filesystem::remove(dir / "out" / "aggregate.csv");
  const ProcessResult aggregate = runRobodojo({"study", "s.yaml", "--out", "out/", "--aggregate-only"}, dir.path());
  ASSERT_EQ(aggregate.exitCode, 0) << aggregate.err;
  EXPECT_EQ(readLines(dir / "out" / "aggregate.csv").size(), 2u);
}

}  // namespace
}  // namespace dojo::cli_test
