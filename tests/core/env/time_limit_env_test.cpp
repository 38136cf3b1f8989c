// TimeLimitEnv: Gymnasium TimeLimit semantics, forwarding, snapshots.
#include <gtest/gtest.h>

#include "core/env/time_limit_env.h"
#include "test_envs.h"

namespace dojo::core {
namespace {

using testing::CountingEnv;

TEST(TimeLimitEnv, TruncatesOnTheStepThatReachesTheLimit) {
  TimeLimitEnv env(std::make_unique<CountingEnv>(100), 4);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  for (int step = 1; step <= 4; ++step) {
    env.step(Eigen::VectorXf::Zero(1), result);
    EXPECT_FALSE(result.terminated);
    EXPECT_EQ(result.truncated, step == 4) << "step " << step;
  }
  // A new episode starts counting again.
  env.reset(std::nullopt, obs);
  env.step(Eigen::VectorXf::Zero(1), result);
  EXPECT_FALSE(result.truncated);
  EXPECT_EQ(env.elapsedSteps(), 1);
}

TEST(TimeLimitEnv, TerminationOnTheLastStepIsAlsoATruncationAsInGymnasium) {
  TimeLimitEnv env(std::make_unique<CountingEnv>(3), 3);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  for (int step = 0; step < 3; ++step) env.step(Eigen::VectorXf::Zero(1), result);
  EXPECT_TRUE(result.terminated);
  EXPECT_TRUE(result.truncated);
}

TEST(TimeLimitEnv, ForwardsSpacesTermsAndRewardWeights) {
  TimeLimitEnv env(std::make_unique<CountingEnv>(10), 5);
  EXPECT_EQ(env.observationSpace().flatSize(), 2);
  EXPECT_EQ(env.rewardTerms().size(), 2u);
  EXPECT_TRUE(env.definesSuccess());
  EXPECT_EQ(env.rewardWeights(), Eigen::Vector2d(1.0, 0.5));
  env.setRewardWeights(Eigen::Vector2d(2.0, -1.0));
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  env.step(Eigen::VectorXf::Constant(1, 0.25f), result);
  EXPECT_DOUBLE_EQ(result.reward, 2.0 * 0.25 - 1.0);
}

TEST(TimeLimitEnv, SnapshotKeepsElapsedSteps) {
  TimeLimitEnv env(std::make_unique<CountingEnv>(100), 5);
  Eigen::VectorXf obs;
  StepResult result;
  env.reset(1, obs);
  for (int i = 0; i < 3; ++i) env.step(Eigen::VectorXf::Zero(1), result);
  const std::string snapshot = env.snapshot();
  TimeLimitEnv other(std::make_unique<CountingEnv>(100), 5);
  other.restore(snapshot);
  EXPECT_EQ(other.elapsedSteps(), 3);
  other.step(Eigen::VectorXf::Zero(1), result);
  EXPECT_FALSE(result.truncated);
  other.step(Eigen::VectorXf::Zero(1), result);
  EXPECT_TRUE(result.truncated);
  EXPECT_EQ(result.observation[0], 5.0f);
  EXPECT_THROW(other.restore(snapshot.substr(0, 10)), InputError);
}

TEST(TimeLimitEnv, ParamsChangeTheLimit) {
  TimeLimitEnv env(std::make_unique<CountingEnv>(100), 5);
  ParamSpec spec;
  spec.key = "max_episode_steps";
  spec.type = ParamType::Int;
  spec.defaultValue = 2LL;
  spec.min = 0;
  env.setParams(ParamSet({spec}));
  EXPECT_EQ(env.maxEpisodeSteps(), 2);
  EXPECT_THROW(TimeLimitEnv(std::make_unique<CountingEnv>(1), 0), InputError);
}

}  // namespace
}  // namespace dojo::core
