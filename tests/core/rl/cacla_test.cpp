// CaclaAlgorithm: the TD critic step and the actor step against hand computations on a 1-1-1 tanh
// network, the δ > 0 and reward rules, σ decay, Var-CACLA's repeated updates, live edits, an exact
// save/load resume and learning a 1-D reaching task with the thesis's reward shape (the pendulum
// preset run is in tests/integration/rl/cacla_preset_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/base/binary_io.h"
#include "core/env/env_factory.h"
#include "core/rl/cacla/cacla_algorithm.h"
#include "tests/core/rl/test_algorithms.h"
#include "tests/core/rl/test_envs.h"

namespace dojo::rl {
namespace {

// Behaviour with Box observations of `obs` elements in [-1, 1] and actions in [-low, low].
BehaviourInfo boxBehaviour(int obs, int act, int agents, float actionBound = 5.0f) {
  BehaviourInfo info;
  info.observationSpace = core::Space::box(Eigen::VectorXf::Constant(obs, -1.0f), Eigen::VectorXf::Ones(obs));
  info.actionSpace =
      core::Space::box(Eigen::VectorXf::Constant(act, -actionBound), Eigen::VectorXf::Constant(act, actionBound));
  info.numAgents = agents;
  return info;
}

// One step's batch for `agents` agents with 1-D observations.
struct ManualBatch {
  AgentBatch batch;
  explicit ManualBatch(int obs, int act, int agents) {
    batch.observations.setZero(obs, agents);
    batch.actions.setZero(act, agents);
    batch.rewards.setZero(agents);
    batch.terminated.assign(static_cast<std::size_t>(agents), 0);
    batch.truncated.assign(static_cast<std::size_t>(agents), 0);
    batch.finalObservations.setZero(obs, agents);
    batch.rawRewards.setZero(agents);
  }
};

// The 1-input, 1-hidden, 1-output tanh network with parameters [w1, b1, w2, b2] (the flat layout:
// weights then bias per layer), evaluated and differentiated in double by hand.
struct TinyNet {
  double w1, b1, w2, b2;
  static TinyNet of(const nn::Network& net) {
    const auto& p = net.parameters();
    return {p(0), p(1), p(2), p(3)};
  }
  double hidden(double x) const { return std::tanh(w1 * x + b1); }
  double out(double x) const { return std::tanh(w2 * hidden(x) + b2); }
  // One SGD step of rate lr on a loss whose derivative by the output is g.
  TinyNet sgd(double x, double g, double lr) const {
    const double h = hidden(x), y = out(x);
    const double dz2 = g * (1.0 - y * y);
    const double dz1 = dz2 * w2 * (1.0 - h * h);
    return {w1 - lr * dz1 * x, b1 - lr * dz1, w2 - lr * dz2 * h, b2 - lr * dz2};
  }
};

void setTiny(nn::Network& net, const TinyNet& t) { net.parameters() << t.w1, t.b1, t.w2, t.b2; }

void expectTiny(const nn::Network& net, const TinyNet& t) {
  const auto& p = net.parameters();
  EXPECT_NEAR(p(0), t.w1, 1e-6);
  EXPECT_NEAR(p(1), t.b1, 1e-6);
  EXPECT_NEAR(p(2), t.w2, 1e-6);
  EXPECT_NEAR(p(3), t.b2, 1e-6);
}

CaclaConfig tinyConfig() {
  CaclaConfig config;
  config.hiddenUnits = 1;
  config.rewardRuleEpisodes = 0;
  return config;
}

TEST(CaclaAlgorithm, RegistryEntrySupportsBoxSpacesOnly) {
  const auto* entry = testAlgorithms().findOrNull("cacla");
  ASSERT_NE(entry, nullptr);
  const BehaviourInfo info = boxBehaviour(3, 2, 2);
  EXPECT_TRUE(entry->supports(info.observationSpace, info.actionSpace));
  EXPECT_FALSE(entry->supports(info.observationSpace, core::Space::discrete(3)));
  EXPECT_FALSE(entry->supports(core::Space::discrete(3), info.actionSpace));
  // The registry's defaults are the thesis's.
  core::ParamSet params(entry->paramSpecs());
  auto algo = entry->create(params, info, 1);
  EXPECT_DOUBLE_EQ(std::get<double>(algo->params().value("alpha")), 0.1);
  EXPECT_DOUBLE_EQ(std::get<double>(algo->params().value("beta")), 0.1);
  EXPECT_DOUBLE_EQ(std::get<double>(algo->params().value("gamma")), 0.1);
  EXPECT_DOUBLE_EQ(std::get<double>(algo->params().value("sigma")), 0.25);
  EXPECT_DOUBLE_EQ(std::get<double>(algo->params().value("sigma_decay")), 0.99);
  EXPECT_EQ(std::get<long long>(algo->params().value("hidden_units")), 20);
  EXPECT_EQ(std::get<long long>(algo->params().value("reward_rule_episodes")), 50);
  EXPECT_EQ(std::get<std::string>(algo->params().value("variant")), "cacla");
  for (const auto& spec : entry->paramSpecs()) EXPECT_FALSE(spec.help.empty()) << spec.key;
  EXPECT_EQ(algo->exportPolicy().actionRule, "clip");
  EXPECT_THROW(CaclaAlgorithm(
                   CaclaConfig{},
                   [] {
                     BehaviourInfo b = boxBehaviour(1, 1, 1);
                     b.actionSpace = core::Space::discrete(2);
                     return b;
                   }(),
                   1),
               std::invalid_argument);
}

TEST(CaclaAlgorithm, CriticStepMatchesAHandComputedTdUpdate) {
  for (const bool terminated : {false, true}) {
    CaclaConfig config = tinyConfig();
    config.gamma = 0.5;
    config.alpha = 0.1;
    CaclaAlgorithm algo(config, boxBehaviour(1, 1, 1), 3);
    const TinyNet critic{0.5, 0.1, -0.8, 0.2};
    setTiny(algo.critic(), critic);
    const double s = 0.3, next = -0.6, r = 0.4;

    ManualBatch step(1, 1, 1);
    step.batch.observations(0, 0) = static_cast<float>(s);
    algo.act(step.batch.observations, step.batch.actions);
    // After an ended episode the batch holds the reset observation; V is taken at the final one.
    step.batch.observations(0, 0) = terminated ? 0.9f : static_cast<float>(next);
    step.batch.finalObservations(0, 0) = static_cast<float>(next);
    step.batch.terminated[0] = terminated;
    step.batch.rewards(0) = static_cast<float>(r);
    algo.observe(step.batch, {1, 100});

    // δ = r + γ·V(s′) − V(s), V(s′) = 0 at termination; θ ← θ + α·δ·∇V(s).
    const double nextValue = terminated ? 0.0 : critic.out(next);
    const double delta = r + 0.5 * nextValue - critic.out(s);
    EXPECT_NEAR(algo.lastTdErrors()(0), delta, 1e-6);
    expectTiny(algo.critic(), critic.sgd(s, -delta, 0.1));
  }
}

TEST(CaclaAlgorithm, TruncationBootstrapsFromTheFinalObservation) {
  CaclaConfig config = tinyConfig();
  config.gamma = 0.9;
  CaclaAlgorithm algo(config, boxBehaviour(1, 1, 1), 3);
  const TinyNet critic{0.7, -0.2, 0.9, 0.1};
  setTiny(algo.critic(), critic);
  ManualBatch step(1, 1, 1);
  step.batch.observations(0, 0) = 0.2f;
  algo.act(step.batch.observations, step.batch.actions);
  step.batch.observations(0, 0) = -0.9f;  // reset observation, must be ignored
  step.batch.finalObservations(0, 0) = 0.5f;
  step.batch.truncated[0] = 1;
  step.batch.rewards(0) = 0.1f;
  algo.observe(step.batch, {1, 100});
  EXPECT_NEAR(algo.lastTdErrors()(0), 0.1 + 0.9 * critic.out(0.5) - critic.out(0.2), 1e-6);
}

TEST(CaclaAlgorithm, ActorMovesTowardsTheExploredActionOnlyWhenTdErrorIsPositive) {
  for (const float reward : {5.0f, -5.0f}) {
    CaclaConfig config = tinyConfig();
    config.beta = 0.2;
    CaclaAlgorithm algo(config, boxBehaviour(1, 1, 1), 11);
    const TinyNet actor{0.4, -0.3, 1.1, 0.05};
    setTiny(algo.actor(), actor);
    const double s = -0.5;
    ManualBatch step(1, 1, 1);
    step.batch.observations(0, 0) = static_cast<float>(s);
    algo.act(step.batch.observations, step.batch.actions);
    const double a = step.batch.actions(0, 0);
    ASSERT_NE(a, actor.out(s));
    step.batch.rewards(0) = reward;  // |r| > 1 + γ fixes the sign of δ
    algo.observe(step.batch, {1, 100});
    if (reward > 0) {
      ASSERT_GT(algo.lastTdErrors()(0), 0.0f);
      EXPECT_EQ(algo.lastActorUpdates()[0], 1);
      // ψ ← ψ − β·(Ac(s) − a)·∇Ac(s): the output moves towards a.
      const TinyNet expected = actor.sgd(s, actor.out(s) - a, 0.2);
      expectTiny(algo.actor(), expected);
      EXPECT_LT(std::abs(expected.out(s) - a), std::abs(actor.out(s) - a));
    } else {
      ASSERT_LT(algo.lastTdErrors()(0), 0.0f);
      EXPECT_EQ(algo.lastActorUpdates()[0], 0);
      expectTiny(algo.actor(), actor);
    }
  }
}

TEST(CaclaAlgorithm, RewardRuleDecidesDuringTheFirstEpisodesThenTdError) {
  CaclaConfig config = tinyConfig();
  config.rewardRuleEpisodes = 2;
  CaclaAlgorithm algo(config, boxBehaviour(1, 1, 1), 5);
  ManualBatch step(1, 1, 1);
  // Rewards far below −(1 + γ) make δ < 0, far above 1 + γ make δ > 0, whatever V is.
  struct Case {
    float reward;
    bool ends;
    int expectedUpdates;
  };
  const std::vector<Case> cases = {
      {-9.0f, false, 0},  // first step of episode 0: no previous reward
      {-8.0f, false, 1},  // reward rose, δ < 0: the rule updates
      {9.0f, false, 1},   // rose, δ > 0
      {8.0f, true, 0},    // fell, δ > 0: the rule refuses; episode 0 ends
      {7.0f, false, 0},   // episode 1's first step
      {-3.0f, true, 0},   // fell; episode 1 ends, the rule is over
      {-9.0f, false, 0},  // δ < 0
      {-8.0f, false, 0},  // rose but δ < 0
      {9.0f, false, 1},   // δ > 0
      {8.0f, false, 1},   // fell but δ > 0
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    EXPECT_EQ(algo.rewardRuleActive(), k < 6) << "step " << k;
    step.batch.observations(0, 0) = 0.1f * static_cast<float>(k % 5);
    algo.act(step.batch.observations, step.batch.actions);
    step.batch.rewards(0) = cases[k].reward;
    step.batch.terminated[0] = cases[k].ends;
    step.batch.finalObservations = step.batch.observations;
    const Eigen::VectorXf before = algo.actor().parameters();
    algo.observe(step.batch, {static_cast<long long>(k + 1), 100});
    EXPECT_EQ(algo.lastActorUpdates()[0], cases[k].expectedUpdates) << "step " << k;
    EXPECT_EQ(algo.actor().parameters() != before, cases[k].expectedUpdates > 0) << "step " << k;
    const auto schedule = algo.scheduleValues();
    ASSERT_EQ(schedule.size(), 2u);
    EXPECT_EQ(schedule[1].first, "train/reward_rule");
    EXPECT_EQ(schedule[1].second, algo.rewardRuleActive() ? 1.0 : 0.0);
  }
  EXPECT_EQ(algo.episodes(), 2);
}

TEST(CaclaAlgorithm, EachAgentKeepsItsOwnPreviousReward) {
  CaclaConfig config = tinyConfig();
  config.rewardRuleEpisodes = 100;
  CaclaAlgorithm algo(config, boxBehaviour(1, 1, 2), 5);
  ManualBatch step(1, 1, 2);
  const float rewards[3][2] = {{0.0f, 0.5f}, {0.2f, 0.4f}, {0.1f, 0.6f}};
  const int expected[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  for (int k = 0; k < 3; ++k) {
    algo.act(step.batch.observations, step.batch.actions);
    step.batch.rewards << rewards[k][0], rewards[k][1];
    algo.observe(step.batch, {2 * (k + 1), 100});
    EXPECT_EQ(algo.lastActorUpdates()[0], expected[k][0]) << k;
    EXPECT_EQ(algo.lastActorUpdates()[1], expected[k][1]) << k;
  }
}

TEST(CaclaAlgorithm, SigmaDecaysPerFinishedEpisodeDownToItsFloor) {
  CaclaConfig config = tinyConfig();
  config.sigma = 0.5;
  config.sigmaDecay = 0.9;
  config.sigmaMin = 0.2;
  CaclaAlgorithm algo(config, boxBehaviour(1, 1, 2), 5);
  ManualBatch step(1, 1, 2);
  double expected = 0.5;
  for (int k = 0; k < 12; ++k) {
    algo.act(step.batch.observations, step.batch.actions);
    // Agent 0 ends an episode every step, agent 1 every third step.
    step.batch.terminated[0] = 1;
    step.batch.truncated[1] = k % 3 == 2;
    algo.observe(step.batch, {2 * (k + 1), 100});
    for (int e = 0; e < (k % 3 == 2 ? 2 : 1); ++e) expected = std::max(expected * 0.9, 0.2);
    EXPECT_NEAR(algo.sigma(), expected, 1e-12) << k;
  }
  EXPECT_EQ(algo.episodes(), 16);
  EXPECT_DOUBLE_EQ(algo.sigma(), 0.2);
  EXPECT_EQ(algo.scheduleValues()[0].first, "train/sigma");
  EXPECT_DOUBLE_EQ(algo.scheduleValues()[0].second, 0.2);

  // A live σ edit restarts the decay; an edit of another key keeps the current σ.
  core::ParamSet params = algo.params();
  params.set("sigma", 0.4);
  algo.setParams(params);
  EXPECT_DOUBLE_EQ(algo.sigma(), 0.4);
  params.set("beta", 0.05);
  algo.setParams(params);
  EXPECT_DOUBLE_EQ(algo.sigma(), 0.4);
  EXPECT_DOUBLE_EQ(algo.config().beta, 0.05);
  // Restart keys are ignored while training.
  params.set("hidden_units", 7LL);
  algo.setParams(params);
  EXPECT_EQ(algo.config().hiddenUnits, 1);
}

TEST(CaclaAlgorithm, ExplorationNoiseHasStandardDeviationSigmaAndActionsStayInTheBox) {
  CaclaConfig config = tinyConfig();
  config.sigma = 0.3;
  CaclaAlgorithm algo(config, boxBehaviour(1, 3, 4, 0.5f), 8);
  algo.actor().parameters().setZero();  // Ac(s) = 0
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(1, 4), actions;
  double sum = 0.0, sumSq = 0.0;
  long long n = 0, clipped = 0;
  for (int k = 0; k < 2000; ++k) {
    algo.act(obs, actions);
    for (Eigen::Index j = 0; j < actions.size(); ++j) {
      const double a = actions.data()[j];
      ASSERT_LE(std::abs(a), 0.5);
      clipped += std::abs(a) == 0.5;
      if (std::abs(a) < 0.5) {
        sum += a;
        sumSq += a * a;
        ++n;
      }
    }
  }
  EXPECT_GT(clipped, 0);
  // Among unclipped samples of N(0, 0.3²) truncated at ±0.5: mean 0, std ≈ 0.2385.
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sumSq / n), 0.2385, 0.01);
  // predict() is the noiseless actor output.
  Eigen::MatrixXf mode;
  algo.predict(obs, mode);
  EXPECT_TRUE(mode.isZero());
}

TEST(CaclaAlgorithm, VarCaclaRepeatsActorUpdatesByTdErrorOverItsDeviation) {
  CaclaConfig config = tinyConfig();
  config.variant = CaclaVariant::VarCacla;
  config.varBeta = 0.5;
  config.beta = 0.05;
  CaclaAlgorithm algo(config, boxBehaviour(1, 1, 1), 13);
  const TinyNet actor{0.4, -0.3, 1.1, 0.05};
  setTiny(algo.actor(), actor);
  const double s = 0.25;
  ManualBatch step(1, 1, 1);
  step.batch.observations(0, 0) = static_cast<float>(s);
  algo.act(step.batch.observations, step.batch.actions);
  const double a = step.batch.actions(0, 0);
  step.batch.rewards(0) = 10.0f;
  algo.observe(step.batch, {1, 100});
  // var ← ½·1 + ½·δ²; updates = ⌈δ / √var⌉ = 2 for δ ≈ 10.
  const double delta = algo.lastTdErrors()(0);
  const double var = 0.5 + 0.5 * delta * delta;
  EXPECT_NEAR(algo.tdVariance(), var, 1e-4);
  const int expectedUpdates = static_cast<int>(std::ceil(delta / std::sqrt(var)));
  ASSERT_EQ(expectedUpdates, 2);
  EXPECT_EQ(algo.lastActorUpdates()[0], expectedUpdates);
  TinyNet expected = actor;
  for (int k = 0; k < expectedUpdates; ++k) expected = expected.sgd(s, expected.out(s) - a, 0.05);
  expectTiny(algo.actor(), expected);

  // A negative TD error updates nothing; the variance still takes it in.
  const Eigen::VectorXf before = algo.actor().parameters();
  algo.act(step.batch.observations, step.batch.actions);
  step.batch.rewards(0) = -10.0f;
  algo.observe(step.batch, {2, 100});
  EXPECT_EQ(algo.lastActorUpdates()[0], 0);
  EXPECT_EQ(algo.actor().parameters(), before);
  EXPECT_NEAR(algo.tdVariance(), 0.5 * var + 0.5 * algo.lastTdErrors()(0) * algo.lastTdErrors()(0), 1e-3);

  // With a tiny variance rate the count is large and capped by max_actor_updates.
  config.varBeta = 1e-6;
  config.maxActorUpdates = 3;
  CaclaAlgorithm capped(config, boxBehaviour(1, 1, 1), 13);
  capped.act(step.batch.observations, step.batch.actions);
  step.batch.rewards(0) = 50.0f;
  capped.observe(step.batch, {1, 100});
  EXPECT_EQ(capped.lastActorUpdates()[0], 3);
  // Plain CACLA makes one update for the same transition.
  config.variant = CaclaVariant::Cacla;
  CaclaAlgorithm plain(config, boxBehaviour(1, 1, 1), 13);
  plain.act(step.batch.observations, step.batch.actions);
  plain.observe(step.batch, {1, 100});
  EXPECT_EQ(plain.lastActorUpdates()[0], 1);
}

// 1-D reaching: the point x moves by 0.1·a per step towards a target; obs = (x, target); reward
// f(d)²·sgn(f(d)), f(d) = 1 − 2d/d_max with d_max = 2 (the thesis's shape); the episode terminates
// within 0.05 of the target and is truncated after 30 steps.
class PointReachEnv final : public core::Env {
 public:
  static constexpr float kTolerance = 0.05f;
  PointReachEnv() {
    m_observationSpace = core::Space::box(Eigen::VectorXf::Constant(2, -1.0f), Eigen::VectorXf::Ones(2));
    m_actionSpace = core::Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Ones(1));
    m_terms = {{.key = "reach", .label = "Reach", .help = "Shaped closeness to the target.", .defaultWeight = 1.0}};
    m_rewardWeights = Eigen::VectorXd::Ones(1);
  }
  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_terms; }
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override {
    if (seed) m_rng.reseed(*seed);
    m_x = static_cast<float>(m_rng.uniform(-0.8, 0.8));
    m_target = static_cast<float>(m_rng.uniform(-0.8, 0.8));
    m_steps = 0;
    observation.resize(2);
    observation << m_x, m_target;
  }
  void step(const Eigen::VectorXf& action, core::StepResult& out) override {
    m_x = std::clamp(m_x + 0.1f * std::clamp(action(0), -1.0f, 1.0f), -1.0f, 1.0f);
    ++m_steps;
    const double f = 1.0 - 2.0 * distance() / 2.0;
    out.rewardTerms.resize(1);
    out.rewardTerms(0) = f * f * (f > 0 ? 1.0 : -1.0);
    out.reward = weightedReward(out.rewardTerms);
    out.terminated = distance() < kTolerance;
    out.truncated = !out.terminated && m_steps >= 30;
    out.observation.resize(2);
    out.observation << m_x, m_target;
  }
  std::string snapshot() const override {
    core::BinaryWriter out;
    out.write<float>(m_x);
    out.write<float>(m_target);
    out.write<int>(m_steps);
    core::writeRngState(out, m_rng);
    return out.bytes();
  }
  void restore(const std::string& snapshot) override {
    core::BinaryReader in(snapshot, "point reach env");
    m_x = in.read<float>();
    m_target = in.read<float>();
    m_steps = in.read<int>();
    core::readRngState(in, m_rng);
  }
  float distance() const { return std::abs(m_x - m_target); }

 private:
  core::Space m_observationSpace, m_actionSpace;
  std::vector<core::RewardTermSpec> m_terms;
  core::Rng m_rng;
  float m_x = 0.0f, m_target = 0.0f;
  int m_steps = 0;
};

