// SAC and DQN with a CNN feature extractor: they learn tiny image tasks (the DQN one needs the extra
// feature), the critics share one trunk, runs are deterministic for a thread count, checkpoints resume
// exactly, and a non-image observation is refused naming the key.
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "core/rl/dqn/dqn_algorithm.h"
#include "core/rl/sac/sac_algorithm.h"
#include "tests/core/rl/cnn_test_envs.h"

namespace dojo::rl {
namespace {

using offpolicy_testing::BrightPixelEnv;
using offpolicy_testing::PixelTargetEnv;
using offpolicy_testing::TinyLoop;

ExtractorSettings tinyCnn(int extraChannels, int threads) {
  ExtractorSettings features;
  features.extractor = Extractor::Custom;
  features.conv = {8, 3, 1};
  features.featuresDim = 32;
  features.extraChannels = extraChannels;
  features.learnerThreads = threads;
  return features;
}

DqnConfig cnnDqn(int threads = 1) {
  DqnConfig config;
  config.learningRate = 1e-3;
  config.bufferSize = 5000;
  config.learningStarts = 200;
  config.batchSize = 32;
  config.trainFreq = 1;
  config.targetUpdateInterval = 100;
  config.explorationFraction = 0.5;
  config.gamma = 0.0;
  config.netArch = {32};
  config.features = tinyCnn(1, threads);
  return config;
}

SacConfig cnnSac(int threads = 1) {
  SacConfig config;
  config.learningRate = 3e-3;
  config.bufferSize = 5000;
  config.learningStarts = 200;
  config.batchSize = 64;
  config.gamma = 0.0;
  config.netArch = {32, 32};
  config.features = tinyCnn(0, threads);
  return config;
}

TEST(CnnExtractor, DqnLearnsWhereTheBrightPixelIsAndReadsTheExtraFeature) {
  TinyLoop<BrightPixelEnv> loop(BrightPixelEnv{}, 1, 3);
  DqnAlgorithm algo(cnnDqn(), loop.behaviour(), 5);
  // Trunk (conv 8@3×3 → 288 → FC 32, plus the flip bit) under the Q MLP, all in one network.
  EXPECT_EQ(algo.qNetwork().layers().front()->kind(), "image_features");
  EXPECT_EQ(algo.qNetwork().layers().front()->outputSize(), 33);
  loop.train(algo, 4000, 4000);
  // Random play scores 0.5; the flip bit decides half of the answers, so ignoring it caps at 0.5 too.
  EXPECT_GT(loop.evaluate(algo, 200, 17), 0.9);
}

TEST(CnnExtractor, SacLearnsTheTargetThePixelColumnEncodes) {
  TinyLoop<PixelTargetEnv> loop(PixelTargetEnv{}, 1, 2);
  SacAlgorithm algo(cnnSac(), loop.behaviour(), 7);
  // The critics share one trunk; their heads read [features; a].
  ASSERT_EQ(algo.criticTrunk().layers().size(), 1u);
  EXPECT_EQ(algo.critic(0).inputSize(), 32 + 1);
  EXPECT_EQ(algo.actor().layers().front()->kind(), "image_features");
  loop.train(algo, 3000, 3000);
  EXPECT_GT(loop.evaluate(algo, 100, 99), -0.05);  // a constant action scores about −0.43
}

TEST(CnnExtractor, TwoThreadRunsAreIdenticalAndCloseToOneThread) {
  auto run = [](int threads) {
    TinyLoop<PixelTargetEnv> loop(PixelTargetEnv{}, 2, 4);
    SacAlgorithm algo(cnnSac(threads), loop.behaviour(), 9);
    loop.train(algo, 300, 600);
    return algo.actor().parameters();
  };
  const nn::Vector two = run(2);
  EXPECT_EQ(run(2), two);
  EXPECT_LT((run(1) - two).cwiseAbs().maxCoeff(), 1e-2f);
}

TEST(CnnExtractor, SacCheckpointResumesExactly) {
  TinyLoop<PixelTargetEnv> loop(PixelTargetEnv{}, 2, 4);
  SacAlgorithm original(cnnSac(2), loop.behaviour(), 9);
  loop.train(original, 250, 1000);
  const std::string state = offpolicy_testing::saveState(original);
  SacAlgorithm resumed(cnnSac(2), loop.behaviour(), 1234);
  offpolicy_testing::loadState(resumed, state);
  TinyLoop<PixelTargetEnv> loopCopy = loop;
  std::vector<float> actionsA, actionsB;
  loop.train(original, 100, 1000, nullptr, &actionsA);
  loopCopy.train(resumed, 100, 1000, nullptr, &actionsB);
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(original.criticTrunk().parameters(), resumed.criticTrunk().parameters());
  EXPECT_EQ(offpolicy_testing::saveState(original), offpolicy_testing::saveState(resumed));
  // An MLP learner refuses the CNN state.
  SacConfig mlp = cnnSac();
  mlp.features.extractor = Extractor::Mlp;
  SacAlgorithm other(mlp, loop.behaviour(), 1);
  EXPECT_THROW(offpolicy_testing::loadState(other, state), core::InputError);
}

TEST(CnnExtractor, DqnCheckpointResumesExactly) {
  TinyLoop<BrightPixelEnv> loop(BrightPixelEnv{}, 2, 4);
  DqnAlgorithm original(cnnDqn(), loop.behaviour(), 9);
  loop.train(original, 300, 1000);
  const std::string state = offpolicy_testing::saveState(original);
  DqnAlgorithm resumed(cnnDqn(), loop.behaviour(), 1234);
  offpolicy_testing::loadState(resumed, state);
  TinyLoop<BrightPixelEnv> loopCopy = loop;
  std::vector<float> actionsA, actionsB;
  loop.train(original, 100, 1000, nullptr, &actionsA);
  loopCopy.train(resumed, 100, 1000, nullptr, &actionsB);
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(offpolicy_testing::saveState(original), offpolicy_testing::saveState(resumed));
}

TEST(CnnExtractor, RefusesAnObservationThatIsNotAnImage) {
  BehaviourInfo info;
  info.observationSpace = core::Space::box(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4));
  info.actionSpace = core::Space::discrete(2);
  info.numAgents = 1;
  try {
    DqnAlgorithm algo(cnnDqn(), info, 1);
    FAIL() << "a CNN was built over a flat observation";
  } catch (const core::InputError& error) {
    EXPECT_EQ(error.where().key, "extractor");
  }
  // Extra channels that leave no image.
  TinyLoop<BrightPixelEnv> loop(BrightPixelEnv{}, 1, 3);
  DqnConfig config = cnnDqn();
  config.features.extraChannels = 2;
  EXPECT_THROW(DqnAlgorithm(config, loop.behaviour(), 1), core::InputError);
}

}  // namespace
}  // namespace dojo::rl
