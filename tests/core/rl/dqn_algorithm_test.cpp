// DqnAlgorithm: targets against hand values, ε schedule, learning a chain with a known optimal
// policy (plain, Double DQN with prioritized replay, AdamW + BatchNorm), the L1 / MSE losses on a
// skewed bandit (median against mean), determinism and save/load.
#include <gtest/gtest.h>

#include "core/rl/dqn/dqn_algorithm.h"
#include "core/rl/dqn/dqn_targets.h"
#include "tests/core/rl/offpolicy_test_envs.h"
#include "tests/core/rl/test_algorithms.h"

namespace dojo::rl {
namespace {

using offpolicy_testing::ChainEnv;
using offpolicy_testing::TinyLoop;

DqnConfig chainConfig() {
  DqnConfig config;
  config.learningRate = 1e-3;
  config.bufferSize = 5000;
  config.learningStarts = 200;
  config.batchSize = 32;
  config.gamma = 0.9;
  config.trainFreq = 1;
  config.targetUpdateInterval = 100;
  config.explorationFraction = 0.3;
  config.netArch = {32};
  return config;
}

std::vector<double> flatten(const std::vector<UpdateStats>& stats) {
  std::vector<double> out;
  for (const auto& s : stats)
    for (const auto& [key, value] : s) out.push_back(value);
  return out;
}

// True when the greedy policy moves right in every non-goal cell.
void expectAlwaysRight(DqnAlgorithm& algo, int length) {
  Eigen::MatrixXf obs = Eigen::MatrixXf::Identity(length, length - 1), actions;
  algo.predict(obs, actions);
  for (int cell = 0; cell < length - 1; ++cell) EXPECT_EQ(actions(0, cell), 1.0f) << "cell " << cell;
}

TEST(DqnTargets, PlainAndDoubleTargetsMatchHandValues) {
  const Eigen::VectorXf rewards = Eigen::Vector3f(1.0f, 0.5f, -1.0f);
  const Eigen::VectorXf terminated = Eigen::Vector3f(0.0f, 1.0f, 0.0f);
  Eigen::MatrixXf nextTarget(2, 3), nextOnline(2, 3);
  nextTarget << 1.0f, 3.0f, -2.0f,  //
      2.0f, 0.0f, -4.0f;
  nextOnline << 5.0f, 0.0f, -1.0f,  //
      0.0f, 9.0f, 7.0f;
  Eigen::MatrixXf plain, doubled;
  dqnTargets(rewards, terminated, nextTarget, nullptr, 0.9f, plain);
  dqnTargets(rewards, terminated, nextTarget, &nextOnline, 0.9f, doubled);
  // Plain: max of the target's values.
  EXPECT_FLOAT_EQ(plain(0, 0), 1.0f + 0.9f * 2.0f);
  EXPECT_FLOAT_EQ(plain(0, 1), 0.5f);
  EXPECT_FLOAT_EQ(plain(0, 2), -1.0f + 0.9f * -2.0f);
  // Double: the online argmax (0, 1, 1) scored by the target.
  EXPECT_FLOAT_EQ(doubled(0, 0), 1.0f + 0.9f * 1.0f);
  EXPECT_FLOAT_EQ(doubled(0, 1), 0.5f);
  EXPECT_FLOAT_EQ(doubled(0, 2), -1.0f + 0.9f * -4.0f);
}

TEST(DqnAlgorithm, RegistryEntryAcceptsDiscreteActionsOnly) {
  const auto* entry = testAlgorithms().findOrNull("dqn");
  ASSERT_NE(entry, nullptr);
  const core::Space obs = core::Space::box(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4));
  EXPECT_TRUE(entry->supports(obs, core::Space::discrete(2)));
  EXPECT_FALSE(entry->supports(obs, core::Space::box(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1))));
  EXPECT_FALSE(entry->supports(obs, core::Space::multiDiscrete({2, 2})));
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 1);
  core::ParamSet params(entry->paramSpecs());
  params.set("buffer_size", 100LL);
  params.set("optimizer", std::string("adamw"));
  params.set("normalization", std::string("layer_norm"));
  auto algo = entry->create(params, loop.behaviour(), 3);
  EXPECT_EQ(algo->updateStatKeys(), (std::vector<std::string>{"train/loss", "train/q_mean", "train/exploration_rate",
                                                              "train/learning_rate", "train/n_updates"}));
}

