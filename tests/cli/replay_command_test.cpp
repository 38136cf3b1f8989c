// `robodojo replay` end to end: a trained run's replays summarized (--info) and re-scored
// (--rescore); bad files and bad flags exit with 2 and one line naming the problem.
#include <gtest/gtest.h>

#include <fstream>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

std::string recordingRun() {
  return "scene:\n  id: cartpole\n  params: {max_episode_steps: 50}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 2, learning_rate: 0.001}\n"
         "trainer:\n  seed: 4\n  steps: 600\n  n_envs: 1\n  eval_every: 300\n  eval_episodes: 1\n"
         "  checkpoint_every: 300\n  log_every: 0\n  record_best: true\n  record_every_n: 3\n  record_eval: true\n";
}

// The run's replay files by name.
std::vector<std::string> replayFiles(const std::filesystem::path& run) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(run / "replays"))
    if (entry.path().extension() == ".dreplay") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Expects exit code 2, exactly one stderr line, containing `text`.
void expectBadInput(const ProcessResult& result, const std::string& text) {
  EXPECT_EQ(result.signal, 0);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find(text), std::string::npos) << result.err;
}

TEST(CliReplay, InfoAndRescoreOfATrainedRunsReplays) {
  ScratchDir dir;
  writeText(dir / "rec.yaml", recordingRun());
  const ProcessResult train = runRobodojo({"train", "rec.yaml", "--out", "run"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;
  const auto files = replayFiles(dir / "run");
  ASSERT_FALSE(files.empty());
  bool sawBest = false, sawEval = false, sawLatest = false;
  for (const auto& f : files) {
    sawBest = sawBest || f.find("_best") != std::string::npos;
    sawEval = sawEval || f.rfind("eval_step", 0) == 0;
    sawLatest = sawLatest || f.find("_latest") != std::string::npos;
  }
  EXPECT_TRUE(sawBest && sawEval) << files.size();
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "replays" / "index.jsonl"));

  // --info: the header summary and a statistics row per array.
  const std::string best = "run/replays/" + *std::find_if(files.begin(), files.end(), [](const std::string& f) {
                             return f.find("_best") != std::string::npos;
                           });
  const ProcessResult info = runRobodojo({"replay", best, "--info"}, dir.path());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_TRUE(info.err.empty()) << info.err;
  for (const char* text : {"scene: cartpole", "algorithm: ppo", "run: run", "training episode", "kept as: best",
                           "s/step", "reward terms: alive (weight 1)", "reward/alive", "action[0]", "observation[3]"})
    EXPECT_NE(info.out.find(text), std::string::npos) << text << " in\n" << info.out;
  // Cartpole earns 1 per step: the return equals the step count.
  const auto steps = info.out.substr(info.out.find("steps: ") + 7);
  const auto ret = info.out.substr(info.out.find("return: ") + 8);
  EXPECT_EQ(std::stoll(steps), std::stoll(ret)) << info.out;

  // --rescore: old and new return.
  const ProcessResult rescore = runRobodojo({"replay", best, "--rescore", "alive=2.5"}, dir.path());
  ASSERT_EQ(rescore.exitCode, 0) << rescore.err;
  const double oldReturn = std::stod(rescore.out.substr(rescore.out.find("old return: ") + 12));
  const double newReturn = std::stod(rescore.out.substr(rescore.out.find("new return: ") + 12));
  EXPECT_EQ(oldReturn, static_cast<double>(std::stoll(ret)));
  EXPECT_DOUBLE_EQ(newReturn, 2.5 * oldReturn);

  // An unknown term and a malformed list are bad input.
  expectBadInput(runRobodojo({"replay", best, "--rescore", "alvie=1"}, dir.path()), "did you mean 'alive'");
  expectBadInput(runRobodojo({"replay", best, "--rescore", "alive"}, dir.path()), "--rescore");
}

TEST(CliReplay, BadFilesExitTwoWithOneLineNamingTheFile) {
  ScratchDir dir;
  expectBadInput(runRobodojo({"replay", "missing.dreplay", "--info"}, dir.path()), "missing.dreplay: no such file");
  writeText(dir / "text.dreplay", "hello, not a replay\n");
  expectBadInput(runRobodojo({"replay", "text.dreplay", "--info"}, dir.path()), "text.dreplay: not a DOJOREPL file");
  // A real replay cut in half.
  writeText(dir / "rec.yaml", recordingRun());
  ASSERT_EQ(runRobodojo({"train", "rec.yaml", "--out", "run"}, dir.path()).exitCode, 0);
  const auto files = replayFiles(dir / "run");
  ASSERT_FALSE(files.empty());
  const std::string bytes = readText(dir / "run" / "replays" / files.front());
  writeText(dir / "cut.dreplay", bytes.substr(0, bytes.size() - 9));
  expectBadInput(runRobodojo({"replay", "cut.dreplay", "--info"}, dir.path()), "cut.dreplay: truncated file");
  std::string flipped = bytes;
  flipped[flipped.size() - 3] = static_cast<char>(flipped[flipped.size() - 3] ^ 0x40);
  writeText(dir / "flipped.dreplay", flipped);
  expectBadInput(runRobodojo({"replay", "flipped.dreplay"}, dir.path()), "flipped.dreplay: checksum mismatch");
}

}  // namespace
}  // namespace dojo::cli_test
