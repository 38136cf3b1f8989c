// The action discretization: indices map to the spec's values (index i of P on [low, high] is
// low + i/(P − 1)·(high − low)) in each mode, bad settings are refused, and DiscretizedActionEnv
// hands the mapped Box action to the scene.
#include <gtest/gtest.h>

#include <limits>

#include "core/base/input_error.h"
#include "core/env/discretized_action_env.h"
#include "core/env/vec_env.h"
#include "tests/core/env/test_envs.h"

namespace dojo::core {
namespace {

Space unitBox(int n) { return Space::box(Eigen::VectorXf::Constant(n, -1.0f), Eigen::VectorXf::Ones(n)); }

Eigen::VectorXf mapped(const ActionDiscretizer& map, std::initializer_list<float> indices) {
  Eigen::VectorXf discrete(static_cast<Eigen::Index>(indices.size()));
  Eigen::Index k = 0;
  for (float value : indices) discrete[k++] = value;
  Eigen::VectorXf action(map.box().flatSize());
  map.toBox(discrete, action);
  return action;
}

TEST(ActionDiscretizer, BranchesMapEachIndexToItsPadOnEveryDimension) {
  // P = 4 on [−1, 1]³: −1, −1/3, 1/3, 1, the spec's idx/(P − 1)·2 − 1.
  const ActionDiscretizer map(unitBox(3), {.pads = 4, .mode = DiscretizeMode::Branches});
  EXPECT_EQ(map.space().kind, Space::Kind::MultiDiscrete);
  EXPECT_EQ(map.space().nvec, (std::vector<int>{4, 4, 4}));
  const Eigen::VectorXf action = mapped(map, {0, 1, 3});
  EXPECT_FLOAT_EQ(action[0], -1.0f);
  EXPECT_FLOAT_EQ(action[1], -1.0f / 3.0f);
  EXPECT_FLOAT_EQ(action[2], 1.0f);
  EXPECT_FLOAT_EQ(mapped(map, {2, 2, 2})[0], 1.0f / 3.0f);
}

TEST(ActionDiscretizer, ThirtyThreePadsHitZeroAndBothEndsExactly) {
  const ActionDiscretizer map(unitBox(1), {.pads = 33});
  for (int i = 0; i < 33; ++i) EXPECT_NEAR(map.value(0, i), i / 32.0 * 2.0 - 1.0, 1e-7) << i;
  EXPECT_EQ(map.value(0, 0), -1.0f);
  EXPECT_EQ(map.value(0, 16), 0.0f);
  EXPECT_EQ(map.value(0, 32), 1.0f);
}

TEST(ActionDiscretizer, PadsFollowTheBoundsOfEachDimension) {
  // Dimension 0 on [0, 2], dimension 1 on [−0.15, 0.15].
  const Space box = Space::box(Eigen::Vector2f(0.0f, -0.15f), Eigen::Vector2f(2.0f, 0.15f));
  const ActionDiscretizer map(box, {.pads = 5});
  const Eigen::VectorXf action = mapped(map, {1, 3});
  EXPECT_FLOAT_EQ(action[0], 0.5f);
  EXPECT_FLOAT_EQ(action[1], 0.075f);
}

TEST(ActionDiscretizer, OneAtATimeIsTheSeedsDiscreteThreeTimesP) {
  // P = 2 on [−1, 1]³: six actions, −x, +x, −y, +y, −yaw, +yaw; the other dimensions at 0.
  const ActionDiscretizer map(unitBox(3), {.pads = 2, .mode = DiscretizeMode::OneAtATime});
  EXPECT_EQ(map.space().kind, Space::Kind::Discrete);
  EXPECT_EQ(map.space().nvec, (std::vector<int>{6}));
  const float expected[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  for (int k = 0; k < 6; ++k) {
    const Eigen::VectorXf action = mapped(map, {static_cast<float>(k)});
    for (int d = 0; d < 3; ++d) EXPECT_FLOAT_EQ(action[d], expected[k][d]) << "choice " << k << " dim " << d;
  }
  // P = 33: Discrete(99); choice 33 + 8 is dimension 1 at index 8 = −0.5.
  const ActionDiscretizer fine(unitBox(3), {.pads = 33, .mode = DiscretizeMode::OneAtATime});
  EXPECT_EQ(fine.space().nvec, (std::vector<int>{99}));
  const Eigen::VectorXf action = mapped(fine, {41});
  EXPECT_FLOAT_EQ(action[0], 0.0f);
  EXPECT_FLOAT_EQ(action[1], -0.5f);
  EXPECT_FLOAT_EQ(action[2], 0.0f);
}

TEST(ActionDiscretizer, ProductReadsTheChoiceAsDigitsDimensionZeroFirst) {
  // P = 3 on two dimensions: Discrete(9); 5 = 2 + 1·3 → (index 2, index 1) = (1, 0).
  const ActionDiscretizer map(unitBox(2), {.pads = 3, .mode = DiscretizeMode::Product});
  EXPECT_EQ(map.space().nvec, (std::vector<int>{9}));
  const Eigen::VectorXf action = mapped(map, {5});
  EXPECT_FLOAT_EQ(action[0], 1.0f);
  EXPECT_FLOAT_EQ(action[1], 0.0f);
  EXPECT_FLOAT_EQ(mapped(map, {0})[1], -1.0f);
  EXPECT_FLOAT_EQ(mapped(map, {8})[1], 1.0f);
}

TEST(ActionDiscretizer, RefusesBadSettingsAndIndices) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW(ActionDiscretizer(unitBox(2), {.pads = 1}), InputError);
  EXPECT_THROW(ActionDiscretizer(unitBox(2), {.pads = 34}), InputError);
  EXPECT_THROW(ActionDiscretizer(Space::discrete(3), {.pads = 4}), InputError);
  EXPECT_THROW(ActionDiscretizer(Space::box(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Constant(1, inf)), {.pads = 4}),
               InputError);
  EXPECT_THROW(ActionDiscretizer(unitBox(6), {.pads = 33, .mode = DiscretizeMode::Product}), InputError);
  try {
    ActionDiscretizer(unitBox(2), {.pads = 1});
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().key, "trainer.discretize_pads");
  }
  const ActionDiscretizer map(unitBox(2), {.pads = 4});
  EXPECT_THROW(mapped(map, {4, 0}), InputError);
  EXPECT_THROW(mapped(map, {0.5f, 0}), InputError);
  EXPECT_THROW(mapped(map, {-1, 0}), InputError);
  // Off leaves the space alone.
  EXPECT_EQ(discretizedSpace(Space::discrete(3), {}).nvec, (std::vector<int>{3}));
}

TEST(DiscretizedActionEnv, TheSceneReceivesThePadValue) {
  // CountingEnv's `action` reward term is the Box action it was given.
  auto vec = std::make_unique<VecEnv>(testing::countingEnvs({5, 5}));
  DiscretizedActionEnv env(std::move(vec), {.pads = 5, .mode = DiscretizeMode::Branches});
  EXPECT_EQ(env.behaviour(0).actionSpace.describe(), "MultiDiscrete([5])");
  EXPECT_EQ(env.batch(0).actions.rows(), 1);
  env.reset(7);
  env.batch(0).actions << 0.0f, 3.0f;
  env.step();
  EXPECT_DOUBLE_EQ(env.batch(0).rewardTerms(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(env.batch(0).rewardTerms(0, 1), 0.5);
  EXPECT_EQ(env.batch(0).observations.rows(), 2);
  EXPECT_FLOAT_EQ(env.batch(0).observations(0, 0), 1.0f);
  // A state round-trips through the inner env.
  BinaryWriter out;
  env.save(out);
  BinaryReader in(out.bytes(), "state");
  env.load(in);
}

TEST(DiscretizedActionEnv, RefusesADiscreteScene) {
  auto vec = std::make_unique<VecEnv>(testing::countingEnvs({5}));
  auto inner = std::make_unique<DiscretizedActionEnv>(std::move(vec), ActionDiscretization{.pads = 3});
  EXPECT_THROW(DiscretizedActionEnv(std::move(inner), {.pads = 3}), InputError);
}

}  // namespace
}  // namespace dojo::core
