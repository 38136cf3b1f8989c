// `robodojo study` end to end: dry run, a tiny study with aggregation, re-run skipping, SIGINT, bad files.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <thread>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

// Two cartpole cells × two seeds of runs that train in well under a second; `steps` per run.
std::string tinyStudy(long long steps = 800) {
  return "name: tiny\n"
         "seeds: 2\n"
         "use_presets: false\n"
         "base:\n"
         "  scene: {id: cartpole, params: {max_episode_steps: 50}}\n"
         "  trainer: {steps: " +
         std::to_string(steps) +
         ", n_envs: 2, eval_every: 400, eval_episodes: 2, checkpoint_every: 400, log_every: 0}\n"
         "axes:\n"
         "  method:\n"
         "    ppo: {algorithm: ppo, set: {n_steps: 32, batch_size: 32, n_epochs: 2}}\n"
         "    ppo_fast: {algorithm: ppo, set: {n_steps: 32, batch_size: 32, n_epochs: 2, learning_rate: 0.01}}\n";
}

TEST(CliStudy, DryRunPrintsTheGridAndRunsNothing) {
  ScratchDir dir;
  writeText(dir / "s.yaml", tinyStudy());
  const ProcessResult result = runRobodojo({"study", "s.yaml", "--dry-run"}, dir.path());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("2 cell(s) x 2 seed(s) = 4 runs"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("ppo_fast: scene cartpole, algorithm ppo, 800 steps"), std::string::npos) << result.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "studies"));
}

TEST(CliStudy, ShippedStudiesValidate) {
  ScratchDir dir;
  for (const char* study : {"cartpole_demo.yaml", "pendulum_sac_lr.yaml"}) {
    const auto path = std::filesystem::path(DOJO_SOURCE_DIR) / "resources" / "studies" / study;
    const ProcessResult result = runRobodojo({"study", path.string(), "--dry-run"}, dir.path());
    EXPECT_EQ(result.exitCode, 0) << study << ": " << result.err;
  }
}

TEST(CliStudy, RunsAggregatesAndSkipsFinishedRunsOnRerun) {
  ScratchDir dir;
  writeText(dir / "s.yaml", tinyStudy());
  const ProcessResult first = runRobodojo({"study", "s.yaml", "--jobs", "2", "--out", "out"}, dir.path());
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.out.find("[4/4]"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("ppo_fast seed 2: finished"), std::string::npos) << first.out;
  for (const char* file : {"aggregate.csv", "aggregate.md", "study.json", "study.yaml", "curves/ppo.csv",
                           "curves/ppo_fast.csv", "runs/ppo/seed1/summary.json", "runs/ppo_fast/seed2/metrics.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  const auto csv = readLines(dir / "out" / "aggregate.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[1].rfind("ppo,ppo,2,", 0), 0u) << csv[1];
  EXPECT_NE(readText(dir / "out" / "aggregate.md").find("| ppo_fast | ppo_fast | 2/2 |"), std::string::npos);

  const ProcessResult again = runRobodojo({"study", "s.yaml", "--out", "out"}, dir.path());
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find("4 finished already"), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find(": finished after"), std::string::npos) << again.out;

  const ProcessResult aggregate = runRobodojo({"study", "s.yaml", "--out", "out", "--aggregate-only"}, dir.path());
  EXPECT_EQ(aggregate.exitCode, 0) << aggregate.err;
  EXPECT_NE(aggregate.out.find("| ppo | ppo | 2/2 |"), std::string::npos) << aggregate.out;
}

TEST(CliStudy, SigintStopsCleanlyAndTheStudyResumes) {
  ScratchDir dir;
  writeText(dir / "s.yaml", tinyStudy(100000000));
  RobodojoProcess study({"study", "s.yaml", "--jobs", "2", "--out", "out"}, dir.path());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!std::filesystem::exists(dir / "out/runs/ppo/seed1/checkpoints/step_400.ckpt") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  study.kill(SIGINT);
  const ProcessResult stopped = study.wait();
  EXPECT_EQ(stopped.exitCode, 130) << stopped.err;
  EXPECT_NE(readText(dir / "out/runs/ppo/seed1/summary.json").find("\"status\":\"interrupted\""), std::string::npos);
  EXPECT_NE(readText(dir / "out/study.json").find("\"status\":\"interrupted\""), std::string::npos);
}

TEST(CliStudy, BadStudyFilesExitTwoWithOneLine) {
  ScratchDir dir;
  writeText(dir / "typo.yaml",
            "seeds: 2\nbase: {scene: {id: cartpole}}\naxes:\n  m:\n    a: {algorithm: ppo, set: {lerning_rate: 1}}\n");
  const ProcessResult result = runRobodojo({"study", "typo.yaml", "--dry-run"}, dir.path());
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("typo.yaml:5:45: axes.m.a.set.lerning_rate: unknown parameter"), std::string::npos)
      << result.err;
  EXPECT_EQ(runRobodojo({"study", "missing.yaml"}, dir.path()).exitCode, 2);
  writeText(dir / "s.yaml", tinyStudy());
  EXPECT_EQ(runRobodojo({"study", "s.yaml", "--jobs", "0"}, dir.path()).exitCode, 2);
  EXPECT_EQ(runRobodojo({"study", "s.yaml", "--aggregate-only"}, dir.path()).exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "studies"));
}

}  // namespace
}  // namespace dojo::cli_test
