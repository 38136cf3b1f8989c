// The scene contract, checked for every scene in the registry: spaces, determinism, finite values,
// reward = Σ weight · term, exact snapshot/restore, time-limit truncation, parameters and drawing.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/base/binary_io.h"
#include "core/env/env_factory.h"
#include "core/env/scene_registry.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

class SceneContract : public ::testing::TestWithParam<std::string> {
 protected:
  const SceneEntry& entry() const { return testing::catalog().scenes.find(GetParam(), {}, "scene"); }
  ParamSet params() const { return ParamSet(entry().paramSpecs()); }
  // One copy as the pipeline builds it (with the scene's time limit).
  std::unique_ptr<Env> makeSingle() const { return makeEnv(entry(), params()); }
  void SetUp() override {
    if (!entry().create &&
        (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()).find("Single") !=
         std::string::npos))
      GTEST_SKIP() << "scene has no single-agent env";
  }
};

// Steps `env` with random actions from its space, resetting (without a seed) when an episode
// ends, and calls `visit` after each step.
template <class Visit>
void rollout(Env& env, std::uint64_t seed, int steps, Rng& actionRng, Visit visit) {
  Eigen::VectorXf observation;
  StepResult result;
  env.reset(seed, observation);
  for (int i = 0; i < steps; ++i) {
    const Eigen::VectorXf action = env.actionSpace().sample(actionRng);
    env.step(action, result);
    visit(action, result);
    if (result.terminated || result.truncated) env.reset(std::nullopt, observation);
  }
}

TEST_P(SceneContract, SingleObservationsStayInTheirSpaceAndValuesAreFinite) {
  auto env = makeSingle();
  const Space& obsSpace = env->observationSpace();
  const std::size_t terms = env->rewardTerms().size();
  ASSERT_GE(terms, 1u);
  Eigen::VectorXf first;
  env->reset(1, first);
  ASSERT_TRUE(obsSpace.contains(first)) << obsSpace.describe();
  Rng actionRng(2);
  int episodes = 0;
  rollout(*env, 3, 3000, actionRng, [&](const Eigen::VectorXf&, const StepResult& r) {
    ASSERT_TRUE(r.observation.allFinite());
    ASSERT_TRUE(obsSpace.contains(r.observation)) << r.observation.transpose();
    ASSERT_TRUE(std::isfinite(r.reward));
    ASSERT_EQ(r.rewardTerms.size(), static_cast<Eigen::Index>(terms));
    ASSERT_TRUE(r.rewardTerms.allFinite());
    episodes += r.terminated || r.truncated;
  });
  EXPECT_GT(episodes, 0);
}

TEST_P(SceneContract, SingleResetWithSeedIsDeterministic) {
  auto a = makeSingle();
  auto b = makeSingle();
  Rng rngA(5), rngB(5);
  std::vector<Eigen::VectorXf> observations;
  std::vector<double> rewards;
  rollout(*a, 77, 400, rngA, [&](const Eigen::VectorXf&, const StepResult& r) {
    observations.push_back(r.observation);
    rewards.push_back(r.reward);
  });
  std::size_t i = 0;
  rollout(*b, 77, 400, rngB, [&](const Eigen::VectorXf&, const StepResult& r) {
    ASSERT_EQ(r.observation, observations[i]) << "step " << i;
    ASSERT_EQ(r.reward, rewards[i]) << "step " << i;
    ++i;
  });
  // Re-seeding the used env starts the same episode again.
  Eigen::VectorXf again, fresh;
  a->reset(77, again);
  b->reset(77, fresh);
  EXPECT_EQ(again, fresh);
}

TEST_P(SceneContract, SingleDifferentSeedsDiffer) {
  if (!entry().resetDependsOnSeed) GTEST_SKIP() << "the first observation is fixed by design";
  auto env = makeSingle();
  Eigen::VectorXf one, two;
  env->reset(1, one);
  env->reset(2, two);
  EXPECT_NE(one, two);
}

