// Every robodojo subcommand end to end, by running the real binary in a scratch folder.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

// A cartpole PPO run that trains in well under a second.
std::string tinyRun(long long steps, long long checkpointEvery = 1000) {
  return "scene:\n  id: cartpole\n  params: {max_episode_steps: 50}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 2, learning_rate: 0.001}\n"
         "trainer:\n  seed: 4\n  steps: " +
         std::to_string(steps) + "\n  n_envs: 2\n  eval_every: 1000\n  eval_episodes: 2\n  checkpoint_every: " +
         std::to_string(checkpointEvery) + "\n  log_every: 1000\n";
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A CSV's rows without the wall_time column.
std::vector<std::string> rowsWithoutWallTime(const std::filesystem::path& path) {
  const auto lines = readLines(path);
  std::vector<std::string> out;
  if (lines.empty()) return out;
  std::size_t column = 0;
  {
    std::stringstream header(lines.front());
    std::size_t c = 0;
    for (std::string cell; std::getline(header, cell, ','); ++c)
      if (cell == "wall_time") column = c;
  }
  for (const auto& line : lines) {
    std::stringstream cells(line);
    std::string kept;
    std::size_t c = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++c)
      if (c != column) kept += cell + ",";
    out.push_back(kept);
  }
  return out;
}

bool waitFor(const std::function<bool()>& done, int seconds = 30) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// Without arguments robodojo opens the studio; --help documents the headless subcommands.
TEST(Cli, HelpListsTheSubcommands) {
  ScratchDir dir;
  const ProcessResult result = runRobodojo({"--help"}, dir.path());
  EXPECT_EQ(result.exitCode, 0);
  for (const char* word : {"train", "eval", "rollout", "export", "list"})
    EXPECT_NE(result.out.find(word), std::string::npos) << word;
  EXPECT_TRUE(result.err.empty());
  EXPECT_EQ(runRobodojo({"train", "--help"}, dir.path()).exitCode, 0);
}

TEST(Cli, ListsScenesAlgorithmsAndParameters) {
  ScratchDir dir;
  const ProcessResult scenes = runRobodojo({"list", "scenes"}, dir.path());
  EXPECT_EQ(scenes.exitCode, 0);
  EXPECT_NE(scenes.out.find("cartpole"), std::string::npos);
  EXPECT_NE(scenes.out.find("pendulum"), std::string::npos);
  const ProcessResult algos = runRobodojo({"list", "algos"}, dir.path());
  EXPECT_EQ(algos.exitCode, 0);
  EXPECT_NE(algos.out.find("ppo"), std::string::npos);
  const ProcessResult scene = runRobodojo({"list", "params", "cartpole"}, dir.path());
  EXPECT_EQ(scene.exitCode, 0);
  EXPECT_EQ(scene.out.rfind("key", 0), 0u);
  EXPECT_NE(scene.out.find("scene.max_episode_steps"), std::string::npos);
  EXPECT_NE(scene.out.find("reward.alive"), std::string::npos);
  const ProcessResult algo = runRobodojo({"list", "params", "ppo"}, dir.path());
  EXPECT_NE(algo.out.find("algorithm.learning_rate"), std::string::npos);
  const ProcessResult trainer = runRobodojo({"list", "params", "trainer"}, dir.path());
  EXPECT_NE(trainer.out.find("trainer.keep_checkpoints"), std::string::npos);
  EXPECT_NE(trainer.out.find("restart"), std::string::npos);
}

