// CartPole against Gymnasium CartPole-v1: reference values computed with Gymnasium's formulas in
// Python (float64, no fused multiply-add), an independent re-derivation here, termination, spaces.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/env/env_factory.h"
#include "scenes/cartpole/cartpole_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

using State = CartPoleEnv::State;

// Gymnasium's step written out independently, with its constants.
State gymnasiumStep(const State& s, int action) {
  const double gravity = 9.8, masscart = 1.0, masspole = 0.1, length = 0.5, forceMag = 10.0, tau = 0.02;
  const double totalMass = masspole + masscart, polemassLength = masspole * length;
  const double force = action == 1 ? forceMag : -forceMag;
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const double temp = (force + polemassLength * s.thetaDot * s.thetaDot * sn) / totalMass;
  const double thetaacc = (gravity * sn - c * temp) / (length * (4.0 / 3.0 - masspole * c * c / totalMass));
  const double xacc = temp - polemassLength * thetaacc * c / totalMass;
  return {s.x + tau * s.xDot, s.xDot + tau * xacc, s.theta + tau * s.thetaDot, s.thetaDot + tau * thetaacc};
}

State stepEnv(CartPoleEnv& env, int action, core::StepResult& result) {
  env.step(Eigen::VectorXf::Constant(1, static_cast<float>(action)), result);
  return env.state();
}

TEST(CartPole, OneEulerStepMatchesGymnasiumExactly) {
  CartPoleEnv env;
  core::StepResult result;
  const State start{0.01, -0.02, 0.03, -0.04};

  // Values printed by Python running Gymnasium's step() formulas from this state.
  env.setState(start);
  State s = stepEnv(env, 1, result);
  EXPECT_EQ(s.x, 0.009600000000000001);
  EXPECT_EQ(s.xDot, 0.17467919574755525);
  EXPECT_EQ(s.theta, 0.0292);
  EXPECT_EQ(s.thetaDot, -0.3230687179600081);
  EXPECT_FALSE(result.terminated);
  EXPECT_EQ(result.reward, 1.0);

  env.setState(start);
  s = stepEnv(env, 0, result);
  EXPECT_EQ(s.xDot, -0.21553901710278936);
  EXPECT_EQ(s.thetaDot, 0.2619952237760392);

  // The in-test re-derivation agrees to the last bits.
  const State expected = gymnasiumStep(start, 0);
  EXPECT_DOUBLE_EQ(s.x, expected.x);
  EXPECT_DOUBLE_EQ(s.xDot, expected.xDot);
  EXPECT_DOUBLE_EQ(s.theta, expected.theta);
  EXPECT_DOUBLE_EQ(s.thetaDot, expected.thetaDot);
}

TEST(CartPole, SeveralStepsMatchGymnasium) {
  CartPoleEnv env;
  core::StepResult result;
  env.setState({0.01, -0.02, 0.03, -0.04});
  State independent{0.01, -0.02, 0.03, -0.04};
  for (int i = 0; i < 5; ++i) {
    stepEnv(env, i % 2, result);
    independent = gymnasiumStep(independent, i % 2);
  }
  const State s = env.state();
  EXPECT_EQ(s.x, 0.00010694663373226368);
  EXPECT_EQ(s.xDot, -0.2174911254213868);
  EXPECT_EQ(s.theta, 0.03965831011439356);
  EXPECT_EQ(s.thetaDot, 0.3051719235077537);
  EXPECT_DOUBLE_EQ(s.thetaDot, independent.thetaDot);
  // The observation is the float32 copy of the state.
  EXPECT_EQ(result.observation[0], static_cast<float>(s.x));
  EXPECT_EQ(result.observation[1], static_cast<float>(s.xDot));
  EXPECT_EQ(result.observation[2], static_cast<float>(s.theta));
  EXPECT_EQ(result.observation[3], static_cast<float>(s.thetaDot));
}

TEST(CartPole, ConstantPushFromRestTerminatesOnTheNinthStepWithReward) {
  CartPoleEnv env;
  core::StepResult result;
  env.setState({0.0, 0.0, 0.0, 0.0});
  for (int step = 1; step <= 9; ++step) {
    stepEnv(env, 1, result);
    EXPECT_EQ(result.terminated, step == 9) << "step " << step;
    EXPECT_EQ(result.reward, 1.0) << "the terminating step is rewarded too";
    EXPECT_EQ(result.rewardTerms[0], 1.0);
  }
  EXPECT_EQ(env.state().x, 0.14065097203306187);
  EXPECT_EQ(env.state().theta, -0.21518604988500967);
  EXPECT_LT(env.state().theta, -12.0 * 2.0 * std::numbers::pi / 360.0);
}