TEST_P(SceneContract, SingleRewardIsWeightedSumOfTerms) {
  auto env = makeSingle();
  const auto& terms = env->rewardTerms();
  // The default weights reproduce the reference reward.
  ASSERT_EQ(env->rewardWeights().size(), static_cast<Eigen::Index>(terms.size()));
  for (std::size_t k = 0; k < terms.size(); ++k)
    EXPECT_EQ(env->rewardWeights()[static_cast<Eigen::Index>(k)], terms[k].defaultWeight) << terms[k].key;
  for (int trial = 0; trial < 2; ++trial) {
    Rng rng(10 + trial);
    Eigen::VectorXd weights(static_cast<Eigen::Index>(terms.size()));
    for (Eigen::Index k = 0; k < weights.size(); ++k)
      weights[k] = trial == 0 ? terms[static_cast<std::size_t>(k)].defaultWeight : rng.uniform(-3, 3);
    env->setRewardWeights(weights);
    rollout(*env, 4, 500, rng, [&](const Eigen::VectorXf&, const StepResult& r) {
      const double expected = weights.dot(r.rewardTerms);
      ASSERT_NEAR(r.reward, expected, 1e-12 * (1.0 + std::abs(expected)));
    });
  }
}

TEST_P(SceneContract, SingleSnapshotRestoreReproducesTheTrajectory) {
  auto env = makeSingle();
  Rng rng(8);
  Eigen::VectorXf observation;
  StepResult result;
  env->reset(123, observation);
  for (int i = 0; i < 25; ++i) {
    env->step(env->actionSpace().sample(rng), result);
    if (result.terminated || result.truncated) env->reset(std::nullopt, observation);
  }
  const std::string snapshot = env->snapshot();
  const Rng::State actionState = rng.state();

  // Record a stretch that crosses episode boundaries (so the random stream matters too).
  auto record = [&](Env& e) {
    std::vector<Eigen::VectorXf> trajectory;
    Eigen::VectorXf obs;
    StepResult r;
    for (int i = 0; i < 600; ++i) {
      e.step(e.actionSpace().sample(rng), r);
      trajectory.push_back(r.observation);
      trajectory.push_back(r.rewardTerms.cast<float>());
      if (r.terminated || r.truncated) {
        e.reset(std::nullopt, obs);
        trajectory.push_back(obs);
      }
    }
    return trajectory;
  };
  const auto original = record(*env);

  auto fresh = makeSingle();
  fresh->restore(snapshot);
  rng.setState(actionState);
  EXPECT_EQ(record(*fresh), original);

  env->restore(snapshot);
  rng.setState(actionState);
  EXPECT_EQ(record(*env), original);
}

TEST_P(SceneContract, SingleMalformedSnapshotThrowsInputError) {
  auto env = makeSingle();
  Eigen::VectorXf observation;
  env->reset(1, observation);
  const std::string snapshot = env->snapshot();
  EXPECT_THROW(env->restore(""), InputError);
  EXPECT_THROW(env->restore(snapshot.substr(0, snapshot.size() / 2)), InputError);
  EXPECT_THROW(env->restore(snapshot + "x"), InputError);
}

TEST_P(SceneContract, TruncatesAtMaxEpisodeStepsThroughThePipeline) {
  ParamSet p = params();
  if (!p.has("max_episode_steps")) GTEST_SKIP() << "scene has no time limit";
  EXPECT_GT(p.number("max_episode_steps"), 0.0) << "the reference time limit should be set by default";
  p.set("max_episode_steps", 7LL);
  auto env = makeAgentBatchEnv(entry(), p, {}, 4);
  env->reset(9);
  Rng rng(3);
  int truncations = 0;
  for (int step = 0; step < 100; ++step) {
    AgentBatch& batch = env->batch(0);
    for (Eigen::Index i = 0; i < batch.actions.cols(); ++i)
      batch.actions.col(i) = env->behaviour(0).actionSpace.sample(rng);
    env->step();
    for (const auto& summary : batch.finishedEpisodes) {
      ASSERT_LE(summary.length, 7);
      if (summary.truncated) {
        ASSERT_EQ(summary.length, 7);
        ASSERT_TRUE(batch.truncated[static_cast<std::size_t>(summary.agent)]);
        ++truncations;
      }
    }
  }
  EXPECT_GT(truncations, 0);
}