TEST(Cli, TrainThenEvalThenRollout) {
  ScratchDir dir;
  writeText(dir / "tiny.yaml", tinyRun(2000));
  const ProcessResult train = runRobodojo({"train", "tiny.yaml", "--out", "run"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;
  EXPECT_TRUE(train.err.empty()) << train.err;
  EXPECT_NE(train.out.find("step 1000/2000"), std::string::npos) << train.out;  // plain lines off a terminal
  EXPECT_NE(train.out.find("eval at step 2000"), std::string::npos) << train.out;
  for (const char* file : {"config.yaml", "metrics.csv", "train.csv", "eval.csv", "events.jsonl", "summary.json",
                           "checkpoints/step_2000.ckpt", "checkpoints/best.ckpt"})
    EXPECT_TRUE(std::filesystem::exists(dir / "run" / file)) << file;
  EXPECT_NE(readText(dir / "run" / "summary.json").find("\"status\":\"finished\""), std::string::npos);

  // eval: JSON and text, from the folder and from a checkpoint file.
  const ProcessResult json = runRobodojo({"eval", "run", "--episodes", "3", "--seed", "9", "--json"}, dir.path());
  ASSERT_EQ(json.exitCode, 0) << json.err;
  ASSERT_EQ(splitLines(json.out).size(), 1u);
  EXPECT_EQ(json.out.front(), '{');
  for (const char* field :
       {"\"episodes\":3", "\"seed\":9", "\"step\":2000", "\"mean_return\":", "\"std_return\":", "\"mean_length\":"})
    EXPECT_NE(json.out.find(field), std::string::npos) << field << " in " << json.out;
  EXPECT_EQ(json.out.find("success_rate"), std::string::npos);  // cartpole defines no success
  const ProcessResult text = runRobodojo({"eval", "run/checkpoints/best.ckpt"}, dir.path());
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("mean return:"), std::string::npos);

  // rollout with the policy: t = 0 has no action, the episode ends within the 50-step limit.
  const ProcessResult policy = runRobodojo({"rollout", "--policy", "run", "--seed", "5"}, dir.path());
  ASSERT_EQ(policy.exitCode, 0) << policy.err;
  const auto steps = splitLines(policy.out);
  ASSERT_GE(steps.size(), 2u);
  ASSERT_LE(steps.size(), 51u);
  EXPECT_EQ(steps.front().rfind("{\"t\":0,\"obs\":[", 0), 0u) << steps.front();
  EXPECT_NE(steps.front().find("\"action\":null,\"reward\":null,\"terminated\":false,\"truncated\":false}"),
            std::string::npos);
  EXPECT_TRUE(steps.back().find("\"terminated\":true") != std::string::npos ||
              steps.back().find("\"truncated\":true") != std::string::npos)
      << steps.back();

  // rollout with actions from a file and from stdin: the same lines, starting where the policy's did.
  writeText(dir / "actions.txt", "1\n0\n# a comment\n[1]\n");
  const ProcessResult file =
      runRobodojo({"rollout", "--scene", "cartpole", "--seed", "5", "--actions", "actions.txt"}, dir.path());
  ASSERT_EQ(file.exitCode, 0) << file.err;
  const auto fileSteps = splitLines(file.out);
  ASSERT_EQ(fileSteps.size(), 4u);
  EXPECT_EQ(fileSteps[0], steps[0]);
  EXPECT_NE(fileSteps[2].find("\"t\":2,"), std::string::npos);
  EXPECT_NE(fileSteps[2].find("\"action\":0,\"reward\":1,"), std::string::npos) << fileSteps[2];
  const ProcessResult piped =
      runRobodojo({"rollout", "--scene", "cartpole", "--seed", "5", "--actions", "-"}, dir.path(), dir / "actions.txt");
  EXPECT_EQ(piped.out, file.out);

  // export: a JSON model from the run folder; an unknown format is bad input.
  const ProcessResult exported = runRobodojo({"export", "run", "--format", "json", "--out", "model.json"}, dir.path());
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  const std::string model = readText(dir / "model.json");
  EXPECT_EQ(model.rfind("{\"format\":\"robodojo-model\",\"version\":1,\"scene\":\"cartpole\",\"algorithm\":\"ppo\"", 0),
            0u);
  EXPECT_NE(model.find("\"action_rule\":\"argmax\""), std::string::npos);
  const ProcessResult badFormat = runRobodojo({"export", "run", "--format", "tflite", "--out", "m.tflite"}, dir.path());
  EXPECT_EQ(badFormat.exitCode, 2);
  EXPECT_NE(badFormat.err.find("--format"), std::string::npos) << badFormat.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.tflite"));
}

TEST(Cli, TrainPicksADefaultFolderAndRefusesToReuseIt) {
  ScratchDir dir;
  writeText(dir / "tiny.yaml", tinyRun(200));
  const ProcessResult first = runRobodojo({"train", "tiny.yaml", "--seed", "3", "--steps", "100"}, dir.path());
  ASSERT_EQ(first.exitCode, 0) << first.err;
  std::vector<std::string> runs;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "runs"))
    runs.push_back(entry.path().filename().string());
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs.front().rfind("cartpole_ppo_", 0), 0u) << runs.front();
  const std::string config = readText(dir / "runs" / runs.front() / "config.yaml");
  EXPECT_NE(config.find("seed: 3"), std::string::npos);
  EXPECT_NE(config.find("steps: 100"), std::string::npos);
  const ProcessResult again = runRobodojo({"train", "tiny.yaml", "--out", "runs/" + runs.front()}, dir.path());
  EXPECT_EQ(again.exitCode, 2);
}

