// VecEnv: column-wise stepping, auto-reset, episode summaries, seeding, parameters, save/load.
#include <gtest/gtest.h>

#include "core/base/binary_io.h"
#include "core/env/time_limit_env.h"
#include "core/env/vec_env.h"
#include "test_envs.h"

namespace dojo::core {
namespace {

using testing::CountingEnv;
using testing::countingEnvs;

TEST(VecEnv, BehaviourAndBatchShapes) {
  VecEnv env(countingEnvs({2, 3, 4}), "counter");
  ASSERT_EQ(env.numBehaviours(), 1);
  const BehaviourInfo& info = env.behaviour(0);
  EXPECT_EQ(info.name, "counter");
  EXPECT_EQ(info.numAgents, 3);
  EXPECT_TRUE(info.definesSuccess);
  ASSERT_EQ(info.rewardTerms.size(), 2u);
  AgentBatch& batch = env.batch(0);
  EXPECT_EQ(batch.observations.rows(), 2);
  EXPECT_EQ(batch.observations.cols(), 3);
  EXPECT_EQ(batch.actions.rows(), 1);
  EXPECT_EQ(batch.rewardTerms.rows(), 2);
  EXPECT_EQ(batch.terminated.size(), 3u);
  EXPECT_THROW(env.step(), std::logic_error);
}

TEST(VecEnv, AutoResetsAndReportsEpisodeSummaries) {
  VecEnv env(countingEnvs({2, 3}));
  env.reset(10);
  AgentBatch& batch = env.batch(0);
  batch.actions << 0.5f, 1.0f;

  // Step 1: nothing ends.
  env.step();
  EXPECT_TRUE(batch.finishedEpisodes.empty());
  EXPECT_FLOAT_EQ(batch.rewards[0], 0.5f + 0.5f);
  EXPECT_FLOAT_EQ(batch.rewards[1], 1.0f + 0.5f);
  EXPECT_EQ(batch.rewardTerms(0, 1), 1.0);
  EXPECT_EQ(batch.observations(0, 0), 1.0f);

  // Step 2: agent 0's 2-step episode ends; its final observation is kept and it restarts.
  const float startBefore = batch.observations(1, 0);
  batch.actions << -1.0f, 1.0f;
  env.step();
  EXPECT_TRUE(batch.terminated[0]);
  EXPECT_FALSE(batch.terminated[1]);
  EXPECT_FALSE(batch.truncated[0]);
  EXPECT_EQ(batch.finalObservations(0, 0), 2.0f);
  EXPECT_EQ(batch.finalObservations(1, 0), startBefore);
  EXPECT_EQ(batch.observations(0, 0), 0.0f);
  EXPECT_NE(batch.observations(1, 0), startBefore);
  ASSERT_EQ(batch.finishedEpisodes.size(), 1u);
  const EpisodeSummary& summary = batch.finishedEpisodes[0];
  EXPECT_EQ(summary.agent, 0);
  EXPECT_EQ(summary.length, 2);
  EXPECT_DOUBLE_EQ(summary.episodeReturn, (0.5 + 0.5) + (-1.0 + 0.5));
  EXPECT_FALSE(summary.truncated);
  EXPECT_FALSE(summary.success);
  ASSERT_EQ(summary.termSums.size(), 2);
  EXPECT_DOUBLE_EQ(summary.termSums[0], -0.5);
  EXPECT_DOUBLE_EQ(summary.termSums[1], 2.0);

  // Step 3: agent 1 ends with success (an action above 0.9 was taken); agent 0's new episode goes on.
  env.step();
  ASSERT_EQ(batch.finishedEpisodes.size(), 1u);
  EXPECT_EQ(batch.finishedEpisodes[0].agent, 1);
  EXPECT_EQ(batch.finishedEpisodes[0].length, 3);
  EXPECT_TRUE(batch.finishedEpisodes[0].success);
  EXPECT_DOUBLE_EQ(batch.finishedEpisodes[0].episodeReturn, 3 * 1.5);
  EXPECT_EQ(batch.observations(0, 0), 1.0f);

  // Step 4: agent 0 ends its second episode, with only that episode's sums.
  env.step();
  ASSERT_EQ(batch.finishedEpisodes.size(), 1u);
  EXPECT_EQ(batch.finishedEpisodes[0].agent, 0);
  EXPECT_DOUBLE_EQ(batch.finishedEpisodes[0].episodeReturn, 2 * (-1.0 + 0.5));
}

TEST(VecEnv, SeedsCopyIWithSeedPlusIAndContinuesStreamsOnAutoReset) {
  VecEnv env(countingEnvs({1, 1, 1}));
  env.reset(100);
  const Eigen::MatrixXf first = env.batch(0).observations;
  env.step();
  const Eigen::MatrixXf second = env.batch(0).observations;
  // A later reset continues the streams too (whatever seed it is given).
  env.reset(100);
  const Eigen::MatrixXf third = env.batch(0).observations;
  for (int i = 0; i < 3; ++i) {
    CountingEnv single(1);
    Eigen::VectorXf obs;
    single.reset(100 + i, obs);
    EXPECT_EQ(obs[1], first(1, i)) << "copy " << i;
    single.reset(std::nullopt, obs);
    EXPECT_EQ(obs[1], second(1, i)) << "copy " << i;
    single.reset(std::nullopt, obs);
    EXPECT_EQ(obs[1], third(1, i)) << "copy " << i;
  }
  // A new VecEnv with the same seed starts the same episodes.
  VecEnv again(countingEnvs({1, 1, 1}));
  again.reset(100);
  EXPECT_EQ(again.batch(0).observations, first);
}

TEST(VecEnv, TimeLimitTruncationIsReported) {
  std::vector<std::unique_ptr<Env>> envs;
  envs.push_back(std::make_unique<TimeLimitEnv>(std::make_unique<CountingEnv>(100), 2));
  VecEnv env(std::move(envs));
  env.reset(1);
  env.step();
  env.step();
  EXPECT_TRUE(env.batch(0).truncated[0]);
  EXPECT_FALSE(env.batch(0).terminated[0]);
  ASSERT_EQ(env.batch(0).finishedEpisodes.size(), 1u);
  EXPECT_TRUE(env.batch(0).finishedEpisodes[0].truncated);
  EXPECT_EQ(env.batch(0).finishedEpisodes[0].length, 2);
}

TEST(VecEnv, SceneParamsApplyAtEachCopysNextEpisode) {
  VecEnv env(countingEnvs({2, 3}));
  env.reset(1);
  ParamSet params(CountingEnv::specs());
  params.set("episode_length", 1LL);
  env.step();
  env.setSceneParams(params);
  // Running episodes keep their length: agent 0 ends at 2, agent 1 at 3.
  env.step();
  EXPECT_TRUE(env.batch(0).terminated[0]);
  EXPECT_FALSE(env.batch(0).terminated[1]);
  env.step();
  EXPECT_TRUE(env.batch(0).terminated[0]);  // new length 1
  EXPECT_TRUE(env.batch(0).terminated[1]);
  env.step();
  EXPECT_TRUE(env.batch(0).terminated[0]);
  EXPECT_TRUE(env.batch(0).terminated[1]);
}

TEST(VecEnv, RewardWeightsApplyToEveryCopyAndAreChecked) {
  VecEnv env(countingEnvs({5, 5}));
  env.setRewardWeights(0, Eigen::Vector2d(0.0, 2.0));
  env.reset(1);
  env.step();
  EXPECT_FLOAT_EQ(env.batch(0).rewards[0], 2.0f);
  EXPECT_FLOAT_EQ(env.batch(0).rewards[1], 2.0f);
  EXPECT_THROW(env.setRewardWeights(0, Eigen::Vector3d::Ones()), InputError);
}

TEST(VecEnv, SaveLoadContinuesIdentically) {
  VecEnv env(countingEnvs({3, 4, 5}));
  env.reset(3);
  Rng rng(1);
  auto randomActions = [&](AgentBatch& batch) {
    for (Eigen::Index i = 0; i < batch.actions.cols(); ++i)
      batch.actions(0, i) = static_cast<float>(rng.uniform(-1, 1));
  };
  for (int i = 0; i < 4; ++i) {
    randomActions(env.batch(0));
    env.step();
  }
  BinaryWriter out;
  env.save(out);
  const Rng::State actionState = rng.state();

  std::vector<Eigen::MatrixXf> observations;
  std::vector<double> returns;
  for (int i = 0; i < 12; ++i) {
    randomActions(env.batch(0));
    env.step();
    observations.push_back(env.batch(0).observations);
    for (const auto& s : env.batch(0).finishedEpisodes) returns.push_back(s.episodeReturn);
  }

  VecEnv restored(countingEnvs({3, 4, 5}));
  BinaryReader in(out.bytes(), "vec env test");
  restored.load(in);
  EXPECT_TRUE(in.atEnd());
  rng.setState(actionState);
  std::vector<double> restoredReturns;
  for (int i = 0; i < 12; ++i) {
    randomActions(restored.batch(0));
    restored.step();
    ASSERT_EQ(restored.batch(0).observations, observations[static_cast<std::size_t>(i)]) << "step " << i;
    for (const auto& s : restored.batch(0).finishedEpisodes) restoredReturns.push_back(s.episodeReturn);
  }
  EXPECT_EQ(restoredReturns, returns);

  // A payload for another number of copies is refused.
  VecEnv wrong(countingEnvs({3, 4}));
  BinaryReader again(out.bytes(), "vec env test");
  EXPECT_THROW(wrong.load(again), InputError);
  BinaryReader truncated(out.bytes().substr(0, out.bytes().size() / 2), "vec env test");
  EXPECT_THROW(restored.load(truncated), InputError);
}

}  // namespace
}  // namespace dojo::core