TEST(DqnAlgorithm, ExplorationRateFollowsTheLinearSchedule) {
  DqnConfig config = chainConfig();
  config.explorationInitialEps = 1.0;
  config.explorationFinalEps = 0.1;
  config.explorationFraction = 0.5;
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 1);
  DqnAlgorithm algo(config, loop.behaviour(), 3);
  EXPECT_DOUBLE_EQ(algo.explorationRate(), 1.0);
  loop.train(algo, 250, 1000);  // a quarter of the run: halfway down the ramp
  EXPECT_NEAR(algo.explorationRate(), 0.55, 1e-9);
  EXPECT_EQ(algo.scheduleValues().front().first, "train/exploration_rate");
  EXPECT_NEAR(algo.scheduleValues().front().second, 0.55, 1e-9);
  loop.train(algo, 500, 1000);
  EXPECT_DOUBLE_EQ(algo.explorationRate(), 0.1);
}

TEST(DqnAlgorithm, LearnsToWalkTheChain) {
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 2);
  DqnAlgorithm algo(chainConfig(), loop.behaviour(), 5);
  std::vector<UpdateStats> stats;
  loop.train(algo, 3000, 3000, &stats);
  expectAlwaysRight(algo, 5);
  EXPECT_DOUBLE_EQ(loop.evaluate(algo, 3, 1), 1.0);
  // Q(start, right) approaches γ³ = 0.729.
  Eigen::MatrixXf start = Eigen::MatrixXf::Zero(5, 1);
  start(0, 0) = 1.0f;
  nn::Network q = algo.qNetwork();
  EXPECT_NEAR(q.forward(start)(1, 0), 0.729f, 0.1f);
  EXPECT_EQ(stats.back()[4].second, static_cast<double>(stats.size()));  // one gradient step per phase
}

TEST(DqnAlgorithm, DoubleDqnWithPrioritizedReplayLearnsTheChain) {
  DqnConfig config = chainConfig();
  config.doubleQ = true;
  config.prioritizedReplay = true;
  config.tau = 0.1;
  config.targetUpdateInterval = 10;
  TinyLoop<ChainEnv> loop(ChainEnv{}, 2, 3);
  DqnAlgorithm algo(config, loop.behaviour(), 6);
  loop.train(algo, 1500, 3000);
  expectAlwaysRight(algo, 5);
}

TEST(DqnAlgorithm, AdamWWithBatchNormLearnsTheChain) {
  DqnConfig config = chainConfig();
  config.optimizer = nn::OptimizerOptions::Kind::AdamW;
  config.weightDecay = 1e-4;
  config.normalization = nn::Normalization::BatchNorm;
  config.netArch = {32, 32};
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 4);
  DqnAlgorithm algo(config, loop.behaviour(), 7);
  loop.train(algo, 3000, 3000);
  expectAlwaysRight(algo, 5);
}

// Q(s, a) of the bandit's one observation after training on uniformly random actions.
Eigen::Vector2f trainedBanditValues(DqnLoss loss) {
  DqnConfig config;
  config.loss = loss;
  config.learningRate = 3e-3;
  config.bufferSize = 4000;
  config.learningStarts = 100;
  config.batchSize = 64;
  config.trainFreq = 1;
  config.targetUpdateInterval = 1;
  config.explorationInitialEps = 1.0;
  config.explorationFinalEps = 1.0;
  config.netArch = {8};
  TinyLoop<offpolicy_testing::SkewedBanditEnv> loop(offpolicy_testing::SkewedBanditEnv{}, 1, 11);
  DqnAlgorithm algo(config, loop.behaviour(), 12);
  loop.train(algo, 4000, 4000);
  nn::Network q = algo.qNetwork();
  const Eigen::MatrixXf obs = Eigen::MatrixXf::Ones(1, 1);
  return q.forward(obs).col(0);
}

TEST(DqnAlgorithm, L1LossLearnsTheMedianAndMseTheMean) {
  // Terminal one-step payouts: y = r. L1's Q(0) → median 0, MSE's and Huber's → mean 1/3; Q(1) → 0.25.
  const Eigen::Vector2f l1 = trainedBanditValues(DqnLoss::L1);
  const Eigen::Vector2f mse = trainedBanditValues(DqnLoss::Mse);
  const Eigen::Vector2f huber = trainedBanditValues(DqnLoss::Huber);
  EXPECT_NEAR(l1[0], 0.0f, 0.05f);
  EXPECT_NEAR(l1[1], 0.25f, 0.05f);
  EXPECT_NEAR(mse[0], 1.0f / 3.0f, 0.07f);
  EXPECT_NEAR(mse[1], 0.25f, 0.05f);
  EXPECT_NEAR(huber[0], 1.0f / 3.0f, 0.07f);
  // So the greedy choices differ: L1 takes the sure 0.25, the mean regressions the gamble.
  EXPECT_GT(l1[1], l1[0]);
  EXPECT_GT(mse[0], mse[1]);
}