TEST(CartPole, TerminationThresholdsAreStrict) {
  CartPoleEnv env;
  core::StepResult result;
  // x lands exactly on 2.4: still alive (Gymnasium tests x > 2.4).
  env.setState({2.4, 0.0, 0.0, 0.0});
  stepEnv(env, 1, result);
  EXPECT_FALSE(result.terminated);
  env.setState({2.39, 1.0, 0.0, 0.0});
  stepEnv(env, 1, result);
  EXPECT_TRUE(result.terminated);
  env.setState({-2.39, -1.0, 0.0, 0.0});
  stepEnv(env, 0, result);
  EXPECT_TRUE(result.terminated);
  env.setState({0.0, 0.0, 0.2, 0.5});
  stepEnv(env, 0, result);
  EXPECT_TRUE(result.terminated);
}

TEST(CartPole, SpacesAndTermsMatchGymnasium) {
  CartPoleEnv env;
  const core::Space& obs = env.observationSpace();
  ASSERT_EQ(obs.kind, core::Space::Kind::Box);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(obs.high[0], 4.8f);
  EXPECT_EQ(obs.high[1], inf);
  EXPECT_EQ(obs.high[2], static_cast<float>(2 * (12 * 2 * std::numbers::pi / 360)));
  EXPECT_EQ(obs.high[2], 0.41887903f);
  EXPECT_EQ(obs.high[3], inf);
  EXPECT_EQ(obs.low, -obs.high);
  EXPECT_EQ(env.actionSpace().describe(), "Discrete(2)");
  ASSERT_EQ(env.rewardTerms().size(), 1u);
  EXPECT_EQ(env.rewardTerms()[0].key, "alive");
  EXPECT_EQ(env.rewardTerms()[0].defaultWeight, 1.0);
}

TEST(CartPole, ResetDrawsEachStateElementInPlusMinus005) {
  CartPoleEnv env;
  Eigen::VectorXf observation;
  double maxAbs = 0.0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    env.reset(seed, observation);
    const State& s = env.state();
    for (double v : {s.x, s.xDot, s.theta, s.thetaDot}) {
      ASSERT_LT(std::abs(v), 0.05);
      maxAbs = std::max(maxAbs, std::abs(v));
    }
  }
  EXPECT_GT(maxAbs, 0.045);
}

TEST(CartPole, ParamsChangePhysicsButNotThresholds) {
  core::ParamSet params(core::paramSpecsOf<CartPoleConfig>());
  EXPECT_EQ(params.number("max_episode_steps"), 500.0);
  params.set("gravity", 0.0);
  params.set("x_threshold", 1.0);
  CartPoleEnv env;
  env.setParams(params);
  EXPECT_EQ(env.config().gravity, 0.0);
  EXPECT_EQ(env.config().xThreshold, 2.4);
  core::StepResult result;
  // Without gravity and force balance the pole stays where it is.
  env.setState({0.0, 0.0, 0.1, 0.0});
  env.step(Eigen::VectorXf::Constant(1, 1.0f), result);
  const State s = env.state();
  EXPECT_LT(s.thetaDot, 0.0);  // the push tips the pole backwards
  CartPoleEnv created(core::configFrom<CartPoleConfig>(params));
  EXPECT_EQ(created.observationSpace().high[0], 2.0f);
}

TEST(CartPole, BalancingControllerIsTruncatedAtFiveHundredSteps) {
  const core::SceneEntry& entry = core::testing::catalog().scenes.find("cartpole", {}, "scene");
  auto env = core::makeAgentBatchEnv(entry, core::ParamSet(entry.paramSpecs()), {}, 2);
  env->reset(0);
  core::AgentBatch& batch = env->batch(0);
  for (int step = 1; step <= 500; ++step) {
    // Push towards where the pole (and, weakly, the cart) is heading.
    for (int i = 0; i < 2; ++i) {
      const auto o = batch.observations.col(i);
      batch.actions(0, i) = (o[2] + 0.5f * o[3] + 0.05f * o[0] + 0.1f * o[1]) > 0.0f ? 1.0f : 0.0f;
    }
    env->step();
    if (step < 500) {
      ASSERT_TRUE(batch.finishedEpisodes.empty()) << "fell at step " << step;
    }
  }
  ASSERT_EQ(batch.finishedEpisodes.size(), 2u);
  for (const auto& summary : batch.finishedEpisodes) {
    EXPECT_TRUE(summary.truncated);
    EXPECT_EQ(summary.length, 500);
    EXPECT_EQ(summary.episodeReturn, 500.0);
  }
}

}  // namespace
}  // namespace dojo::scenes
