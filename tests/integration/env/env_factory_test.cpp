// The env pipeline on real scenes: time limit, weights, normalizer, save/load, no allocation.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "core/base/binary_io.h"
#include "core/env/env_factory.h"
#include "core/env/scene_registry.h"
#include "core/env/vec_normalize.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

const SceneEntry& scene(const std::string& id) { return testing::catalog().scenes.find(id, {}, "scene"); }

ParamSet paramsOf(const SceneEntry& entry) { return ParamSet(entry.paramSpecs()); }

// Random actions from the behaviour's action space, one column per agent.
void randomActions(AgentBatchEnv& env, Rng& rng) {
  const Space& space = env.behaviour(0).actionSpace;
  AgentBatch& batch = env.batch(0);
  for (Eigen::Index i = 0; i < batch.actions.cols(); ++i)
    for (Eigen::Index k = 0; k < batch.actions.rows(); ++k) {
      if (space.kind == Space::Kind::Box)
        batch.actions(k, i) = static_cast<float>(rng.uniform(space.low[k], space.high[k]));
      else
        batch.actions(k, i) =
            static_cast<float>(rng.integer(static_cast<std::uint64_t>(space.nvec[static_cast<std::size_t>(k)])));
    }
}

TEST(EnvFactory, BuildsCopiesWithTheTimeLimit) {
  const SceneEntry& cartpole = scene("cartpole");
  ParamSet params = paramsOf(cartpole);
  params.set("max_episode_steps", 5LL);
  auto env = makeAgentBatchEnv(cartpole, params, {}, 3);
  ASSERT_EQ(env->behaviour(0).numAgents, 3);
  EXPECT_EQ(findNormalizer(*env), nullptr);
  env->reset(1);
  for (int i = 0; i < 5; ++i) env->step();
  // Cartpole cannot fall within 5 steps from its initial state, so every copy is truncated.
  ASSERT_EQ(env->batch(0).finishedEpisodes.size(), 3u);
  for (const auto& summary : env->batch(0).finishedEpisodes) {
    EXPECT_TRUE(summary.truncated);
    EXPECT_EQ(summary.length, 5);
    EXPECT_DOUBLE_EQ(summary.episodeReturn, 5.0);
  }
}

TEST(EnvFactory, AppliesRewardWeightsAndNormalizer) {
  const SceneEntry& pendulum = scene("pendulum");
  auto env = makeAgentBatchEnv(pendulum, paramsOf(pendulum), Eigen::Vector3d(-2.0, 0.0, 0.0), 2,
                               {.observation = true, .reward = false});
  ASSERT_NE(findNormalizer(*env), nullptr);
  env->reset(3);
  env->step();
  const AgentBatch& batch = env->batch(0);
  for (int i = 0; i < 2; ++i) EXPECT_FLOAT_EQ(batch.rawRewards[i], static_cast<float>(-2.0 * batch.rewardTerms(0, i)));
  EXPECT_THROW(makeAgentBatchEnv(pendulum, paramsOf(pendulum), Eigen::Vector2d(1, 1), 2), InputError);
  EXPECT_THROW(makeAgentBatchEnv(pendulum, paramsOf(pendulum), {}, 0), InputError);
}

TEST(EnvFactory, NormalizedVecEnvSaveLoadContinuesIdentically) {
  for (const char* id : {"cartpole", "pendulum"}) {
    const SceneEntry& entry = scene(id);
    const NormalizeOptions options{.observation = true, .reward = true};
    auto env = makeAgentBatchEnv(entry, paramsOf(entry), {}, 4, options);
    Rng rng(9);
    env->reset(42);
    for (int i = 0; i < 60; ++i) {
      randomActions(*env, rng);
      env->step();
    }
    BinaryWriter out;
    env->save(out);
    const Rng::State actionState = rng.state();

    std::vector<Eigen::MatrixXf> observations;
    std::vector<Eigen::VectorXf> rewards;
    for (int i = 0; i < 150; ++i) {
      randomActions(*env, rng);
      env->step();
      observations.push_back(env->batch(0).observations);
      rewards.push_back(env->batch(0).rewards);
    }
    const NormalizerStatistics finalStats = findNormalizer(*env)->statistics(0);

    auto restored = makeAgentBatchEnv(entry, paramsOf(entry), {}, 4, options);
    BinaryReader in(out.bytes(), "checkpoint");
    restored->load(in);
    EXPECT_TRUE(in.atEnd());
    rng.setState(actionState);
    for (int i = 0; i < 150; ++i) {
      randomActions(*restored, rng);
      restored->step();
      ASSERT_EQ(restored->batch(0).observations, observations[static_cast<std::size_t>(i)]) << id << " step " << i;
      ASSERT_EQ(restored->batch(0).rewards, rewards[static_cast<std::size_t>(i)]) << id << " step " << i;
    }
    const NormalizerStatistics restoredStats = findNormalizer(*restored)->statistics(0);
    EXPECT_EQ(restoredStats.obsMean, finalStats.obsMean);
    EXPECT_EQ(restoredStats.returnVar, finalStats.returnVar);
  }
}

TEST(EnvFactory, SteadyStateSteppingAllocatesNothing) {
  if (!testing::canCountAllocations()) GTEST_SKIP() << "allocation counting unavailable in this build";
  for (const char* id : {"cartpole", "pendulum"}) {
    for (bool normalize : {false, true}) {
      const SceneEntry& entry = scene(id);
      auto env = makeAgentBatchEnv(entry, paramsOf(entry), {}, 8, {.observation = normalize, .reward = normalize});
      Rng rng(1);
      env->reset(1);
      // Warm up past the first episode ends, then count.
      for (int i = 0; i < 600; ++i) {
        randomActions(*env, rng);
        env->step();
      }
      long long episodes = 0;
      testing::setCountingAllocations(true);
      for (int i = 0; i < 3000; ++i) {
        randomActions(*env, rng);
        env->step();
        episodes += static_cast<long long>(env->batch(0).finishedEpisodes.size());
      }
      const std::size_t allocations = testing::allocationCount();
      testing::setCountingAllocations(false);
      EXPECT_EQ(allocations, 0u) << id << (normalize ? " normalized" : "");
      EXPECT_GT(episodes, 0) << id;
    }
  }
}

}  // namespace
}  // namespace dojo::core

namespace dojo::core {
namespace {

TEST(AllocationCounter, SeesEigenAndOperatorNew) {
  if (!testing::canCountAllocations()) GTEST_SKIP() << "allocation counting unavailable in this build";
  testing::setCountingAllocations(true);
  Eigen::VectorXd v(100);
  v.setZero();
  auto p = std::make_unique<int>(3);
  const std::size_t count = testing::allocationCount();
  testing::setCountingAllocations(false);
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(v.sum() + *p, 3.0);
}

}  // namespace
}  // namespace dojo::core
