// Physics blow-ups: a huge injected force makes the URDF arm exceed a stability bound;
// the step is truncated with the reason, VecEnv hands the learner the last stable observation and
// a finite reward, and a session logs each such episode as a sim_unstable event.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/atomic_file.h"
#include "core/env/vec_env.h"
#include "core/train/session.h"
#include "scenes/urdf_reach/urdf_reach_env.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

// The drawable index of the arm's tool link.
int toolDrawable(const core::Env& env) {
  const auto bodies = env.renderDescription().bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == "arm/tool") return static_cast<int>(i);
  return -1;
}

// The arm with a joint-speed bound of 1 rad/s: its fixed base and Bullet's cap on multibody joint
// speeds keep even a huge push far below the default bounds, which only a real blow-up reaches.
UrdfReachConfig tightConfig() {
  UrdfReachConfig config;
  config.stability.maxAngularSpeed = 1.0;
  return config;
}

// A push far beyond anything the arm's motors can hold: 1e9 N on the tool.
core::ExternalPush hugePush(const core::Env& env) {
  core::PoseSnapshot poses;
  env.poses(poses);
  const int tool = toolDrawable(env);
  return {.body = tool, .point = poses.poses[static_cast<std::size_t>(tool)].position, .force = {0.0f, 1e9f, 0.0f}};
}

TEST(SimStability, AnInjectedHugeForceTruncatesTheStepWithTheReason) {
  UrdfReachEnv env{tightConfig()};
  Eigen::VectorXf observation;
  env.reset(3, observation);
  core::StepResult out;
  // Ordinary steps stay within the bounds.
  for (int s = 0; s < 20; ++s) {
    env.step(Eigen::VectorXf::Zero(env.actionSpace().flatSize()), out);
    EXPECT_TRUE(out.instability.empty()) << out.instability;
    EXPECT_FALSE(out.truncated);
  }
  ASSERT_TRUE(env.applyPush(hugePush(env)));
  env.step(Eigen::VectorXf::Zero(env.actionSpace().flatSize()), out);
  EXPECT_TRUE(out.truncated);
  EXPECT_NE(out.instability.find("robot 'arm'"), std::string::npos) << out.instability;
  EXPECT_NE(out.instability.find("joint speed"), std::string::npos) << out.instability;
  EXPECT_NE(out.instability.find(" > 1"), std::string::npos) << out.instability;
}

TEST(SimStability, VecEnvKeepsTheLastStableObservationAndReportsTheEpisode) {
  std::vector<std::unique_ptr<core::Env>> copies;
  copies.push_back(std::make_unique<UrdfReachEnv>(tightConfig()));
  const core::Env& arm = *copies.front();
  core::VecEnv env(std::move(copies));
  env.reset(5);
  core::AgentBatch& batch = env.batch(0);
  batch.actions.setZero();
  env.step();
  const Eigen::VectorXf before = batch.observations.col(0);
  ASSERT_TRUE(env.applyPush(hugePush(arm)));
  env.step();
  ASSERT_EQ(batch.finishedEpisodes.size(), 1u);
  EXPECT_FALSE(batch.finishedEpisodes[0].simUnstable.empty());
  EXPECT_TRUE(batch.finishedEpisodes[0].truncated);
  EXPECT_TRUE(batch.truncated[0]);
  EXPECT_EQ(Eigen::VectorXf(batch.finalObservations.col(0)), before);
  EXPECT_TRUE(std::isfinite(batch.rewards[0]));
  EXPECT_TRUE(std::isfinite(batch.finishedEpisodes[0].episodeReturn));
  // The next step is an ordinary one of the fresh episode.
  env.step();
  EXPECT_TRUE(batch.finishedEpisodes.empty());
}

TEST(SimStability, ASessionLogsEpisodesEndedByABoundAsSimUnstableEvents) {
  // A bound the random arm exceeds: joint speeds above 1 rad/s count as unstable here.
  core::testing::ScratchDir dir;
  const core::RunConfig config = core::testing::configFromText(
      core::testing::catalog(),
      "scene: {id: urdf_reach, params: {unstable_angular_speed: 1}}\n"
      "algorithm: {id: random}\n"
      "trainer: {seed: 2, steps: 300, n_envs: 1, eval_every: 0, checkpoint_every: 0, log_every: 0}\n");
  core::Session session(core::testing::catalog(), config, dir / "run");
  session.start();
  session.wait();
  ASSERT_EQ(session.state().status, core::RunStatus::Finished) << session.state().error;
  int unstable = 0;
  for (const std::string& line : core::testing::readLines(dir / "run" / "events.jsonl"))
    if (line.find("\"type\":\"sim_unstable\"") != std::string::npos) {
      ++unstable;
      EXPECT_NE(line.find("\"reason\":\"robot 'arm'"), std::string::npos) << line;
      EXPECT_NE(line.find("\"behaviour\":\"agent\""), std::string::npos) << line;
    }
  EXPECT_GT(unstable, 0);
  // With the default bounds the same run has none.
  core::testing::ScratchDir other;
  const core::RunConfig plain = core::testing::configFromText(
      core::testing::catalog(),
      "scene: {id: urdf_reach}\nalgorithm: {id: random}\n"
      "trainer: {seed: 2, steps: 300, n_envs: 1, eval_every: 0, checkpoint_every: 0, log_every: 0}\n");
  core::Session quiet(core::testing::catalog(), plain, other / "run");
  quiet.start();
  quiet.wait();
  EXPECT_EQ(core::readWholeFile(other / "run" / "events.jsonl").find("sim_unstable"), std::string::npos);
}

}  // namespace
}  // namespace dojo::scenes
