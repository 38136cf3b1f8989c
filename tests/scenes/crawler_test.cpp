// The crawler scene: the drive holds a standing pose, the observation's size and layout, the
// reward terms (ranges, the fall, the seed penalties), and 25-agent batch determinism in both
// world modes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/binary_io.h"
#include "core/env/env_factory.h"
#include "core/sim/crawler_robot.h"
#include "scenes/crawler/crawler_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const core::SceneEntry& entry() { return core::testing::catalog().scenes.find("crawler", {}, "scene"); }

core::ParamSet defaults() { return core::ParamSet(entry().paramSpecs()); }

std::unique_ptr<CrawlerEnv> makeEnv(core::ParamSet params = defaults()) {
  sim::SceneDescription scene;
  const CrawlerSceneConfig config = crawlerConfigFrom(params, scene);
  return std::make_unique<CrawlerEnv>(scene, config);
}

// The action that asks for thighs horizontal, no yaw, knees at `kneeDeg` and full strength.
Eigen::VectorXf standAction(double kneeDeg) {
  Eigen::VectorXf a = Eigen::VectorXf::Ones(kCrawlerActionSize);
  for (int leg = 0; leg < 4; ++leg) {
    a[2 * leg] = 1.0f;      // lift at its upper limit 0°: horizontal
    a[2 * leg + 1] = 0.0f;  // yaw centred
    a[8 + leg] = static_cast<float>(2.0 * kneeDeg / 150.0 - 1.0);
  }
  return a;
}

TEST(Crawler, DriveGainMatchesTheSpec) {
  // Spec §3.2: K·dt/(D + K·dt) = 0.0964 at 75 Hz and 0.138 at 50 Hz.
  EXPECT_NEAR(sim::crawlerPositionGain(40000, 5000, 1.0 / 75.0), 0.0964, 5e-4);
  EXPECT_NEAR(sim::crawlerPositionGain(40000, 5000, 0.02), 0.138, 5e-4);
  auto env = makeEnv();
  EXPECT_NEAR(env->arena().positionGain(), 0.0964, 5e-4);
}

TEST(Crawler, BuildsTwelveJointsOfThirtyTwoKilograms) {
  auto env = makeEnv();
  const sim::RobotSpec& spec = env->arena().robot(0).spec();
  ASSERT_EQ(spec.links.size(), 12u);
  double mass = spec.baseMass;
  for (const auto& link : spec.links) mass += link.mass;
  EXPECT_NEAR(mass, 32.0 + 4 * 0.05, 1e-4);  // body 20, 4 × (2 + 1), and the four yaw carriers
  // Leg 2 points forward-left (45°): its knee pivot lies 0.40 + 0.83 m out along that azimuth.
  Eigen::VectorXf observation;
  env->reset(1, observation);
  sim::MultiBodyRobot& robot = env->arena().robot(0);
  const Eigen::Vector3f hip = robot.jointPivot(sim::crawlerLink(2, 1));
  const Eigen::Vector3f knee = robot.jointPivot(sim::crawlerLink(2, 2));
  EXPECT_NEAR((knee - hip).norm(), 0.83f, 1e-4f);
  EXPECT_NEAR(knee.z() - hip.z(), 0.0f, 1e-4f);
  EXPECT_NEAR(robot.linkPose(-1).position.z() - hip.z(), 0.15f, 1e-4f);
  // The lift hinge is horizontal and tangential, the yaw hinge vertical.
  const Eigen::Vector3f radial = (hip - robot.linkPose(-1).position).normalized();
  EXPECT_NEAR(robot.jointAxis(sim::crawlerLink(2, 1)).dot(radial), 0.0f, 1e-4f);
  EXPECT_NEAR(std::abs(robot.jointAxis(sim::crawlerLink(2, 0)).z()), 1.0f, 1e-4f);
}

