// The divergence guard headless: SAC on the pendulum with a learning rate of 1 produces a NaN
// actor loss within a few dozen updates; `robodojo train` stops with exit 1 and one message
// naming the statistic, the step and the last good checkpoint, which loads (robodojo eval).
#include <gtest/gtest.h>

#include "tests/cli/process_runner.h"

namespace dojo::cli_test {
namespace {

TEST(DivergenceCli, ALearningRateOfOneStopsTheRunAndNamesTheLastGoodCheckpoint) {
  ScratchDir dir;
  const ProcessResult train =
      runRobodojo({"train", "--scene", "pendulum", "--algo", "sac", "--steps", "20000", "--set", "learning_rate=1",
                   "--set", "trainer.eval_every=0", "--set", "trainer.checkpoint_every=100", "--out", "run"},
                  dir.path());
  EXPECT_EQ(train.exitCode, 1) << train.out << train.err;
  EXPECT_NE(train.err.find("robodojo train: training diverged: train/"), std::string::npos) << train.err;
  EXPECT_NE(train.err.find("the newest valid checkpoint is checkpoints/step_100.ckpt"), std::string::npos) << train.err;

  // The error event, the failed summary with its divergence, and no checkpoint after the last good one.
  const std::string events = readText(dir / "run" / "events.jsonl");
  EXPECT_NE(events.find("\"type\":\"error\",\"reason\":\"diverged\",\"statistic\":\"train/"), std::string::npos)
      << events;
  const std::string summary = readText(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"status\":\"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"last_good_checkpoint\":\"checkpoints/step_100.ckpt\""), std::string::npos) << summary;
  std::vector<std::string> checkpoints;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "run" / "checkpoints"))
    checkpoints.push_back(entry.path().filename().string());
  EXPECT_EQ(checkpoints, std::vector<std::string>{"step_100.ckpt"});

  // That checkpoint is finite and loads: eval plays it.
  const ProcessResult eval = runRobodojo({"eval", "run/checkpoints/step_100.ckpt", "--episodes", "1"}, dir.path());
  EXPECT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_NE(eval.out.find("mean return"), std::string::npos) << eval.out;
}

}  // namespace
}  // namespace dojo::cli_test