// Mean final distance of `episodes` greedy episodes (predict) on a fresh env.
double meanFinalDistance(Algorithm& algo, std::uint64_t seed, int episodes) {
  PointReachEnv env;
  Eigen::VectorXf observation;
  core::StepResult result;
  Eigen::MatrixXf obs(2, 1), action;
  double sum = 0.0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(e == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt, observation);
    do {
      obs.col(0) = observation;
      algo.predict(obs, action);
      env.step(action.col(0), result);
      observation = result.observation;
    } while (!result.terminated && !result.truncated);
    sum += env.distance();
  }
  return sum / episodes;
}

TEST(CaclaAlgorithm, LearnsToReachATargetInOneDimension) {
  // The thesis's defaults (α = β = γ = 0.1, 20 hidden units, σ = 0.25 · 0.99 per episode, reward rule
  // for 50 episodes), with σ kept above 0.05 so the late episodes still explore a little.
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    CaclaConfig config;
    config.sigmaMin = 0.05;
    auto env = testing::makeVecEnv<PointReachEnv>(1, seed);
    CaclaAlgorithm algo(config, env->behaviour(0), seed);
    const double before = meanFinalDistance(algo, 100 + seed, 50);
    long long done = 0;
    const auto result = testing::runTraining(*env, algo, 40000, 40000, done);
    const double after = meanFinalDistance(algo, 100 + seed, 50);
    EXPECT_GT(result.updates, 0);
    EXPECT_LT(after, 0.1) << "seed " << seed << " (untrained: " << before << ")";
    EXPECT_LT(after, 0.5 * before) << "seed " << seed;
  }
}

