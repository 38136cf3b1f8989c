// Pendulum against Gymnasium Pendulum-v1: reference values computed with Gymnasium's formulas in
// Python (float64), angle_normalize edge cases, clipping, no termination, 200-step limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/env/env_factory.h"
#include "scenes/pendulum/pendulum_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

using State = PendulumEnv::State;
constexpr double kPi = std::numbers::pi;

TEST(Pendulum, AngleNormalizeMatchesPythonModulo) {
  // (input, Python's ((x + pi) % (2 * pi)) - pi)
  const std::pair<double, double> cases[] = {
      {0.0, 0.0},
      {kPi, -kPi},
      {-kPi, -kPi},
      {3.5, -2.7831853071795862},
      {-3.5, 2.7831853071795862},
      {7.0, 0.7168146928204138},
      {-7.0, -0.7168146928204138},
      {2 * kPi, 0.0},
      {100.0, -0.5309649148733762},
      {1e-300, 0.0},
  };
  for (const auto& [x, expected] : cases) EXPECT_EQ(angleNormalize(x), expected) << "x = " << x;
  for (double x = -20.0; x < 20.0; x += 0.37) {
    const double y = angleNormalize(x);
    EXPECT_GE(y, -kPi);
    EXPECT_LE(y, kPi);
    EXPECT_NEAR(std::remainder(y - x, 2 * kPi), 0.0, 1e-12);
  }
}

TEST(Pendulum, OneStepMatchesGymnasiumExactly) {
  PendulumEnv env;
  core::StepResult result;
  env.setState({1.0, -0.5});
  env.step(Eigen::VectorXf::Constant(1, 1.5f), result);
  EXPECT_EQ(env.state().theta, 1.0178051619302961);
  EXPECT_EQ(env.state().thetaDot, 0.3561032386059225);
  EXPECT_EQ(result.reward, -1.02725);
  // The cost is taken from the state before the step.
  EXPECT_EQ(result.rewardTerms[0], 1.0);
  EXPECT_EQ(result.rewardTerms[1], 0.25);
  EXPECT_EQ(result.rewardTerms[2], 2.25);
  EXPECT_FALSE(result.terminated);
  EXPECT_FALSE(result.truncated);
  EXPECT_EQ(result.observation[0], static_cast<float>(std::cos(1.0178051619302961)));
  EXPECT_EQ(result.observation[1], static_cast<float>(std::sin(1.0178051619302961)));
  EXPECT_EQ(result.observation[2], static_cast<float>(0.3561032386059225));

  // Independent re-derivation of the update with Gymnasium's constants.
  const double g = 10.0, m = 1.0, l = 1.0, dt = 0.05, u = 1.5;
  const double newThdot = -0.5 + (3 * g / (2 * l) * std::sin(1.0) + 3.0 / (m * l * l) * u) * dt;
  EXPECT_DOUBLE_EQ(env.state().thetaDot, newThdot);
  EXPECT_DOUBLE_EQ(env.state().theta, 1.0 + newThdot * dt);
}

TEST(Pendulum, ClipsTorqueAndSpeed) {
  PendulumEnv env;
  core::StepResult result;
  env.setState({4.0, 7.9});
  env.step(Eigen::VectorXf::Constant(1, 3.0f), result);
  EXPECT_EQ(result.rewardTerms[2], 4.0);  // u clipped to 2
  EXPECT_EQ(result.reward, -11.457935146920741);
  EXPECT_EQ(env.state().theta, 4.381619906425953);
  EXPECT_EQ(env.state().thetaDot, 7.632398128519054);
  // A large push against a fast swing hits the speed limit.
  env.setState({-1.5, -7.9});
  env.step(Eigen::VectorXf::Constant(1, -2.0f), result);
  EXPECT_EQ(env.state().thetaDot, -8.0);
  EXPECT_EQ(env.state().theta, -1.5 + -8.0 * 0.05);
}

TEST(Pendulum, TenStepRampMatchesGymnasium) {
  PendulumEnv env;
  core::StepResult result;
  env.setState({2.5, 0.3});
  // Actions are float32, as Gymnasium's action space; the reference rounds them the same way.
  for (int i = 0; i < 10; ++i) env.step(Eigen::VectorXf::Constant(1, static_cast<float>(-2.0 + 0.4 * i)), result);
  EXPECT_EQ(env.state().theta, 3.3030597807926854);
  EXPECT_EQ(env.state().thetaDot, 2.812226885400965);
  EXPECT_EQ(result.reward, -10.411264479760568);
}

TEST(Pendulum, NeverTerminates) {
  PendulumEnv env;
  Eigen::VectorXf observation;
  core::StepResult result;
  core::Rng rng(4);
  env.reset(1, observation);
  for (int i = 0; i < 5000; ++i) {
    env.step(env.actionSpace().sample(rng), result);
    ASSERT_FALSE(result.terminated);
    ASSERT_FALSE(result.truncated);
    ASSERT_LE(std::abs(env.state().thetaDot), 8.0);
  }
}

TEST(Pendulum, TruncatedAfterTwoHundredStepsByThePipeline) {
  const core::SceneEntry& entry = core::testing::catalog().scenes.find("pendulum", {}, "scene");
  auto env = core::makeAgentBatchEnv(entry, core::ParamSet(entry.paramSpecs()), {}, 2);
  env->reset(5);
  for (int step = 1; step <= 200; ++step) {
    env->step();
    ASSERT_EQ(env->batch(0).truncated[0] != 0, step == 200) << "step " << step;
  }
  ASSERT_EQ(env->batch(0).finishedEpisodes.size(), 2u);
  EXPECT_TRUE(env->batch(0).finishedEpisodes[0].truncated);
  EXPECT_EQ(env->batch(0).finishedEpisodes[0].length, 200);
}

TEST(Pendulum, SpacesTermsAndReset) {
  PendulumEnv env;
  EXPECT_EQ(env.observationSpace().describe(), "Box(3,) low=[-1 -1 -8] high=[1 1 8]");
  EXPECT_EQ(env.actionSpace().describe(), "Box(1,) [-2, 2]");
  ASSERT_EQ(env.rewardTerms().size(), 3u);
  EXPECT_EQ(env.rewardTerms()[0].key, "angle");
  EXPECT_EQ(env.rewardTerms()[1].key, "velocity");
  EXPECT_EQ(env.rewardTerms()[2].key, "torque");
  EXPECT_EQ(env.rewardTerms()[0].defaultWeight, -1.0);
  EXPECT_EQ(env.rewardTerms()[1].defaultWeight, -0.1);
  EXPECT_EQ(env.rewardTerms()[2].defaultWeight, -0.001);
  EXPECT_EQ(core::ParamSet(core::paramSpecsOf<PendulumConfig>()).number("max_episode_steps"), 200.0);

  Eigen::VectorXf observation;
  double maxTheta = 0.0, maxThetaDot = 0.0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    env.reset(seed, observation);
    ASSERT_GE(env.state().theta, -kPi);
    ASSERT_LT(env.state().theta, kPi);
    ASSERT_LT(std::abs(env.state().thetaDot), 1.0);
    maxTheta = std::max(maxTheta, std::abs(env.state().theta));
    maxThetaDot = std::max(maxThetaDot, std::abs(env.state().thetaDot));
    ASSERT_EQ(observation[0], static_cast<float>(std::cos(env.state().theta)));
  }
  EXPECT_GT(maxTheta, 3.0);
  EXPECT_GT(maxThetaDot, 0.95);
}

}  // namespace
}  // namespace dojo::scenes
