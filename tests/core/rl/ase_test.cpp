// ASE and ASE-ACE: one update against hand-computed values, the registered defaults (the L-maze
// learning and resume checks are in tests/integration/rl/).
#include <gtest/gtest.h>

#include "core/rl/ase/ase_algorithm.h"
#include "tests/core/rl/test_algorithms.h"
#include "tests/core/rl/tiny_behaviour.h"

namespace dojo::rl {
namespace {

using tiny_testing::stepBatch;
using tiny_testing::tinyBehaviour;

TEST(Ase, OneStepMatchesHandComputedTraceAndWeights) {
  AseConfig config;
  config.noiseStd = 0.0;  // deterministic outputs
  config.learningRate = 0.5;
  config.logInterval = 1;
  config.eligibilityDecay = 0.9;
  AseAlgorithm ase(config, tinyBehaviour(), 1);
  ase.weights() << 0.2f, 0.4f,  // action 0
      0.1f, 0.3f;               // action 1
  Eigen::MatrixXf obs(2, 1), actions;
  obs << 1.0f, 1.0f;
  // y = (0.6, 0.4): action 0, y_a = 0.6.
  ase.act(obs, actions);
  EXPECT_EQ(actions(0, 0), 0.0f);
  ase.observe(stepBatch(1.0f, false, Eigen::Vector2f(0.0f, 1.0f)), {1, 10});
  ASSERT_TRUE(ase.wantsUpdate());
  ase.update({1, 10});
  // e_0 = 0.1 · (0.6 · x − 0.36 · W_0) = 0.1 · (0.6 − 0.072, 0.6 − 0.144); e_1 = 0.
  const Eigen::MatrixXf& e = ase.eligibility(0);
  EXPECT_NEAR(e(0, 0), 0.0528f, 1e-6f);
  EXPECT_NEAR(e(0, 1), 0.0456f, 1e-6f);
  EXPECT_EQ(e(1, 0), 0.0f);
  // W ← W + α · R · e.
  EXPECT_NEAR(ase.weights()(0, 0), 0.2f + 0.5f * 0.0528f, 1e-6f);
  EXPECT_NEAR(ase.weights()(0, 1), 0.4f + 0.5f * 0.0456f, 1e-6f);
  EXPECT_FLOAT_EQ(ase.weights()(1, 0), 0.1f);

  // Second step without reward: the trace decays and row 0 (chosen again) gets the new term; W stays.
  const Eigen::MatrixXf w = ase.weights();
  obs << 0.0f, 1.0f;
  ase.act(obs, actions);  // y = (0.4228, 0.3): action 0 again
  EXPECT_EQ(actions(0, 0), 0.0f);
  ase.observe(stepBatch(0.0f, false, Eigen::Vector2f(1.0f, 0.0f)), {2, 10});
  ase.update({2, 10});
  const float y = w(0, 1);
  EXPECT_NEAR(ase.eligibility(0)(0, 0), 0.9f * 0.0528f + 0.1f * (0.0f - y * y * w(0, 0)), 1e-6f);
  EXPECT_NEAR(ase.eligibility(0)(0, 1), 0.9f * 0.0456f + 0.1f * (y - y * y * w(0, 1)), 1e-6f);
  EXPECT_EQ(ase.weights(), w);
}

TEST(Ase, OriginalCodeVariantTracesTheActionOnBipolarInputs) {
  AseConfig config;
  config.noiseStd = 0.0;
  config.learningRate = 0.5;
  config.traceRule = AseTraceRule::Action;
  config.bipolarInputs = true;
  config.logInterval = 1;
  AseAlgorithm ase(config, tinyBehaviour(), 1);
  ase.weights() << 0.2f, 0.4f, 0.1f, 0.3f;
  Eigen::MatrixXf obs(2, 1), actions;
  obs << 1.0f, 0.0f;  // seen as (1, −1): y = (−0.2, −0.2) → the first maximum, action 0
  ase.act(obs, actions);
  EXPECT_EQ(actions(0, 0), 0.0f);
  ase.observe(stepBatch(1.0f, false, Eigen::Vector2f(0.0f, 1.0f)), {1, 10});
  ase.update({1, 10});
  // e_0 = (1 − δ) · x = 0.1 · (1, −1); W_0 += α · R · e_0.
  EXPECT_NEAR(ase.eligibility(0)(0, 0), 0.1f, 1e-6f);
  EXPECT_NEAR(ase.eligibility(0)(0, 1), -0.1f, 1e-6f);
  EXPECT_NEAR(ase.weights()(0, 0), 0.25f, 1e-6f);
  EXPECT_NEAR(ase.weights()(0, 1), 0.35f, 1e-6f);
  // With random_action_prob = 1 every action is drawn uniformly.
  config.randomActionProb = 1.0;
  AseAlgorithm random(config, tinyBehaviour(), 2);
  random.weights() << 10.0f, 10.0f, -10.0f, -10.0f;
  int ones = 0;
  for (int i = 0; i < 1000; ++i) {
    random.act(obs, actions);
    ones += actions(0, 0) == 1.0f;
  }
  EXPECT_NEAR(ones, 500, 80);
}

TEST(AseAce, OneStepMatchesHandComputedCriticAndInternalReward) {
  AseConfig config;
  config.noiseStd = 0.0;
  config.learningRate = 0.5;
  config.adaptiveCritic = true;
  config.logInterval = 1;
  config.gamma = 0.9;
  config.inputTraceDecay = 0.7;
  AseAlgorithm ase(config, tinyBehaviour(), 1);
  ase.weights() << 0.2f, 0.4f, 0.1f, 0.3f;
  ase.criticWeights() << 0.5f, -0.2f;
  Eigen::MatrixXf obs(2, 1), actions;
  obs << 1.0f, 0.0f;
  ase.act(obs, actions);  // y = (0.2, 0.1): action 0
  ase.observe(stepBatch(0.0f, false, Eigen::Vector2f(0.0f, 1.0f)), {1, 10});
  ase.update({1, 10});
  // r(t) = 0.5, r(t+1) = −0.2, r̂ = 0 + 0.9 · (−0.2) − 0.5 = −0.68; x̄ = 0.3 · x = (0.3, 0).
  const float rHat = -0.68f;
  EXPECT_NEAR(ase.inputTrace(0)[0], 0.3f, 1e-6f);
  // W_ACE ← W_ACE + α (r̂ x̄ − r(t)² W_ACE).
  EXPECT_NEAR(ase.criticWeights()[0], 0.5f + 0.5f * (rHat * 0.3f - 0.25f * 0.5f), 1e-6f);
  EXPECT_NEAR(ase.criticWeights()[1], -0.2f + 0.5f * (0.0f - 0.25f * -0.2f), 1e-6f);
  // The ASE uses r̂: e_0 = 0.1 · (0.2 · x − 0.04 · W_0) = (0.0192, −0.0016).
  EXPECT_NEAR(ase.weights()(0, 0), 0.2f + 0.5f * rHat * 0.0192f, 1e-6f);
  EXPECT_NEAR(ase.weights()(0, 1), 0.4f + 0.5f * rHat * -0.0016f, 1e-6f);
  // A terminal step does not bootstrap and clears the traces.
  obs << 0.0f, 1.0f;
  const Eigen::RowVectorXf critic = ase.criticWeights();
  ase.act(obs, actions);
  ase.observe(stepBatch(1.0f, true, Eigen::Vector2f(1.0f, 1.0f)), {2, 10});
  ase.update({2, 10});
  const float value = critic[1];
  const float rHat2 = 1.0f - value;
  const float trace1 = 0.7f * 0.0f + 0.3f * 1.0f;
  EXPECT_NEAR(ase.criticWeights()[1], value + 0.5f * (rHat2 * trace1 - value * value * value), 1e-6f);
  EXPECT_EQ(ase.eligibility(0).norm(), 0.0f);
  EXPECT_EQ(ase.inputTrace(0).norm(), 0.0f);
}

TEST(Ase, RegisteredWithThePapersDefaults) {
  const auto& ase = testAlgorithms().find("ase", {}, "algorithm");
  const auto& ace = testAlgorithms().find("ase_ace", {}, "algorithm");
  const ParamSet aseParams(ase.paramSpecs()), aceParams(ace.paramSpecs());
  EXPECT_EQ(std::get<bool>(aseParams.value("adaptive_critic")), false);
  EXPECT_EQ(std::get<bool>(aceParams.value("adaptive_critic")), true);
  EXPECT_DOUBLE_EQ(aseParams.number("learning_rate"), 0.001);
  EXPECT_DOUBLE_EQ(aseParams.number("eligibility_decay"), 0.9);
  EXPECT_DOUBLE_EQ(aseParams.number("noise_std"), 0.5);
  EXPECT_DOUBLE_EQ(aceParams.number("gamma"), 0.99);
  EXPECT_DOUBLE_EQ(aceParams.number("input_trace_decay"), 0.7);
  EXPECT_DOUBLE_EQ(aceParams.number("log_interval"), 100);
  for (const auto& spec : ace.paramSpecs()) EXPECT_FALSE(spec.help.empty()) << spec.key;
}

}  // namespace
}  // namespace dojo::rl