TEST(Crawler, DriveHoldsTheStandingPose) {
  // Spec §3.2: knees at 90° under gravity 14.715 hold the body near 1.65 m (1.637 measured),
  // each joint within 0.019 rad of its target; allow 0.03 rad and 3 cm.
  auto env = makeEnv();
  Eigen::VectorXf observation;
  env->reset(3, observation);
  core::StepResult result;
  const Eigen::VectorXf action = standAction(90.0);
  for (int step = 0; step < 150; ++step) {
    env->step(action, result);
    ASSERT_FALSE(result.terminated) << "fell at decision " << step;
  }
  sim::MultiBodyRobot& robot = env->arena().robot(0);
  EXPECT_NEAR(robot.linkPose(-1).position.z(), 1.637f, 0.03f);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(robot.jointAngle(sim::crawlerLink(leg, 1)), 0.0, 0.03) << "leg " << leg;
    EXPECT_NEAR(robot.jointAngle(sim::crawlerLink(leg, 2)), 90.0 * kDeg, 0.03) << "leg " << leg;
    EXPECT_NEAR(robot.jointAngle(sim::crawlerLink(leg, 0)), 0.0, 0.03) << "leg " << leg;
  }
  // Standing: the four shins touch the floor, the body and thighs do not (observation 7).
  env->step(action, result);
  const Eigen::VectorXf& o = result.observation;
  EXPECT_EQ(o[15], 0.0f) << "body contact";
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(o[16 + 4 * leg], 0.0f) << "upper " << leg;
    EXPECT_EQ(o[18 + 4 * leg], 1.0f) << "lower " << leg;
    EXPECT_EQ(o[17 + 4 * leg], 1.0f) << "strength";
  }
}

TEST(Crawler, ObservationLayoutAtTheStart) {
  auto env = makeEnv();
  ASSERT_EQ(env->observationSpace().shape, std::vector<int>{158});
  ASSERT_EQ(env->actionSpace().shape, std::vector<int>{20});
  Eigen::VectorXf o;
  env->reset(5, o);
  ASSERT_EQ(o.size(), 158);
  // At rest: speed error v_t, zero mean velocity, v_goal = (v_t, 0, 0) in O.
  EXPECT_NEAR(o[0], 15.0f, 1e-4f);
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(o[i], 0.0f, 1e-5f);
  EXPECT_NEAR(o[4], 15.0f, 1e-4f);
  EXPECT_NEAR(o[5], 0.0f, 1e-4f);
  EXPECT_NEAR(o[6], 0.0f, 1e-4f);
  // 7–10: the rotation from the body's forward to the target direction, a unit quaternion.
  EXPECT_NEAR(o.segment(7, 4).norm(), 1.0f, 1e-5f);
  // 11–13: the target lies straight ahead in O, 0.5 m above the floor.
  const Eigen::Vector3f& target = env->arena().target(0);
  const Eigen::Vector3f body = env->arena().robot(0).linkPose(-1).position;
  EXPECT_NEAR(o[11], Eigen::Vector2f(target.x() - body.x(), target.y() - body.y()).norm(), 1e-3f);
  EXPECT_NEAR(o[12], 0.0f, 1e-3f);
  EXPECT_NEAR(o[13], 0.5f - 2.15f, 1e-4f);
  // 14: the downward ray, 2.15 m of 10.
  EXPECT_NEAR(o[14], 0.215f, 1e-5f);
  // 15–31: no contacts in the air, full strength.
  for (int i = 15; i < 32; ++i) EXPECT_EQ(o[i], (i > 15 && (i - 16) % 2 == 1) ? 1.0f : 0.0f) << i;
  // Poses from 32: the body at O's origin with zero velocity; leg parts at their distances.
  EXPECT_NEAR(o.segment(32, 3).norm(), 0.0f, 1e-5f);
  EXPECT_NEAR(o.segment(35, 4).norm(), 1.0f, 1e-5f);
  EXPECT_NEAR(o.segment(43, 3).norm(), 0.0f, 1e-5f);
  const float thigh = std::hypot(0.40f + 0.415f, 0.15f);
  const float shin = std::hypot(0.40f + 0.83f + 0.75f, 0.15f);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(o.segment(32 + 14 * (1 + 2 * leg), 3).norm(), thigh, 1e-3f) << leg;
    EXPECT_NEAR(o.segment(32 + 14 * (2 + 2 * leg), 3).norm(), shin, 1e-3f) << leg;
    // A shin's parent-relative rotation at straight legs is the identity.
    EXPECT_NEAR(std::abs(o[32 + 14 * (2 + 2 * leg) + 10]), 1.0f, 1e-4f) << leg;
  }
}