TEST(DqnAlgorithm, L1LossLearnsTheChain) {
  // The seed's gym-study DQN: L1 loss, max over the target network, a target copy period.
  DqnConfig config = chainConfig();
  config.loss = DqnLoss::L1;
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 2);
  DqnAlgorithm algo(config, loop.behaviour(), 5);
  loop.train(algo, 3000, 3000);
  expectAlwaysRight(algo, 5);
  EXPECT_DOUBLE_EQ(loop.evaluate(algo, 3, 1), 1.0);
}

TEST(DqnAlgorithm, DuelingStreamsAggregateAsValuePlusCentredAdvantage) {
  // stable-baselines' dueling DQN: a value stream and an advantage stream, each net_arch, over the
  // observation; Q = V + A − mean A. The Double-DQN target then reads these Q-values (hand values above).
  DqnConfig config = chainConfig();
  config.dueling = true;
  core::Rng rng(4);
  const core::Space obs = core::Space::box(Eigen::VectorXf::Zero(5), Eigen::VectorXf::Ones(5));
  DqnQFunction q(config, obs, 3, rng);
  const auto parts = q.parts();
  ASSERT_EQ(parts.size(), 2u);  // value stream, advantage stream; no shared layers
  EXPECT_EQ(parts[0]->outputSize(), 1);
  EXPECT_EQ(parts[1]->outputSize(), 3);
  EXPECT_EQ(parts[1]->layers().front()->outputSize(), 32);  // net_arch [32]
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(5, 4);
  const Eigen::MatrixXf values = q.forward(x);
  const Eigen::MatrixXf v = parts[0]->forward(x);
  const Eigen::MatrixXf a = parts[1]->forward(x);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(values(k, i), v(0, i) + a(k, i) - a.col(i).mean(), 1e-5f);
  // ∂Q_k/∂V = 1 for every k, and the advantages' gradient is centred: a gradient on one Q moves V by
  // its full size and that action's advantage by (1 − 1/3) of it.
  Eigen::MatrixXf grad = Eigen::MatrixXf::Zero(3, 4);
  grad(1, 0) = 1.0f;
  q.forward(x);
  q.zeroGradients();
  q.backward(grad);
  const nn::Vector valueBias = parts[0]->gradients().tail(1);
  EXPECT_FLOAT_EQ(valueBias[0], 1.0f);
  const nn::Vector advantageBias = parts[1]->gradients().tail(3);
  EXPECT_FLOAT_EQ(advantageBias[0], -1.0f / 3.0f);
  EXPECT_FLOAT_EQ(advantageBias[1], 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(advantageBias[2], -1.0f / 3.0f);
}

TEST(DqnAlgorithm, DoubleDuelingDqnLearnsTheChainAndResumesExactly) {
  DqnConfig config = chainConfig();
  config.doubleQ = true;
  config.dueling = true;
  config.prioritizedReplay = true;
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 2);
  DqnAlgorithm algo(config, loop.behaviour(), 5);
  loop.train(algo, 3000, 3000);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Identity(5, 4), actions;
  algo.predict(obs, actions);
  for (int cell = 0; cell < 4; ++cell) EXPECT_EQ(actions(0, cell), 1.0f) << "cell " << cell;
  EXPECT_TRUE(algo.exportPolicy().actionRule.empty());  // two streams: not one exportable network
  // Resume: the same continuation from a saved state.
  DqnAlgorithm resumed(config, loop.behaviour(), 77);
  offpolicy_testing::loadState(resumed, offpolicy_testing::saveState(algo));
  TinyLoop<ChainEnv> loopCopy = loop;
  std::vector<float> actionsA, actionsB;
  loop.train(algo, 200, 4000, nullptr, &actionsA);
  loopCopy.train(resumed, 200, 4000, nullptr, &actionsB);
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(offpolicy_testing::saveState(algo), offpolicy_testing::saveState(resumed));
  // A plain DQN's state does not load into a dueling one.
  config.dueling = false;
  DqnAlgorithm plain(config, loop.behaviour(), 5);
  EXPECT_THROW(offpolicy_testing::loadState(algo, offpolicy_testing::saveState(plain)), core::InputError);
}

TEST(DqnAlgorithm, SameSeedGivesIdenticalRuns) {
  DqnConfig config = chainConfig();
  config.prioritizedReplay = true;
  TinyLoop<ChainEnv> loopA(ChainEnv{}, 3, 4), loopB(ChainEnv{}, 3, 4);
  DqnAlgorithm a(config, loopA.behaviour(), 9), b(config, loopB.behaviour(), 9);
  std::vector<UpdateStats> statsA, statsB;
  std::vector<float> actionsA, actionsB;
  loopA.train(a, 300, 900, &statsA, &actionsA);
  loopB.train(b, 300, 900, &statsB, &actionsB);
  ASSERT_FALSE(statsA.empty());
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(flatten(statsA), flatten(statsB));
}

