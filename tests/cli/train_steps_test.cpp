// `robodojo train --steps N` when N is no multiple of the agents one env step advances: the run
// goes on to the next whole env step, and the closing line and summary.json say so.
#include <gtest/gtest.h>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

TEST(CliTrainSteps, RoundingUpToAWholeEnvStepIsReported) {
  ScratchDir dir;
  // The cartpole PPO preset steps 8 envs at once: 10 requested steps become 16.
  const ProcessResult train =
      runRobodojo({"train", "--scene", "cartpole", "--algo", "ppo", "--steps", "10", "--out", "run"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;
  EXPECT_NE(train.out.find("finished: 16 steps (requested 10; every env step advances all 8 agents, so the run "
                           "ended at the next multiple of 8)"),
            std::string::npos)
      << train.out;
  const std::string summary = readText(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"steps\":16,\"total_steps\":10,\"steps_per_env_step\":8"), std::string::npos) << summary;

  // A request that is a multiple needs no explanation.
  const ProcessResult exact =
      runRobodojo({"train", "--scene", "cartpole", "--algo", "ppo", "--steps", "16", "--out", "exact"}, dir.path());
  ASSERT_EQ(exact.exitCode, 0) << exact.err;
  EXPECT_NE(exact.out.find("finished: 16 steps, "), std::string::npos) << exact.out;
}

}  // namespace
}  // namespace dojo::cli_test