TEST(Crawler, RewardTermsStayInRangeAndAFallEndsWithMinusOne) {
  auto env = makeEnv();
  Eigen::VectorXf o;
  env->reset(7, o);
  core::Rng rng(2);
  core::StepResult r;
  int falls = 0;
  for (int step = 0; step < 600; ++step) {
    env->step(env->actionSpace().sample(rng), r);
    ASSERT_GE(r.rewardTerms[kVelLook], 0.0);
    ASSERT_LE(r.rewardTerms[kVelLook], 5.0);    // ≤ 1 per physics step, 5 per decision
    ASSERT_EQ(r.rewardTerms[kEncourage], 0.0);  // ML-Agents preset
    ASSERT_EQ(r.rewardTerms[kBodyPos], 0.0);
    ASSERT_NEAR(r.reward, r.rewardTerms.sum(), 1e-12);
    if (r.terminated) {
      ASSERT_EQ(r.rewardTerms[kFall], -1.0);
      ++falls;
      env->reset(std::nullopt, o);
    } else {
      ASSERT_EQ(r.rewardTerms[kFall], 0.0);
    }
  }
  EXPECT_GT(falls, 0) << "random actions should topple the crawler now and then";
}

TEST(Crawler, SeedPresetAddsPerStepPenalties) {
  core::ParamSet p = defaults();
  p.set("reward_preset", std::string("seed"));
  auto env = makeEnv(p);
  Eigen::VectorXf o;
  env->reset(7, o);
  core::StepResult r;
  env->step(standAction(90.0), r);
  // −0.5 / (1000 decisions × 5 physics steps) per physics step, five per decision.
  EXPECT_NEAR(r.rewardTerms[kEncourage], -0.5 / 5000.0 * 5.0, 1e-12);
  EXPECT_NEAR(r.rewardTerms[kBodyPos], -0.5 / 5000.0 * 5.0, 1e-12);
}

TEST(Crawler, TwentyFiveAgentBatchIsDeterministicInBothWorldModes) {
  for (const char* mode : {"shared", "separate"}) {
    core::ParamSet p = defaults();
    p.set("world_mode", std::string(mode));
    auto a = core::makeAgentBatchEnv(entry(), p, {}, 25);
    auto b = core::makeAgentBatchEnv(entry(), p, {}, 25);
    ASSERT_EQ(a->behaviour(0).numAgents, 25);
    ASSERT_EQ(a->behaviour(0).name, "Crawler");
    a->reset(42);
    b->reset(42);
    core::Rng rngA(9), rngB(9);
    for (int step = 0; step < 30; ++step) {
      for (Eigen::Index i = 0; i < 25; ++i) {
        a->batch(0).actions.col(i) = a->behaviour(0).actionSpace.sample(rngA);
        b->batch(0).actions.col(i) = b->behaviour(0).actionSpace.sample(rngB);
      }
      a->step();
      b->step();
      ASSERT_EQ(a->batch(0).observations, b->batch(0).observations) << mode << " step " << step;
      ASSERT_EQ(a->batch(0).rewards, b->batch(0).rewards) << mode << " step " << step;
    }
    // Agents differ from each other (own streams).
    EXPECT_NE(a->batch(0).observations.col(0), a->batch(0).observations.col(1)) << mode;
  }
}

TEST(Crawler, SceneFileWithoutAFloorIsRefused) {
  const std::string text =
      "robots:\n  - {name: c, builder: crawler, position: [0, 0, 2.15]}\n"
      "markers:\n  - {name: target_area, kind: area, position: [0, 0, 0.5], size: [80, 80, 1]}\n";
  const sim::SceneDescription scene = sim::parseSceneText(text, "<no floor>");
  EXPECT_THROW(CrawlerArena(scene, CrawlerSceneConfig{}, 1), core::InputError);
}

}  // namespace
}  // namespace dojo::scenes
