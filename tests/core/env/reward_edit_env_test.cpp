// RewardEditEnv: the terminal term on termination but not on truncation, scaling and the bound of
// the learner's reward, unscaled metrics, weights and bad options.
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "core/env/reward_edit_env.h"
#include "core/env/time_limit_env.h"
#include "core/env/vec_env.h"
#include "test_envs.h"

namespace dojo::core {
namespace {

using testing::CountingEnv;

// Agent 0 terminates after 3 steps; agent 1 is truncated by a 2-step limit; agent 2 terminates on
// the limit's own step (terminated and truncated). Every step pays 1 (0.5 · 1 + 0.5 · 1 at action 0.5).
std::unique_ptr<RewardEditEnv> editedEnv(const RewardEdits& edits) {
  std::vector<std::unique_ptr<Env>> envs;
  envs.push_back(std::make_unique<CountingEnv>(3));
  envs.push_back(std::make_unique<TimeLimitEnv>(std::make_unique<CountingEnv>(10), 2));
  envs.push_back(std::make_unique<TimeLimitEnv>(std::make_unique<CountingEnv>(2), 2));
  auto env = std::make_unique<RewardEditEnv>(std::make_unique<VecEnv>(std::move(envs)), edits);
  env->reset(7);
  env->batch(0).actions.setConstant(0.5f);
  return env;
}

const EpisodeSummary* summaryOf(const AgentBatch& batch, int agent) {
  for (const auto& summary : batch.finishedEpisodes)
    if (summary.agent == agent) return &summary;
  return nullptr;
}

TEST(RewardEditEnv, TerminalRewardIsATermOnTerminationOnly) {
  auto env = editedEnv({.terminalReward = -1.0});
  const BehaviourInfo& info = env->behaviour(0);
  ASSERT_EQ(info.rewardTerms.size(), 3u);
  EXPECT_EQ(info.rewardTerms[2].key, "terminal");
  EXPECT_DOUBLE_EQ(info.rewardTerms[2].defaultWeight, -1.0);

  // Step 1: nobody ends. Step 2: agent 1 truncated (no penalty), agent 2 terminated on the limit's step.
  env->step();
  const AgentBatch& batch = env->batch(0);
  EXPECT_EQ(batch.rewards, Eigen::Vector3f::Ones());
  EXPECT_EQ(batch.rewardTerms.row(2), Eigen::RowVector3d::Zero());
  env->step();
  EXPECT_FLOAT_EQ(batch.rewards[0], 1.0f);
  EXPECT_FLOAT_EQ(batch.rewards[1], 1.0f);
  EXPECT_FLOAT_EQ(batch.rewards[2], 0.0f);
  EXPECT_FLOAT_EQ(batch.rawRewards[2], 0.0f);
  EXPECT_EQ(batch.rewardTerms.row(2), Eigen::RowVector3d(0.0, 0.0, 1.0));
  const EpisodeSummary* truncated = summaryOf(batch, 1);
  const EpisodeSummary* crashedAtLimit = summaryOf(batch, 2);
  ASSERT_NE(truncated, nullptr);
  ASSERT_NE(crashedAtLimit, nullptr);
  EXPECT_DOUBLE_EQ(truncated->episodeReturn, 2.0);
  EXPECT_EQ(truncated->termSums, Eigen::Vector3d(1.0, 2.0, 0.0));
  EXPECT_DOUBLE_EQ(crashedAtLimit->episodeReturn, 1.0);
  EXPECT_EQ(crashedAtLimit->termSums, Eigen::Vector3d(1.0, 2.0, 1.0));
  // Step 3: agent 0 terminates; its return is 3 − 1 and equals Σ weight · term sum.
  env->step();
  const EpisodeSummary* crashed = summaryOf(batch, 0);
  ASSERT_NE(crashed, nullptr);
  EXPECT_DOUBLE_EQ(crashed->episodeReturn, 2.0);
  EXPECT_DOUBLE_EQ(crashed->termSums.dot(Eigen::Vector3d(1.0, 0.5, -1.0)), crashed->episodeReturn);
}

TEST(RewardEditEnv, ScaleAndBoundChangeOnlyTheLearnersReward) {
  auto scaled = editedEnv({.rewardScale = 0.5});
  scaled->step();
  EXPECT_EQ(scaled->batch(0).rewards, Eigen::Vector3f::Constant(0.5f));
  EXPECT_EQ(scaled->batch(0).rawRewards, Eigen::Vector3f::Ones());
  EXPECT_EQ(scaled->behaviour(0).rewardTerms.size(), 2u);  // no terminal term without a terminal reward

  // Penalty first, then scale, then bound: (1 − 3) · 0.5 = −1 → −0.4; 1 · 0.5 → 0.4.
  auto bounded = editedEnv({.terminalReward = -3.0, .rewardScale = 0.5, .rewardBound = 0.4});
  bounded->step();
  bounded->step();
  const AgentBatch& batch = bounded->batch(0);
  EXPECT_FLOAT_EQ(batch.rewards[0], 0.4f);
  EXPECT_FLOAT_EQ(batch.rewards[2], -0.4f);
  EXPECT_FLOAT_EQ(batch.rawRewards[2], -2.0f);
  const EpisodeSummary* crashed = summaryOf(batch, 2);
  ASSERT_NE(crashed, nullptr);
  EXPECT_DOUBLE_EQ(crashed->episodeReturn, -1.0);  // unscaled: 1 + 1 − 3
}

TEST(RewardEditEnv, WeightsReachTheSceneAndTheTerminalTerm) {
  auto env = editedEnv({.terminalReward = -1.0});
  env->setRewardWeights(0, Eigen::Vector3d(0.0, 1.0, -5.0));
  env->step();
  env->step();
  EXPECT_FLOAT_EQ(env->batch(0).rewards[0], 1.0f);         // 0 · 0.5 + 1 · 1
  EXPECT_FLOAT_EQ(env->batch(0).rewards[2], 1.0f - 5.0f);  // and the new terminal weight
}

TEST(RewardEditEnv, RefusesBadOptions) {
  EXPECT_THROW(editedEnv({.rewardScale = 0.0}), InputError);
  EXPECT_THROW(editedEnv({.rewardBound = -1.0}), InputError);
}

TEST(RewardEdits, DefaultsChangeNothing) {
  EXPECT_FALSE(RewardEdits{}.active());
  EXPECT_TRUE(RewardEdits{.terminalReward = -1.0}.active());
  EXPECT_TRUE(RewardEdits{.rewardScale = 0.01}.active());
  EXPECT_TRUE(RewardEdits{.rewardBound = 1.0}.active());
}

}  // namespace
}  // namespace dojo::core