TEST(DqnAlgorithm, SaveLoadResumesExactly) {
  for (bool prioritized : {false, true}) {
    DqnConfig config = chainConfig();
    config.prioritizedReplay = prioritized;
    config.doubleQ = prioritized;
    TinyLoop<ChainEnv> loop(ChainEnv{}, 2, 4);
    DqnAlgorithm original(config, loop.behaviour(), 9);
    loop.train(original, 250, 1000);
    DqnAlgorithm resumed(config, loop.behaviour(), 4321);
    offpolicy_testing::loadState(resumed, offpolicy_testing::saveState(original));
    TinyLoop<ChainEnv> loopCopy = loop;
    std::vector<UpdateStats> statsA, statsB;
    std::vector<float> actionsA, actionsB;
    loop.train(original, 200, 1000, &statsA, &actionsA);
    loopCopy.train(resumed, 200, 1000, &statsB, &actionsB);
    ASSERT_FALSE(statsA.empty());
    EXPECT_EQ(actionsA, actionsB) << "prioritized " << prioritized;
    EXPECT_EQ(flatten(statsA), flatten(statsB)) << "prioritized " << prioritized;
    EXPECT_EQ(offpolicy_testing::saveState(original), offpolicy_testing::saveState(resumed));
    // A state with the other replay kind is refused.
    config.prioritizedReplay = !prioritized;
    DqnAlgorithm otherKind(config, loop.behaviour(), 9);
    EXPECT_THROW(offpolicy_testing::loadState(otherKind, offpolicy_testing::saveState(original)), core::InputError);
  }
}

TEST(DqnAlgorithm, LogIntervalReportsTheMeanOfItsPhases) {
  // Every phase reported, and the same learning reported every 4th phase as the mean of four.
  DqnConfig config = chainConfig();
  TinyLoop<ChainEnv> loopEach(ChainEnv{}, 2, 4);
  TinyLoop<ChainEnv> loopGrouped = loopEach;
  DqnAlgorithm each(config, loopEach.behaviour(), 9);
  config.logInterval = 4;
  DqnAlgorithm grouped(config, loopGrouped.behaviour(), 9);
  std::vector<UpdateStats> statsEach, statsGrouped;
  std::vector<float> actionsEach, actionsGrouped;
  loopEach.train(each, 300, 1000, &statsEach, &actionsEach);
  loopGrouped.train(grouped, 300, 1000, &statsGrouped, &actionsGrouped);
  EXPECT_EQ(actionsEach, actionsGrouped);  // logging never changes learning
  ASSERT_EQ(statsEach.size(), statsGrouped.size());
  ASSERT_GE(statsEach.size(), 8u);
  for (std::size_t i = 0; i + 4 <= statsEach.size(); i += 4) {
    for (std::size_t j = i; j < i + 3; ++j) EXPECT_TRUE(statsGrouped[j].empty()) << j;
    const UpdateStats& report = statsGrouped[i + 3];
    ASSERT_EQ(report.size(), statsEach[i].size());
    for (std::size_t k = 0; k < report.size(); ++k) {
      double mean = 0.0;
      for (std::size_t j = i; j < i + 4; ++j) mean += statsEach[j][k].second / 4.0;
      const double expected = report[k].first == "train/n_updates" ? statsEach[i + 3][k].second : mean;
      EXPECT_NEAR(report[k].second, expected, 1e-9 * (1.0 + std::abs(expected))) << report[k].first;
    }
  }
  // A state saved mid-interval resumes the interval exactly.
  DqnAlgorithm resumed(config, loopGrouped.behaviour(), 1);
  offpolicy_testing::loadState(resumed, offpolicy_testing::saveState(grouped));
  EXPECT_EQ(offpolicy_testing::saveState(grouped), offpolicy_testing::saveState(resumed));
}

TEST(DqnAlgorithm, LiveEditsApply) {
  TinyLoop<ChainEnv> loop(ChainEnv{}, 1, 4);
  DqnAlgorithm algo(chainConfig(), loop.behaviour(), 9);
  core::ParamSet edited = algo.params();
  edited.set("learning_rate", 5e-4);
  edited.set("exploration_initial_eps", 0.5);
  edited.set("exploration_final_eps", 0.5);
  edited.set("gradient_steps", 2LL);
  algo.setParams(edited);
  std::vector<UpdateStats> stats;
  loop.train(algo, 300, 1000, &stats);
  ASSERT_FALSE(stats.empty());
  EXPECT_DOUBLE_EQ(algo.explorationRate(), 0.5);
  EXPECT_DOUBLE_EQ(stats.back()[3].second, 5e-4);
  EXPECT_EQ(stats.back()[4].second, 2.0 * static_cast<double>(stats.size()));
}

}  // namespace
}  // namespace dojo::rl
