// BDQ: the mean-over-branches target and the weighted per-branch loss against hand values, the
// dueling aggregation and its gradients (trunk scaled by 1/(N + 1)) against finite differences,
// learning a 2-branch bandit and a gridworld with a Box action through the discretization,
// determinism, exact resume, live edits and the registry entry.
#include <gtest/gtest.h>

#include <cmath>

#include "core/env/action_discretization.h"
#include "core/rl/bdq/bdq_algorithm.h"
#include "core/rl/bdq/bdq_update.h"
#include "tests/core/rl/offpolicy_test_envs.h"
#include "tests/core/rl/test_algorithms.h"

namespace dojo::rl {
namespace {

using offpolicy_testing::TinyLoop;
using offpolicy_testing::TinyStep;

std::vector<double> flatten(const std::vector<UpdateStats>& stats) {
  std::vector<double> out;
  for (const auto& s : stats)
    for (const auto& [key, value] : s) out.push_back(value);
  return out;
}

TEST(BdqTargets, MeanOverBranchesOfPlainAndDoubleQMatchesHandValues) {
  // Two branches (3 and 2 sub-actions), two transitions, γ = 0.9.
  std::vector<Eigen::MatrixXf> target(2), online(2);
  target[0].resize(3, 2);
  target[0] << 1, 0,  //
      4, -1,          //
      2, 3;
  target[1].resize(2, 2);
  target[1] << 5, 2,  //
      -5, 6;
  online[0].resize(3, 2);
  online[0] << 9, 0,  //
      0, 7,           //
      0, 0;
  online[1].resize(2, 2);
  online[1] << 0, 3,  //
      1, 0;
  const Eigen::VectorXf rewards = Eigen::Vector2f(1.0f, -0.5f);
  Eigen::MatrixXf plain, doubled, ended;
  bdqTargets(rewards, Eigen::Vector2f(0, 0), target, nullptr, 0.9f, plain);
  bdqTargets(rewards, Eigen::Vector2f(0, 0), target, &online, 0.9f, doubled);
  bdqTargets(rewards, Eigen::Vector2f(0, 1), target, &online, 0.9f, ended);
  // Plain: (max 4 + max 5)/2 = 4.5 and (3 + 6)/2 = 4.5.
  EXPECT_FLOAT_EQ(plain(0, 0), 1.0f + 0.9f * 4.5f);
  EXPECT_FLOAT_EQ(plain(0, 1), -0.5f + 0.9f * 4.5f);
  // Double: the online argmax (0, 1) and (1, 0) scored by the target: (1 − 5)/2 and (−1 + 2)/2.
  EXPECT_FLOAT_EQ(doubled(0, 0), 1.0f + 0.9f * -2.0f);
  EXPECT_FLOAT_EQ(doubled(0, 1), -0.5f + 0.9f * 0.5f);
  EXPECT_FLOAT_EQ(ended(0, 1), -0.5f);
}

TEST(BdqLoss, WeightedMeanOverBranchesMatchesHandValues) {
  std::vector<Eigen::MatrixXf> q(2);
  q[0].resize(3, 2);
  q[0] << 0.5f, 0,  //
      1, 0,         //
      2, 3;
  q[1].resize(2, 2);
  q[1] << 1, -1,  //
      0, 4;
  Eigen::MatrixXf actions(2, 2);
  actions << 2, 1,  //
      0, 1;
  Eigen::MatrixXf targets(1, 2);
  targets << 1, 2;
  const Eigen::VectorXf weights = Eigen::Vector2f(1.0f, 0.5f);
  // δ = (1, 0) for transition 0 and (−2, 2) for transition 1; B·N = 4.
  std::vector<Eigen::MatrixXf> grad;
  Eigen::VectorXf td;
  const float mse = bdqLoss(q, actions, targets, &weights, BdqLoss::Mse, grad, td);
  EXPECT_FLOAT_EQ(mse, (1.0f * (1 + 0) + 0.5f * (4 + 4)) / 4.0f);
  EXPECT_FLOAT_EQ(grad[0](2, 0), 2.0f * 1.0f / 4.0f);
  EXPECT_FLOAT_EQ(grad[1](0, 0), 0.0f);
  EXPECT_FLOAT_EQ(grad[0](1, 1), 0.5f * 2.0f * -2.0f / 4.0f);
  EXPECT_FLOAT_EQ(grad[1](1, 1), 0.5f * 2.0f * 2.0f / 4.0f);
  EXPECT_FLOAT_EQ(grad[0].cwiseAbs().sum(), 0.5f + 0.5f);  // only taken sub-actions get a gradient
  EXPECT_FLOAT_EQ(td[0], 0.5f);
  EXPECT_FLOAT_EQ(td[1], 2.0f);
  // Huber: ℓ(1) = 0.5, ℓ(±2) = 1.5.
  const float huber = bdqLoss(q, actions, targets, &weights, BdqLoss::Huber, grad, td);
  EXPECT_FLOAT_EQ(huber, (1.0f * 0.5f + 0.5f * 3.0f) / 4.0f);
  EXPECT_FLOAT_EQ(grad[0](2, 0), 0.25f);
  EXPECT_FLOAT_EQ(grad[0](1, 1), -0.125f);
  EXPECT_FLOAT_EQ(grad[1](1, 1), 0.125f);
  // Without weights every transition counts 1.
  EXPECT_FLOAT_EQ(bdqLoss(q, actions, targets, nullptr, BdqLoss::Mse, grad, td), (1.0f + 8.0f) / 4.0f);
}

// Σ_d Σ c_d ⊙ Q_d for fixed coefficients: a loss whose gradient on Q_d is c_d.
double probeLoss(BranchingQNetwork& net, const Eigen::MatrixXf& obs, const std::vector<Eigen::MatrixXf>& c) {
  const auto& q = net.forward(obs);
  double total = 0.0;
  for (std::size_t d = 0; d < q.size(); ++d) total += static_cast<double>(q[d].cwiseProduct(c[d]).sum());
  return total;
}

TEST(BranchingQNetwork, DuelingAggregationAndGradientsMatchFiniteDifferences) {
  core::Rng rng(3);
  BranchingQSpec spec;
  spec.sharedArch = {6};
  spec.branchArch = {5};
  spec.valueArch = {4};
  spec.branchSizes = {3, 2};
  spec.activation = nn::Activation::Tanh;
  const core::Space obsSpace = core::Space::box(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4));
  BranchingQNetwork net(ExtractorSettings{}, obsSpace, spec, rng);
  const Eigen::MatrixXf obs = Eigen::MatrixXf::Random(4, 3);