TEST_P(SceneContract, PipelineIsDeterministicAndSaveLoadExact) {
  auto makeBatch = [&] { return makeAgentBatchEnv(entry(), params(), {}, 3); };
  auto a = makeBatch();
  auto b = makeBatch();
  a->reset(11);
  b->reset(11);
  auto other = makeBatch();
  other->reset(12);
  if (entry().resetDependsOnSeed) {
    EXPECT_NE(other->batch(0).observations, a->batch(0).observations) << "different seeds, same episodes";
  }
  Rng rngA(1), rngB(1);
  auto randomActions = [](AgentBatchEnv& env, Rng& rng) {
    for (int beh = 0; beh < env.numBehaviours(); ++beh) {
      AgentBatch& batch = env.batch(beh);
      for (Eigen::Index i = 0; i < batch.actions.cols(); ++i)
        batch.actions.col(i) = env.behaviour(beh).actionSpace.sample(rng);
    }
  };
  for (int i = 0; i < 50; ++i) {
    randomActions(*a, rngA);
    randomActions(*b, rngB);
    a->step();
    b->step();
    for (int beh = 0; beh < a->numBehaviours(); ++beh)
      ASSERT_EQ(a->batch(beh).observations, b->batch(beh).observations);
  }
  BinaryWriter out;
  a->save(out);
  auto c = makeBatch();
  BinaryReader in(out.bytes(), "contract");
  c->load(in);
  Rng rngC = rngA;
  for (int i = 0; i < 50; ++i) {
    randomActions(*a, rngA);
    randomActions(*c, rngC);
    a->step();
    c->step();
    for (int beh = 0; beh < a->numBehaviours(); ++beh) {
      ASSERT_EQ(a->batch(beh).observations, c->batch(beh).observations);
      ASSERT_EQ(a->batch(beh).rewards, c->batch(beh).rewards);
    }
  }
}

TEST_P(SceneContract, ParamSpecsAndRewardTermsAreDescribed) {
  const SceneEntry& e = entry();
  EXPECT_FALSE(e.displayName.empty());
  EXPECT_FALSE(e.description.empty());
  std::set<std::string> keys;
  for (const ParamSpec& spec : e.paramSpecs()) {
    EXPECT_FALSE(spec.key.empty());
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    EXPECT_TRUE(keys.insert(spec.key).second) << "duplicate " << spec.key;
    EXPECT_NO_THROW(ParamSet::validate(spec, spec.defaultValue, {.key = spec.key})) << spec.key;
  }
  auto batch = makeAgentBatchEnv(e, params(), {}, 1);
  std::set<std::string> termKeys;
  for (const RewardTermSpec& term : batch->behaviour(0).rewardTerms) {
    EXPECT_FALSE(term.key.empty());
    EXPECT_FALSE(term.help.empty()) << term.key;
    EXPECT_TRUE(termKeys.insert(term.key).second) << "duplicate " << term.key;
  }
}

TEST_P(SceneContract, PosesMatchTheRenderDescription) {
  auto env = makeAgentBatchEnv(entry(), params(), {}, 1);
  const RenderDescription description = env->renderDescription();
  ASSERT_FALSE(description.bodies.empty());
  env->reset(1);
  Rng rng(1);
  PoseSnapshot snapshot;
  for (int i = 0; i < 20; ++i) {
    env->batch(0).actions.col(0) = env->behaviour(0).actionSpace.sample(rng);
    env->step();
    env->poses(snapshot);
    ASSERT_EQ(snapshot.poses.size(), description.bodies.size());
    for (const Pose& pose : snapshot.poses) {
      ASSERT_TRUE(pose.position.allFinite());
      ASSERT_NEAR(pose.orientation.norm(), 1.0f, 1e-5f);
    }
  }
  for (const BodyVisual& body : description.bodies) {
    EXPECT_FALSE(body.name.empty());
    EXPECT_TRUE((body.size.array() >= 0.0f).all()) << body.name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, SceneContract, ::testing::ValuesIn(testing::catalog().scenes.ids()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace dojo::core
