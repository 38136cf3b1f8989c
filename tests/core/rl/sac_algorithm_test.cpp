// SacAlgorithm: registry entry, action bounds, replay of truncations, learning a 1-D task with a
// known optimum, live edits, determinism and an exact save/load resume.
#include <gtest/gtest.h>

#include "core/rl/sac/sac_algorithm.h"
#include "tests/core/rl/offpolicy_test_envs.h"
#include "tests/core/rl/test_algorithms.h"

namespace dojo::rl {
namespace {

using offpolicy_testing::TargetEnv;
using offpolicy_testing::TinyLoop;

SacConfig smallConfig() {
  SacConfig config;
  config.learningRate = 3e-3;
  config.bufferSize = 5000;
  config.learningStarts = 200;
  config.batchSize = 64;
  config.netArch = {32, 32};
  return config;
}

std::vector<double> flatten(const std::vector<UpdateStats>& stats) {
  std::vector<double> out;
  for (const auto& s : stats)
    for (const auto& [key, value] : s) out.push_back(value);
  return out;
}

TEST(SacAlgorithm, RegistryEntryAcceptsBoundedBoxActionsOnly) {
  const auto* entry = testAlgorithms().findOrNull("sac");
  ASSERT_NE(entry, nullptr);
  const core::Space obs = core::Space::box(Eigen::VectorXf::Constant(3, -1), Eigen::VectorXf::Ones(3));
  EXPECT_TRUE(
      entry->supports(obs, core::Space::box(Eigen::VectorXf::Constant(1, -2), Eigen::VectorXf::Constant(1, 2))));
  EXPECT_FALSE(entry->supports(obs, core::Space::discrete(3)));
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(
      entry->supports(obs, core::Space::box(Eigen::VectorXf::Constant(1, -inf), Eigen::VectorXf::Constant(1, inf))));
  // Creating from the registry's defaults works and reports the documented keys.
  TinyLoop<TargetEnv> loop(TargetEnv{}, 1, 1);
  core::ParamSet params(entry->paramSpecs());
  params.set("buffer_size", 100LL);
  auto algo = entry->create(params, loop.behaviour(), 3);
  EXPECT_EQ(algo->updateStatKeys(),
            (std::vector<std::string>{"train/actor_loss", "train/critic_loss", "train/ent_coef", "train/ent_coef_loss",
                                      "train/learning_rate", "train/n_updates"}));
  EXPECT_EQ(std::get<long long>(algo->params().value("buffer_size")), 100);
}

TEST(SacAlgorithm, ActionsStayInsideTheBoundsAndUpdatesFollowTrainFreq) {
  SacConfig config = smallConfig();
  config.learningStarts = 50;
  config.trainFreq = 4;
  config.gradientSteps = 3;
  TinyLoop<TargetEnv> loop(TargetEnv{}, 2, 1);
  SacAlgorithm algo(config, loop.behaviour(), 5);
  std::vector<UpdateStats> stats;
  std::vector<float> actions;
  loop.train(algo, 100, 200, &stats, &actions);
  for (float a : actions) {
    EXPECT_GE(a, -2.0f);
    EXPECT_LE(a, 2.0f);
  }
  // Phases every 4 vector steps once more than 50 env steps were taken: vector steps 28, 32, ..., 100.
  EXPECT_EQ(stats.size(), 19u);
  EXPECT_EQ(stats.back().back().first, "train/n_updates");
  EXPECT_EQ(stats.back().back().second, 19 * 3);
}

TEST(SacAlgorithm, TruncationIsStoredAsBootstrappableWithTheFinalObservation) {
  SacConfig config = smallConfig();
  config.learningStarts = 1000;
  TinyLoop<TargetEnv> loop(TargetEnv{}, 2, 1);
  SacAlgorithm algo(config, loop.behaviour(), 5);
  AgentBatch batch = loop.batch();
  batch.observations << 0.1f, 0.2f;
  Eigen::MatrixXf actions;
  algo.act(batch.observations, actions);
  batch.observations << 0.7f, 0.8f;         // after auto-reset
  batch.finalObservations << -0.5f, -0.6f;  // where the episodes ended
  batch.rewards << 1.0f, 2.0f;
  batch.terminated = {0, 1};
  batch.truncated = {1, 0};
  algo.observe(batch, {2, 100});
  ReplayBuffer copy = algo.replayBuffer();
  core::Rng rng(1);
  ReplayBatch sample;
  copy.sample(32, rng, sample);
  for (int i = 0; i < 32; ++i) {
    const bool first = sample.indices[static_cast<std::size_t>(i)] == 0;
    EXPECT_EQ(sample.observations(0, i), first ? 0.1f : 0.2f);
    EXPECT_EQ(sample.nextObservations(0, i), first ? -0.5f : -0.6f);
    EXPECT_EQ(sample.terminated[i], first ? 0.0f : 1.0f);  // truncated bootstraps, terminated does not
    EXPECT_GE(sample.actions(0, i), -1.0f);                // stored in [−1, 1]
    EXPECT_LE(sample.actions(0, i), 1.0f);
  }
}

TEST(SacAlgorithm, LearnsTheOptimalActionOfAOneStepTask) {
  TinyLoop<TargetEnv> loop(TargetEnv{}, 1, 2);
  SacAlgorithm algo(smallConfig(), loop.behaviour(), 7);
  loop.train(algo, 2500, 2500);
  // The deterministic action should match the target: the optimum a = x.
  Eigen::MatrixXf obs(1, 9), actions;
  for (int i = 0; i < 9; ++i) obs(0, i) = -0.8f + 0.2f * i;
  algo.predict(obs, actions);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(actions(0, i), obs(0, i), 0.2f) << "target " << obs(0, i);
  EXPECT_GT(loop.evaluate(algo, 50, 99), -0.03);  // random actions score about −1.67
  EXPECT_LT(algo.entropyCoefficient(), 0.5f);     // α was tuned down from 1
}

TEST(SacAlgorithm, SameSeedGivesIdenticalRuns) {
  TinyLoop<TargetEnv> loopA(TargetEnv{}, 2, 4), loopB(TargetEnv{}, 2, 4);
  SacAlgorithm a(smallConfig(), loopA.behaviour(), 9), b(smallConfig(), loopB.behaviour(), 9);
  std::vector<UpdateStats> statsA, statsB;
  std::vector<float> actionsA, actionsB;
  loopA.train(a, 300, 600, &statsA, &actionsA);
  loopB.train(b, 300, 600, &statsB, &actionsB);
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(flatten(statsA), flatten(statsB));
  EXPECT_EQ(a.actor().parameters(), b.actor().parameters());
  SacAlgorithm c(smallConfig(), loopA.behaviour(), 10);
  EXPECT_NE(a.actor().parameters(), c.actor().parameters());
}

TEST(SacAlgorithm, SaveLoadResumesExactly) {
  TinyLoop<TargetEnv> loop(TargetEnv{}, 2, 4);
  SacAlgorithm original(smallConfig(), loop.behaviour(), 9);
  loop.train(original, 250, 1000);
  const std::string state = offpolicy_testing::saveState(original);
  // A learner made with another seed continues identically once it has loaded the state.
  SacAlgorithm resumed(smallConfig(), loop.behaviour(), 1234);
  offpolicy_testing::loadState(resumed, state);
  TinyLoop<TargetEnv> loopCopy = loop;
  std::vector<UpdateStats> statsA, statsB;
  std::vector<float> actionsA, actionsB;
  loop.train(original, 150, 1000, &statsA, &actionsA);
  loopCopy.train(resumed, 150, 1000, &statsB, &actionsB);
  ASSERT_FALSE(statsA.empty());
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(flatten(statsA), flatten(statsB));
  EXPECT_EQ(original.critic(1).parameters(), resumed.critic(1).parameters());
  EXPECT_EQ(offpolicy_testing::saveState(original), offpolicy_testing::saveState(resumed));
}

TEST(SacAlgorithm, LoadRefusesMalformedStates) {
  TinyLoop<TargetEnv> loop(TargetEnv{}, 1, 4);
  SacAlgorithm algo(smallConfig(), loop.behaviour(), 9);
  loop.train(algo, 50, 100);
  const std::string state = offpolicy_testing::saveState(algo);
  SacAlgorithm other(smallConfig(), loop.behaviour(), 9);
  EXPECT_THROW(offpolicy_testing::loadState(other, state.substr(0, state.size() / 2)), core::InputError);
  EXPECT_THROW(offpolicy_testing::loadState(other, "garbage"), core::InputError);
  SacConfig wider = smallConfig();
  wider.netArch = {64, 32};
  SacAlgorithm differentNet(wider, loop.behaviour(), 9);
  EXPECT_THROW(offpolicy_testing::loadState(differentNet, state), core::InputError);
}

TEST(SacAlgorithm, LiveEditsApplyAndRestartKeysAreIgnored) {
  TinyLoop<TargetEnv> loop(TargetEnv{}, 1, 4);
  SacConfig config = smallConfig();
  config.entCoefAuto = false;
  config.entCoef = 0.2;
  SacAlgorithm algo(config, loop.behaviour(), 9);
  core::ParamSet edited = algo.params();
  edited.set("learning_rate", 1e-4);
  edited.set("ent_coef", 0.05);
  edited.set("batch_size", 16LL);
  edited.set("net_arch", std::vector<long long>{8});  // Restart: ignored while running
  algo.setParams(edited);
  EXPECT_DOUBLE_EQ(algo.params().number("learning_rate"), 1e-4);
  EXPECT_FLOAT_EQ(algo.entropyCoefficient(), 0.05f);
  EXPECT_EQ(core::formatParamValue(algo.params().value("net_arch")), "[32, 32]");
  std::vector<UpdateStats> stats;
  loop.train(algo, 300, 300, &stats);
  ASSERT_FALSE(stats.empty());
  EXPECT_DOUBLE_EQ(stats.back()[4].second, 1e-4);                      // train/learning_rate
  EXPECT_FLOAT_EQ(static_cast<float>(stats.back()[2].second), 0.05f);  // train/ent_coef
}

}  // namespace
}  // namespace dojo::rl