  // Q_d = V + A_d − mean A_d from the parts' own outputs (trunk, value, branches).
  const std::vector<Eigen::MatrixXf> q = net.forward(obs);
  auto parts = net.parts();
  ASSERT_EQ(parts.size(), 4u);
  const Eigen::MatrixXf features = parts[0]->forward(obs);
  const Eigen::MatrixXf value = parts[1]->forward(features);
  for (int d = 0; d < 2; ++d) {
    const Eigen::MatrixXf advantage = parts[2 + d]->forward(features);
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < spec.branchSizes[d]; ++a)
        EXPECT_NEAR(q[d](a, i), value(0, i) + advantage(a, i) - advantage.col(i).mean(), 1e-5f);
  }

  // Gradients of every part against central differences; the trunk's scaled by 1/(N + 1) = 1/3.
  std::vector<Eigen::MatrixXf> c = {Eigen::MatrixXf::Random(3, 3), Eigen::MatrixXf::Random(2, 3)};
  for (float scale : {1.0f, 1.0f / 3.0f}) {
    spec.trunkGradientScale = scale;
    core::Rng again(3);
    BranchingQNetwork scaled(ExtractorSettings{}, obsSpace, spec, again);
    scaled.forward(obs);
    scaled.zeroGradients();
    scaled.backward(c);
    auto scaledParts = scaled.parts();
    for (std::size_t k = 0; k < scaledParts.size(); ++k) {
      nn::Vector& params = scaledParts[k]->parameters();
      const nn::Vector analytic = scaledParts[k]->gradients();
      for (Eigen::Index p = 0; p < params.size(); p += 3) {
        const float saved = params[p];
        const float h = 1e-2f;
        params[p] = saved + h;
        const double up = probeLoss(scaled, obs, c);
        params[p] = saved - h;
        const double down = probeLoss(scaled, obs, c);
        params[p] = saved;
        const double numeric = (up - down) / (2.0 * h) * (k == 0 ? scale : 1.0f);
        EXPECT_NEAR(analytic[p], numeric, 2e-3 * (1.0 + std::abs(numeric))) << "part " << k << " param " << p;
      }
    }
  }
}

