// LunarLander against Gymnasium LunarLander-v3 (gym-study spec §1): the first world step against
// Gymnasium's seed-0 reset observation (Box2D 2.3 vs 2.4.1, so within 2e-4), the terrain smoothing,
// the state vector, reward terms and termination on hand-set states, the engines' impulse geometry,
// the legs' reference angle, the wind, and a short statistical gate of the heuristic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/env/env_factory.h"
#include "scenes/lunar_lander/lunar_lander_env.h"
#include "scenes/lunar_lander/lunar_lander_heuristic.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

using lunar::kH;
using lunar::kScale;
using lunar::kW;

// Gymnasium 1.4.0 + pybox2d 2.3.10, seed 0 (spec §1.5).
constexpr std::array<double, lunar::kChunks> kSeed0SmoothY = {2.000871, 2.084988, 1.783673, 2.290142, 3.3,     3.3,
                                                              3.3,      3.395975, 4.353134, 5.048012, 3.858062};
constexpr double kSeed0Push[2] = {714.8085531751387, -932.8288493890713};
constexpr double kSeed0ResetObservation[8] = {0.00570611935,  1.39903367,   0.577965319, -0.528299689,
                                              -0.00660530385, -0.130917653, 0.0,         0.0};

Eigen::VectorXf discrete(int a) { return Eigen::VectorXf::Constant(1, static_cast<float>(a)); }

TEST(LunarLander, FirstWorldStepMatchesGymnasiumSeed0ResetObservation) {
  LanderWorldSetup setup{.gravity = -10.0, .smoothY = kSeed0SmoothY, .forceX = kSeed0Push[0], .forceY = kSeed0Push[1]};
  LunarLanderWorld world;
  world.build(setup);
  world.step();
  const lunar::StateVector s = lunar::stateVector(world.lander(), world.legContact(0), world.legContact(1));
  // The spec measured |Δobs| up to 1.7e-4 between Box2D 2.3 and 2.4.1 on this step.
  for (int k = 0; k < 8; ++k)
    EXPECT_NEAR(static_cast<float>(s[static_cast<std::size_t>(k)]), kSeed0ResetObservation[k], 2e-4) << "s" << k;
}

TEST(LunarLander, MassesAreGymnasiums) {
  LunarLanderWorld world;
  world.build({.smoothY = kSeed0SmoothY});
  // pybox2d reads back 4.8167 kg for the hull (density 5 over its polygon).
  EXPECT_NEAR(world.landerMass(), 4.8167, 1e-4);
}

TEST(LunarLander, TerrainIsSmoothedByPoint33WithWrapAround) {
  // Rebuild seed 0's drawn heights from its smoothed values (h0, h1 from the stream), then check
  // the wrap-around segment, which uses h[−1] = h[11], and the pad at 0.33·3·H/4 = 3.3 m.
  const double h0 = 4.246411248809696, h1 = 1.7985780917591354, pad = kH / 4;
  std::array<double, lunar::kChunks + 1> h{};
  h[0] = h0;
  h[1] = h1;
  h[2] = kSeed0SmoothY[1] / 0.33 - h0 - h1;
  h[11] = kSeed0SmoothY[0] / 0.33 - h0 - h1;
  for (int i = 3; i <= 7; ++i) h[static_cast<std::size_t>(i)] = 99.0;  // overwritten by the pad
  h[8] = kSeed0SmoothY[7] / 0.33 - pad - pad;
  h[9] = kSeed0SmoothY[8] / 0.33 - pad - h[8];
  h[10] = kSeed0SmoothY[9] / 0.33 - h[8] - h[9];
  const auto smooth = lunar::smoothTerrain(h);
  for (std::size_t i = 0; i < smooth.size(); ++i) EXPECT_NEAR(smooth[i], kSeed0SmoothY[i], 2e-6) << i;
  EXPECT_DOUBLE_EQ(smooth[5], 0.33 * (pad + pad + pad));
  EXPECT_NEAR(smooth[5], 3.3, 1e-12);
}

