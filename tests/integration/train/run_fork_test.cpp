// Forks and continuations from checkpoints: a fork without edits reproduces the parent's rows, a
// fork records its parent and logs its edits, Restart keys are refused without leaving a folder,
// continuing from an older checkpoint replays the same rows; the run lock tells live from dead.

#include <gtest/gtest.h>

#include <fstream>

#include "core/base/input_error.h"
#include "core/train/run_fork.h"
#include "core/train/run_lock.h"
#include "core/train/session.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::configFromText;
using testing::readLines;
using testing::ScratchDir;
using testing::smallRunYaml;
using testing::withoutWallTime;

// Trains a fresh run of `config` in `dir` to the end.
void train(const RunConfig& config, const std::filesystem::path& dir) {
  Session session(testing::catalog(), config, dir);
  session.start();
  session.wait();
}

// Runs a prepared session to the end.
void finish(std::unique_ptr<Session> session) {
  session->start();
  session->wait();
}

std::string text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RunFork, WithoutEditsReproducesTheParentsRows) {
  ScratchDir dir;
  const RunConfig config = configFromText(testing::catalog(), smallRunYaml(1200));
  train(config, dir / "parent");
  finish(forkRun(testing::catalog(), dir / "parent", dir / "parent/checkpoints/step_400.ckpt", config, dir / "fork"));
  for (const char* log : {"metrics.csv", "train.csv", "eval.csv"})
    EXPECT_EQ(withoutWallTime(dir / "parent" / log), withoutWallTime(dir / "fork" / log)) << log;
  const std::string parent = text(dir / "fork/parent.json");
  EXPECT_NE(parent.find("\"run\":\"parent\""), std::string::npos) << parent;
  EXPECT_NE(parent.find("\"checkpoint\":\"checkpoints/step_400.ckpt\",\"step\":400,\"edits\":[]"), std::string::npos)
      << parent;
}

TEST(RunFork, LogsItsEditsAsParamEventsAndAppliesThem) {
  ScratchDir dir;
  const RunConfig config = configFromText(testing::catalog(), smallRunYaml(800));
  train(config, dir / "parent");
  RunConfig edited = checkpointConfig(testing::catalog(), dir / "parent/checkpoints/step_800.ckpt");
  edited.algorithm.set("learning_rate", ParamValue(2.5e-4));
  edited.trainer.set("steps", ParamValue(1600LL));
  ASSERT_EQ(configDifferences(config, edited).size(), 2u);
  finish(forkRun(testing::catalog(), dir / "parent", dir / "parent/checkpoints/step_800.ckpt", edited, dir / "fork"));

  // The fork event follows the parent's history; both edits are logged at the fork step.
  const auto events = readLines(dir / "fork/events.jsonl");
  const auto parentEvents = readLines(dir / "parent/events.jsonl");
  ASSERT_GT(events.size(), parentEvents.size());
  EXPECT_NE(events[parentEvents.size()].find("\"type\":\"fork\""), std::string::npos);
  std::string all;
  for (const auto& line : events) all += line + "\n";
  EXPECT_NE(all.find("\"step\":800,\"type\":\"param\",\"section\":\"algorithm\",\"key\":\"learning_rate\",\"old\":0."
                     "001,\"new\":0.00025"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("\"key\":\"steps\",\"old\":800,\"new\":1600"), std::string::npos);
  EXPECT_NE(text(dir / "fork/summary.json").find("\"steps\":1600"), std::string::npos);
  EXPECT_NE(text(dir / "fork/config.yaml").find("learning_rate: 0.00025"), std::string::npos);
  // The parent is untouched.
  EXPECT_NE(text(dir / "parent/summary.json").find("\"steps\":800"), std::string::npos);
}

TEST(RunFork, RefusesRestartKeysAndLeavesNoFolder) {
  ScratchDir dir;
  const RunConfig config = configFromText(testing::catalog(), smallRunYaml(400));
  train(config, dir / "parent");
  RunConfig edited = config;
  edited.trainer.set("n_envs", ParamValue(4LL));
  try {
    forkRun(testing::catalog(), dir / "parent", dir / "parent/checkpoints/step_400.ckpt", edited, dir / "fork");
    FAIL() << "a Restart key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trainer.n_envs"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "fork"));
  // A corrupt checkpoint is named.
  { std::ofstream(dir / "bad.ckpt") << "DOJOCKPT garbage"; }
  try {
    forkRun(testing::catalog(), dir / "parent", dir / "bad.ckpt", config, dir / "fork");
    FAIL() << "a corrupt checkpoint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.ckpt"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "fork"));
}

TEST(RunFork, ContinueFromAnOlderCheckpointReplaysTheSameRows) {
  ScratchDir dir;
  const RunConfig config = configFromText(testing::catalog(), smallRunYaml(1200));
  train(config, dir / "reference");
  train(config, dir / "run");
  finish(continueRun(testing::catalog(), dir / "run", dir / "run/checkpoints/step_400.ckpt"));
  for (const char* log : {"metrics.csv", "train.csv", "eval.csv"})
    EXPECT_EQ(withoutWallTime(dir / "reference" / log), withoutWallTime(dir / "run" / log)) << log;
  EXPECT_NE(
      text(dir / "run/events.jsonl").find("\"resume_from_checkpoint\",\"checkpoint\":\"checkpoints/step_400.ckpt\""),
      std::string::npos);
}

TEST(RunLock, HeldWhileItsProcessLivesAndStaleAfterACrash) {
  ScratchDir dir;
  {
    RunLock lock(dir.path());
    EXPECT_TRUE(isRunLockHeld(dir.path()));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / kRunLockFileName));
  EXPECT_FALSE(isRunLockHeld(dir.path()));
  // A lock left by a process that no longer exists (pid beyond the kernel's limit).
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  { std::ofstream(dir / kRunLockFileName) << "999999999\n" << host << "\n"; }
  EXPECT_FALSE(isRunLockHeld(dir.path()));
  { std::ofstream(dir / kRunLockFileName) << "not a pid\n"; }
  EXPECT_FALSE(isRunLockHeld(dir.path()));
}

}  // namespace
}  // namespace dojo::core