/// One step: MultiDiscrete {3, 3}; branch 0 pays 1 for sub-action 2, branch 1 pays 0.5 for sub-action 0.
struct TwoBranchBandit {
  core::Space observationSpace() const { return core::Space::box(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1)); }
  core::Space actionSpace() const { return core::Space::multiDiscrete({3, 3}); }
  void reset(core::Rng&, Eigen::Ref<Eigen::VectorXf> obs) { obs[0] = 1.0f; }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng&, Eigen::Ref<Eigen::VectorXf> obs) {
    TinyStep out;
    out.reward = (action[0] == 2.0f ? 1.0f : 0.0f) + (action[1] == 0.0f ? 0.5f : 0.0f);
    out.terminated = true;
    obs[0] = 1.0f;
    return out;
  }
};

/// A 4 × 4 grid observed one-hot, moved by a Box action in [−1, 1]²: each coordinate steps by the
/// sign of its action element when |a| > 0.5. The corner (3, 3) pays 1 and ends the episode; every
/// other step costs 0.05; 20 steps truncate. Optimal: three diagonal steps, return 0.9.
struct BoxGridEnv {
  int x = 0, y = 0, steps = 0;
  core::Space observationSpace() const {
    return core::Space::box(Eigen::VectorXf::Zero(16), Eigen::VectorXf::Ones(16));
  }
  core::Space actionSpace() const {
    return core::Space::box(Eigen::VectorXf::Constant(2, -1.0f), Eigen::VectorXf::Ones(2));
  }
  void observe(Eigen::Ref<Eigen::VectorXf> obs) const {
    obs.setZero();
    obs[4 * y + x] = 1.0f;
  }
  void reset(core::Rng&, Eigen::Ref<Eigen::VectorXf> obs) {
    x = y = steps = 0;
    observe(obs);
  }
  static int move(float a) { return a > 0.5f ? 1 : (a < -0.5f ? -1 : 0); }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng&, Eigen::Ref<Eigen::VectorXf> obs) {
    x = std::clamp(x + move(action[0]), 0, 3);
    y = std::clamp(y + move(action[1]), 0, 3);
    ++steps;
    TinyStep out;
    out.terminated = x == 3 && y == 3;
    out.reward = out.terminated ? 1.0f : -0.05f;
    out.truncated = !out.terminated && steps >= 20;
    observe(obs);
    return out;
  }
};

/// A tiny env whose Box action is cut into pads by core::ActionDiscretizer, as the run's
/// DiscretizedActionEnv does for a scene.
template <class Env>
struct Discretized {
  Env env;
  core::ActionDiscretization options;
  core::Space observationSpace() const { return env.observationSpace(); }
  core::Space actionSpace() const { return core::discretizedSpace(env.actionSpace(), options); }
  void reset(core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) { env.reset(rng, obs); }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    const core::ActionDiscretizer map(env.actionSpace(), options);
    Eigen::VectorXf box(env.actionSpace().flatSize());
    map.toBox(action, box);
    return env.step(box, rng, obs);
  }
};

BdqConfig smallConfig() {
  BdqConfig config;
  config.learningRate = 1e-3;
  config.bufferSize = 5000;
  config.learningStarts = 200;
  config.batchSize = 32;
  config.gamma = 0.9;
  config.targetUpdateInterval = 100;
  config.explorationFraction = 0.3;
  config.explorationFinalEps = 0.05;
  config.sharedArch = {64};
  return config;
}