// Interrupts a long run with `signal`, checks the clean stop, then resumes it to a close end.
void interruptAndResume(int signal, int expectedExit) {
  ScratchDir dir;
  writeText(dir / "long.yaml", tinyRun(100000000));
  RobodojoProcess train({"train", "long.yaml", "--out", "run"}, dir.path());
  ASSERT_TRUE(waitFor([&] { return readLines(dir / "run" / "metrics.csv").size() > 3; }));
  train.kill(signal);
  const ProcessResult stopped = train.wait();
  EXPECT_EQ(stopped.exitCode, expectedExit) << stopped.err;
  EXPECT_TRUE(stopped.err.empty()) << stopped.err;
  const std::string summary = readText(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"status\":\"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(readText(dir / "run" / "events.jsonl").find("\"type\":\"stop\""), std::string::npos);

  // The interrupted step has its checkpoint; resuming with a close end finishes the run.
  const auto stepsAt = summary.find("\"steps\":");
  const long long steps = std::stoll(summary.substr(stepsAt + 8));
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "checkpoints" / ("step_" + std::to_string(steps) + ".ckpt")));
  const ProcessResult resumed =
      runRobodojo({"train", "--resume", "run", "--steps", std::to_string(steps + 100)}, dir.path());
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(readText(dir / "run" / "summary.json").find("\"status\":\"finished\""), std::string::npos);
}

TEST(Cli, SigintCheckpointsAndExits130) { interruptAndResume(SIGINT, 130); }

TEST(Cli, SigtermCheckpointsAndExits143) { interruptAndResume(SIGTERM, 143); }

TEST(Cli, KillNineThenResumeMatchesAnUninterruptedRunSlow) {
  ScratchDir dir;
  writeText(dir / "run.yaml", tinyRun(40000, 2000));
  const ProcessResult reference = runRobodojo({"train", "run.yaml", "--out", "reference"}, dir.path());
  ASSERT_EQ(reference.exitCode, 0) << reference.err;

  // Kill without warning once a few checkpoints exist, mid-run.
  RobodojoProcess train({"train", "run.yaml", "--out", "killed"}, dir.path());
  ASSERT_TRUE(waitFor([&] { return std::filesystem::exists(dir / "killed" / "checkpoints" / "step_6000.ckpt"); }));
  train.kill(SIGKILL);
  const ProcessResult killed = train.wait();
  EXPECT_EQ(killed.signal, SIGKILL);
  EXPECT_NE(readText(dir / "killed" / "summary.json").find("\"status\":\"running\""), std::string::npos);

  const ProcessResult resumed = runRobodojo({"train", "--resume", "killed"}, dir.path());
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(readText(dir / "killed" / "summary.json").find("\"status\":\"finished\""), std::string::npos);

  // Every metrics line is whole (the header's column count, a trailing newline) and all rows
  // equal the uninterrupted run's, wall_time aside.
  const auto lines = readLines(dir / "killed" / "metrics.csv");
  ASSERT_GT(lines.size(), 10u);
  const auto columns = std::count(lines.front().begin(), lines.front().end(), ',');
  for (const auto& line : lines) EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  EXPECT_EQ(readText(dir / "killed" / "metrics.csv").back(), '\n');
  EXPECT_EQ(rowsWithoutWallTime(dir / "killed" / "metrics.csv"),
            rowsWithoutWallTime(dir / "reference" / "metrics.csv"));
  EXPECT_EQ(rowsWithoutWallTime(dir / "killed" / "train.csv"), rowsWithoutWallTime(dir / "reference" / "train.csv"));
  EXPECT_NE(readText(dir / "killed" / "events.jsonl").find("resume_from_checkpoint"), std::string::npos);
}

}  // namespace
}  // namespace dojo::cli_test