TEST(CaclaAlgorithm, VarCaclaAlsoLearnsToReach) {
  for (const std::uint64_t seed : {4u, 5u}) {
    CaclaConfig config;
    config.variant = CaclaVariant::VarCacla;
    config.sigmaMin = 0.05;
    auto env = testing::makeVecEnv<PointReachEnv>(2, seed);
    CaclaAlgorithm algo(config, env->behaviour(0), seed);
    long long done = 0;
    testing::runTraining(*env, algo, 20000, 40000, done);
    EXPECT_LT(meanFinalDistance(algo, 100 + seed, 50), 0.1) << "seed " << seed;
  }
}

TEST(CaclaAlgorithm, StatisticsArriveEveryLogIntervalSteps) {
  CaclaConfig config;
  config.logInterval = 7;
  auto env = testing::makeVecEnv<PointReachEnv>(3, 9);
  CaclaAlgorithm algo(config, env->behaviour(0), 9);
  long long done = 0;
  const auto result = testing::runTraining(*env, algo, 70, 1000, done);
  EXPECT_EQ(result.updates, 10);
  const auto keys = algo.updateStatKeys();
  ASSERT_EQ(result.lastUpdate.size(), keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    EXPECT_EQ(result.lastUpdate[k].first, keys[k]);
    EXPECT_TRUE(std::isfinite(result.lastUpdate[k].second)) << keys[k];
  }
  EXPECT_DOUBLE_EQ(result.lastUpdate.back().second, 70.0);  // n_updates: steps learned from
  EXPECT_FALSE(algo.wantsUpdate());
}