TEST(BdqAlgorithm, LearnsATwoBranchBandit) {
  TinyLoop<TwoBranchBandit> loop(TwoBranchBandit{}, 1, 2);
  BdqConfig config = smallConfig();
  BdqAlgorithm algo(config, loop.behaviour(), 5);
  loop.train(algo, 1500, 1500);
  Eigen::MatrixXf actions;
  algo.predict(Eigen::MatrixXf::Ones(1, 1), actions);
  EXPECT_EQ(actions(0, 0), 2.0f);
  EXPECT_EQ(actions(1, 0), 0.0f);
  EXPECT_DOUBLE_EQ(loop.evaluate(algo, 3, 1), 1.5);
}

TEST(BdqAlgorithm, LearnsAGridworldWithABoxActionThroughThePads) {
  using Grid = Discretized<BoxGridEnv>;
  const Grid prototype{BoxGridEnv{}, {.pads = 3, .mode = core::DiscretizeMode::Branches}};
  TinyLoop<Grid> loop(prototype, 2, 3);
  EXPECT_EQ(loop.behaviour().actionSpace.describe(), "MultiDiscrete([3 3])");
  BdqAlgorithm algo(smallConfig(), loop.behaviour(), 7);
  loop.train(algo, 3000, 6000);
  EXPECT_NEAR(loop.evaluate(algo, 2, 1), 0.9, 1e-5);  // three diagonal steps
}

TEST(BdqAlgorithm, PrioritizedReplayLearnsTheBanditToo) {
  TinyLoop<TwoBranchBandit> loop(TwoBranchBandit{}, 1, 2);
  BdqConfig config = smallConfig();
  config.prioritizedReplay = true;
  config.loss = BdqLoss::Huber;
  BdqAlgorithm algo(config, loop.behaviour(), 5);
  loop.train(algo, 1500, 1500);
  EXPECT_DOUBLE_EQ(loop.evaluate(algo, 3, 1), 1.5);
}

/// TwoBranchBandit seen as a 1 × 6 × 6 image (a fixed pattern), for the CNN extractor.
struct ImageBandit : TwoBranchBandit {
  core::Space observationSpace() const {
    return core::Space::box(Eigen::VectorXf::Zero(36), Eigen::VectorXf::Ones(36), {1, 6, 6});
  }
  void reset(core::Rng&, Eigen::Ref<Eigen::VectorXf> obs) { fill(obs); }
  static void fill(Eigen::Ref<Eigen::VectorXf> obs) {
    for (Eigen::Index k = 0; k < obs.size(); ++k) obs[k] = static_cast<float>(k % 7) / 6.0f;
  }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    Eigen::VectorXf ignored(1);
    const TinyStep out = TwoBranchBandit::step(action, rng, ignored);
    fill(obs);
    return out;
  }
};

TEST(BdqAlgorithm, CnnExtractorFeedsTheSharedTrunk) {
  TinyLoop<ImageBandit> loop(ImageBandit{}, 1, 2);
  BdqConfig config = smallConfig();
  config.features.extractor = Extractor::Custom;
  config.features.conv = {4, 3, 1};
  config.features.featuresDim = 16;
  BdqAlgorithm algo(config, loop.behaviour(), 5);
  EXPECT_EQ(algo.network().parts().front()->layers().front()->kind(), "image_features");
  loop.train(algo, 1500, 1500);
  EXPECT_DOUBLE_EQ(loop.evaluate(algo, 3, 1), 1.5);
  // The CNN's weights are part of the exact resume.
  BdqAlgorithm resumed(config, loop.behaviour(), 99);
  offpolicy_testing::loadState(resumed, offpolicy_testing::saveState(algo));
  EXPECT_EQ(offpolicy_testing::saveState(algo), offpolicy_testing::saveState(resumed));
}

TEST(BdqAlgorithm, SameSeedGivesIdenticalRuns) {
  BdqConfig config = smallConfig();
  config.prioritizedReplay = true;
  TinyLoop<TwoBranchBandit> loopA(TwoBranchBandit{}, 3, 4), loopB(TwoBranchBandit{}, 3, 4);
  BdqAlgorithm a(config, loopA.behaviour(), 9), b(config, loopB.behaviour(), 9);
  std::vector<UpdateStats> statsA, statsB;
  std::vector<float> actionsA, actionsB;
  loopA.train(a, 200, 600, &statsA, &actionsA);
  loopB.train(b, 200, 600, &statsB, &actionsB);
  ASSERT_FALSE(statsA.empty());
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(flatten(statsA), flatten(statsB));
}