TEST(LunarLander, StateVectorScalesAHandSetState) {
  LunarLanderEnv env;
  Eigen::VectorXf observation;
  env.reset(1, observation);
  const LanderBodyState lander{
      .x = 13.0, .y = kH / 4 + 0.6 + 0.5 * (kH / 2), .vx = 5.0, .vy = -7.5, .angle = 0.25, .angularVelocity = 2.5};
  env.world().setBodyStates(lander, env.world().leg(0), env.world().leg(1));
  const lunar::StateVector s = lunar::stateVector(env.world().lander(), true, false);
  EXPECT_NEAR(s[0], 0.3, 1e-6);
  EXPECT_NEAR(s[1], 0.5, 1e-6);
  EXPECT_NEAR(s[2], 5.0 * 10 / 50, 1e-6);
  EXPECT_NEAR(s[3], -7.5 * (kH / 2) / 50, 1e-6);
  EXPECT_NEAR(s[4], 0.25, 1e-7);
  EXPECT_NEAR(s[5], 20 * 2.5 / 50, 1e-6);
  EXPECT_EQ(s[6], 1.0);
  EXPECT_EQ(s[7], 0.0);
}

TEST(LunarLander, ShapingPotential) {
  EXPECT_DOUBLE_EQ(lunar::shaping({0, 0, 0, 0, 0, 0, 1, 1}), 20.0);
  EXPECT_DOUBLE_EQ(lunar::shaping({0.3, 0.4, 0, 0, 0, 0, 0, 0}), -50.0);
  EXPECT_DOUBLE_EQ(lunar::shaping({0, 0, 0.6, -0.8, 0, 0, 0, 0}), -100.0);
  EXPECT_DOUBLE_EQ(lunar::shaping({0, 0, 0, 0, -0.5, 7, 1, 0}), -40.0);
}

TEST(LunarLander, RewardIsTheShapingDifferenceMinusFuel) {
  LunarLanderEnv env;
  Eigen::VectorXf observation;
  env.reset(3, observation);
  core::StepResult r;
  for (const int action : {2, 1, 3, 0}) {
    const double before = lunar::shaping(env.state());
    env.step(discrete(action), r);
    ASSERT_FALSE(r.terminated);
    EXPECT_DOUBLE_EQ(r.rewardTerms[LunarLanderEnv::kShaping], lunar::shaping(env.state()) - before);
    EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kMainEngine], action == 2 ? -0.3 : 0.0);
    EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kSideEngine], action == 1 || action == 3 ? -0.03 : 0.0);
    EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kCrash], 0.0);
    EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kRest], 0.0);
    EXPECT_NEAR(r.reward, r.rewardTerms.sum(), 1e-12);
    for (int k = 0; k < 8; ++k)
      EXPECT_EQ(r.observation[k], static_cast<float>(env.state()[static_cast<std::size_t>(k)]));
  }
}

TEST(LunarLander, ContinuousThrottlesScaleTheFuelTerms) {
  LunarLanderConfig config;
  config.continuous = true;
  LunarLanderEnv env(config);
  Eigen::VectorXf observation, action(2);
  env.reset(4, observation);
  core::StepResult r;
  action << 0.5f, -0.7f;
  env.step(action, r);
  EXPECT_NEAR(r.rewardTerms[LunarLanderEnv::kMainEngine], -0.3 * 0.75, 1e-12);
  EXPECT_NEAR(r.rewardTerms[LunarLanderEnv::kSideEngine], -0.03 * static_cast<double>(0.7f), 1e-12);
  action << -0.2f, 0.5f;  // main off (a₀ ≤ 0), side off (|a₁| ≤ 0.5)
  env.step(action, r);
  EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kMainEngine], 0.0);
  EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kSideEngine], 0.0);
  action << 3.0f, -9.0f;  // clipped to full throttle
  env.step(action, r);
  EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kMainEngine], -0.3);
  EXPECT_EQ(r.rewardTerms[LunarLanderEnv::kSideEngine], -0.03);
}

TEST(LunarLander, LeavingTheScreenOrHullContactCrashesWithMinus100) {
  LunarLanderEnv env;
  Eigen::VectorXf observation;
  core::StepResult r;
  // |s₀| ≥ 1: the lander beyond the right edge.
  env.reset(5, observation);
  LanderBodyState outside = env.world().lander();
  outside.x = kW + 0.5;
  env.world().setBodyStates(outside, env.world().leg(0), env.world().leg(1));
  env.step(discrete(2), r);
  EXPECT_TRUE(r.terminated);
  EXPECT_GE(std::abs(env.state()[0]), 1.0);
  EXPECT_EQ(r.reward, -100.0);
  EXPECT_EQ(r.rewardTerms, (Eigen::VectorXd(5) << 0, 0, 0, -100, 0).finished());
  // A hull contact (game over) while in the air.
  env.reset(6, observation);
  env.world().setContacts(true, false, false);
  env.step(discrete(0), r);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, -100.0);
}