TEST(CaclaAlgorithm, SaveLoadResumesWithIdenticalActions) {
  CaclaConfig config;
  config.variant = CaclaVariant::VarCacla;
  config.logInterval = 13;
  auto run = [&](CaclaAlgorithm& algo, core::AgentBatchEnv& env, int steps, std::vector<float>& actions,
                 std::vector<double>& stats) {
    core::AgentBatch& batch = env.batch(0);
    for (int s = 0; s < steps; ++s) {
      algo.act(batch.observations, batch.actions);
      actions.insert(actions.end(), batch.actions.data(), batch.actions.data() + batch.actions.size());
      env.step();
      algo.observe(batch, {s, 10000});
      if (algo.wantsUpdate())
        for (const auto& [key, value] : algo.update({s, 10000})) stats.push_back(value);
    }
  };
  auto envA = testing::makeVecEnv<PointReachEnv>(2, 21);
  CaclaAlgorithm a(config, envA->behaviour(0), 21);
  std::vector<float> warmActions, actionsA, actionsB;
  std::vector<double> warmStats, statsA, statsB;
  run(a, *envA, 120, warmActions, warmStats);
  core::BinaryWriter learnerState, envState;
  a.save(learnerState);
  envA->save(envState);
  run(a, *envA, 200, actionsA, statsA);

  // Another seed, the same configuration: the loaded state continues exactly.
  auto envB = testing::makeVecEnv<PointReachEnv>(2, 99);
  core::BinaryReader envIn(envState.bytes(), "env");
  envB->load(envIn);
  CaclaAlgorithm b(config, envB->behaviour(0), 77);
  core::BinaryReader in(learnerState.bytes(), "cacla");
  b.load(in);
  run(b, *envB, 200, actionsB, statsB);
  EXPECT_EQ(actionsA, actionsB);
  EXPECT_EQ(statsA, statsB);
  EXPECT_EQ(a.actor().parameters(), b.actor().parameters());
  EXPECT_EQ(a.critic().parameters(), b.critic().parameters());
  EXPECT_EQ(a.sigma(), b.sigma());
  EXPECT_EQ(a.episodes(), b.episodes());
  EXPECT_EQ(a.tdVariance(), b.tdVariance());

  // A checkpoint of another shape or a truncated one is refused.
  CaclaAlgorithm other(config, boxBehaviour(3, 1, 2), 1);
  core::BinaryReader wrongShape(learnerState.bytes(), "cacla");
  EXPECT_THROW(other.load(wrongShape), core::InputError);
  core::BinaryReader truncated(learnerState.bytes().substr(0, learnerState.bytes().size() / 2), "cacla");
  CaclaAlgorithm fresh(config, envB->behaviour(0), 5);
  const Eigen::VectorXf freshActor = fresh.actor().parameters();
  EXPECT_THROW(fresh.load(truncated), core::InputError);
  EXPECT_EQ(fresh.actor().parameters(), freshActor);
}

TEST(CaclaAlgorithm, SameSeedGivesIdenticalTraining) {
  auto train = [](std::uint64_t seed) {
    auto env = testing::makeVecEnv<PointReachEnv>(2, 5);
    CaclaAlgorithm algo(CaclaConfig{}, env->behaviour(0), seed);
    long long done = 0;
    testing::runTraining(*env, algo, 500, 1000, done);
    return Eigen::VectorXf(algo.actor().parameters());
  };
  EXPECT_EQ(train(3), train(3));
  EXPECT_NE(train(3), train(4));
}

}  // namespace
}  // namespace dojo::rl