TEST(BdqAlgorithm, SaveLoadResumesExactly) {
  using Grid = Discretized<BoxGridEnv>;
  const Grid prototype{BoxGridEnv{}, {.pads = 3}};
  for (bool prioritized : {false, true}) {
    BdqConfig config = smallConfig();
    config.prioritizedReplay = prioritized;
    TinyLoop<Grid> loop(prototype, 2, 4);
    BdqAlgorithm original(config, loop.behaviour(), 9);
    loop.train(original, 250, 1000);
    BdqAlgorithm resumed(config, loop.behaviour(), 4321);
    offpolicy_testing::loadState(resumed, offpolicy_testing::saveState(original));
    TinyLoop<Grid> loopCopy = loop;
    std::vector<UpdateStats> statsA, statsB;
    std::vector<float> actionsA, actionsB;
    loop.train(original, 200, 1000, &statsA, &actionsA);
    loopCopy.train(resumed, 200, 1000, &statsB, &actionsB);
    ASSERT_FALSE(statsA.empty());
    EXPECT_EQ(actionsA, actionsB) << "prioritized " << prioritized;
    EXPECT_EQ(flatten(statsA), flatten(statsB)) << "prioritized " << prioritized;
    EXPECT_EQ(offpolicy_testing::saveState(original), offpolicy_testing::saveState(resumed));
    // Another learner's state, or one of another shape, is refused.
    config.branchArch = {16};
    BdqAlgorithm otherShape(config, loop.behaviour(), 9);
    EXPECT_THROW(offpolicy_testing::loadState(otherShape, offpolicy_testing::saveState(original)), core::InputError);
  }
}

TEST(BdqAlgorithm, LiveEditsApply) {
  TinyLoop<TwoBranchBandit> loop(TwoBranchBandit{}, 1, 4);
  BdqAlgorithm algo(smallConfig(), loop.behaviour(), 9);
  core::ParamSet edited = algo.params();
  edited.set("learning_rate", 5e-4);
  edited.set("exploration_initial_eps", 0.3);
  edited.set("exploration_final_eps", 0.3);
  algo.setParams(edited);
  std::vector<UpdateStats> stats;
  loop.train(algo, 300, 1000, &stats);
  ASSERT_FALSE(stats.empty());
  EXPECT_DOUBLE_EQ(algo.explorationRate(), 0.3);
  EXPECT_DOUBLE_EQ(stats.back()[3].second, 5e-4);
}

TEST(BdqAlgorithm, RegistryEntryTakesDiscreteActionsAndRefusesABox) {
  const auto* entry = testAlgorithms().findOrNull("bdq");
  ASSERT_NE(entry, nullptr);
  const core::Space obs = core::Space::box(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4));
  const core::Space box = core::Space::box(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2));
  EXPECT_TRUE(entry->supports(obs, core::Space::multiDiscrete({4, 4, 4})));
  EXPECT_TRUE(entry->supports(obs, core::Space::discrete(6)));
  EXPECT_FALSE(entry->supports(obs, box));
  core::ParamSet params(entry->paramSpecs());
  EXPECT_DOUBLE_EQ(params.number("learning_rate"), 1e-4);
  EXPECT_DOUBLE_EQ(params.number("batch_size"), 64);
  EXPECT_DOUBLE_EQ(params.number("target_update_interval"), 1000);
  EXPECT_DOUBLE_EQ(params.number("buffer_size"), 1e6);
  params.set("buffer_size", 1000LL);
  BehaviourInfo info;
  info.observationSpace = obs;
  info.actionSpace = box;
  EXPECT_THROW(entry->create(params, info, 1), core::InputError);
  info.actionSpace = core::Space::multiDiscrete({3, 3});
  auto algo = entry->create(params, info, 1);
  EXPECT_EQ(algo->updateStatKeys(), (std::vector<std::string>{"train/loss", "train/q_mean", "train/exploration_rate",
                                                              "train/learning_rate", "train/n_updates"}));
}

}  // namespace
}  // namespace dojo::rl