TEST(LunarLander, ComingToRestEndsWithPlus100) {
  LunarLanderEnv env;
  Eigen::VectorXf observation, action;
  core::StepResult r;
  int rests = 0;
  for (std::uint64_t seed = 0; seed < 5 && rests == 0; ++seed) {
    env.reset(seed, observation);
    for (int t = 0; t < 1000; ++t) {
      lunar::heuristicAction(observation, false, action);
      env.step(action, r);
      observation = r.observation;
      if (r.terminated) break;
    }
    if (r.terminated && r.rewardTerms[LunarLanderEnv::kRest] > 0.0) {
      ++rests;
      EXPECT_FALSE(env.world().landerAwake());
      EXPECT_EQ(r.reward, 100.0);
      EXPECT_EQ(r.rewardTerms, (Eigen::VectorXd(5) << 0, 0, 0, 0, 100).finished());
      EXPECT_TRUE(observation[6] == 1.0f || observation[7] == 1.0f) << "at rest on its legs";
    }
  }
  EXPECT_EQ(rests, 1);
}

TEST(LunarLander, MainEngineImpulseGeometry) {
  const std::array<double, 2> none{0.0, 0.0};
  // Upright: the nozzle 4 px below the centre pushes straight up with 13·4/30 N·s.
  auto i = lunar::mainEngineImpulse(10.0, 8.0, 0.0, none, 1.0);
  EXPECT_NEAR(i.ix, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(i.iy, 13.0 * 4 / kScale);
  EXPECT_DOUBLE_EQ(i.px, 10.0);
  EXPECT_DOUBLE_EQ(i.py, 8.0 - 4 / kScale);
  // Turned 90° counter-clockwise: the nozzle points to +x, the push to −x; half throttle halves it.
  i = lunar::mainEngineImpulse(10.0, 8.0, std::numbers::pi / 2, none, 0.5);
  EXPECT_NEAR(i.ix, -0.5 * 13.0 * 4 / kScale, 1e-12);
  EXPECT_NEAR(i.iy, 0.0, 1e-12);
  EXPECT_NEAR(i.px, 10.0 + 4 / kScale, 1e-12);
  // Dispersion moves the nozzle along the axis by 2·d₀ and sideways by d₁ (side is (−1, 0) upright).
  i = lunar::mainEngineImpulse(0.0, 0.0, 0.0, {0.01, 0.02}, 1.0);
  EXPECT_NEAR(i.px, -0.02, 1e-15);
  EXPECT_NEAR(i.py, -(4 / kScale + 0.02), 1e-15);
  EXPECT_NEAR(i.ix, 0.02 * 13.0, 1e-12);  // the push opposes the offset
}

TEST(LunarLander, SideEngineImpulseGeometry) {
  const std::array<double, 2> none{0.0, 0.0};
  // Direction −1 (discrete 1): exhaust 12 px to +x, push towards −x, applied 14 px up.
  auto i = lunar::sideEngineImpulse(10.0, 8.0, 0.0, none, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(i.ix, -0.6 * 12 / kScale);
  EXPECT_NEAR(i.iy, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(i.px, 10.0 + 12 / kScale);
  EXPECT_DOUBLE_EQ(i.py, 8.0 + 14 / kScale);
  i = lunar::sideEngineImpulse(10.0, 8.0, 0.0, none, +1.0, 0.5);
  EXPECT_DOUBLE_EQ(i.ix, 0.5 * 0.6 * 12 / kScale);
  EXPECT_DOUBLE_EQ(i.px, 10.0 - 12 / kScale);
  // Turned 90°: the application point moves 17 px (not 14) along −tip, Gymnasium's documented bug.
  i = lunar::sideEngineImpulse(0.0, 0.0, std::numbers::pi / 2, none, -1.0, 1.0);
  EXPECT_NEAR(i.px, -17 / kScale, 1e-12);
  EXPECT_NEAR(i.py, 12 / kScale, 1e-12);
  EXPECT_NEAR(i.ix, 0.0, 1e-12);
  EXPECT_NEAR(i.iy, -0.6 * 12 / kScale, 1e-12);
}

TEST(LunarLander, ActionsMapToThrottles) {
  EXPECT_EQ(lunar::discreteThrottle(0).main + lunar::discreteThrottle(0).side, 0.0);
  EXPECT_EQ(lunar::discreteThrottle(2).main, 1.0);
  EXPECT_EQ(lunar::discreteThrottle(1).sideDirection, -1.0);
  EXPECT_EQ(lunar::discreteThrottle(3).sideDirection, +1.0);
  const auto t = lunar::continuousThrottle(0.2, -0.6);
  EXPECT_DOUBLE_EQ(t.main, 0.6);
  EXPECT_DOUBLE_EQ(t.side, 0.6);
  EXPECT_EQ(t.sideDirection, -1.0);
  EXPECT_EQ(lunar::continuousThrottle(0.0, 0.0).main, 0.0);
}

TEST(LunarLander, LegJointsKeepPybox2dsReferenceAngle) {
  // The motors hold each leg at its lower limit: joint angle 0.4 (i = −1) or −0.4 (i = +1) measured
  // from referenceAngle 0.05·i, so the legs sit at ±0.35 rad from the hull (±0.4 without it).
  LunarLanderEnv env;
  Eigen::VectorXf observation;
  env.reset(7, observation);
  core::StepResult r;
  for (int t = 0; t < 30; ++t) env.step(discrete(0), r);
  ASSERT_FALSE(r.terminated);
  const double hull = env.world().lander().angle;
  EXPECT_NEAR(env.world().leg(0).angle - hull, 0.35, 0.01);
  EXPECT_NEAR(env.world().leg(1).angle - hull, -0.35, 0.01);
  EXPECT_GT(env.world().leg(0).x, env.world().lander().x) << "legs[0] is on the +x side";
}

TEST(LunarLander, WindAdvancesOnlyWhileAirborne) {
  LunarLanderConfig config;
  config.enableWind = true;
  LunarLanderEnv env(config);
  Eigen::VectorXf observation;
  env.reset(8, observation);
  EXPECT_EQ(lunar::windShape(0.0), 0.0);
  const double wind = env.windIndex(), torque = env.torqueIndex();
  EXPECT_GE(wind, -9999 + 1);
  EXPECT_LE(wind, 9998 + 1);  // drawn in [−9999, 9998], advanced by the reset step
  core::StepResult r;
  for (int t = 0; t < 5; ++t) env.step(discrete(0), r);
  EXPECT_EQ(env.windIndex(), wind + 5);
  EXPECT_EQ(env.torqueIndex(), torque + 5);
  // The same seed without wind: same terrain and push (drawn before the wind), another drift.
  LunarLanderEnv calm;
  Eigen::VectorXf calmObservation;
  calm.reset(8, calmObservation);
  for (int t = 0; t < 5; ++t) calm.step(discrete(0), r);
  EXPECT_EQ(calm.terrain(), env.terrain());
  EXPECT_NE(calm.state()[2], env.state()[2]);
}

TEST(LunarLander, RegisteredWithGymnasiumsSpacesAndLimit) {
  const auto& entry = core::testing::catalog().scenes.find("lunar_lander", {}, "scene");
  core::ParamSet params(entry.paramSpecs());
  EXPECT_EQ(params.number("max_episode_steps"), 1000.0);
  auto env = entry.create(params);
  EXPECT_EQ(env->actionSpace().kind, core::Space::Kind::Discrete);
  EXPECT_EQ(env->observationSpace().flatSize(), 8);
  params.set("continuous", true);
  auto continuous = entry.create(params);
  EXPECT_EQ(continuous->actionSpace().kind, core::Space::Kind::Box);
  EXPECT_EQ(continuous->actionSpace().flatSize(), 2);
  std::vector<std::string> keys;
  for (const auto& term : env->rewardTerms()) keys.push_back(term.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"shaping", "main_engine", "side_engine", "crash", "rest"}));
}

// The spec's gate (§1.7) on 300 seeds; the full 5000 seeds run in tests/bench/bench_lunar_lander.
// Tolerances are 4 standard errors of 300 episodes (SD 101 and 25), the rates a little looser.
TEST(LunarLander, HeuristicGateOn300Seeds) {
  const auto d = lunar::runHeuristicGate(false, 0, 300);
  EXPECT_NEAR(d.meanReturn, 239.2, 4 * 101.0 / std::sqrt(300.0));
  EXPECT_GE(d.rateAtLeast200, 0.85);
  const auto c = lunar::runHeuristicGate(true, 0, 300);
  EXPECT_NEAR(c.meanReturn, 282.4, 4 * 25.0 / std::sqrt(300.0));
  EXPECT_GE(c.rateAtLeast200, 0.97);
  RecordProperty("discrete_mean", std::to_string(d.meanReturn));
  RecordProperty("continuous_mean", std::to_string(c.meanReturn));
}

}  // namespace
}  // namespace dojo::scenes
