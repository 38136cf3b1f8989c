// PPO end to end on tiny envs with known optimal policies; registry entry, parameters,
// determinism, exact resume and the predict contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rl/ppo/ppo_algorithm.h"
#include "tests/core/rl/test_algorithms.h"
#include "tests/core/rl/test_envs.h"

namespace dojo::rl {
namespace {

using testing::IdentityBoxEnv;
using testing::IdentityEnv;
using testing::MultiIdentityEnv;

PpoConfig smallConfig() {
  PpoConfig config;
  config.nSteps = 32;
  config.batchSize = 64;
  config.nEpochs = 4;
  config.learningRate = 3e-3;
  config.gamma = 0.9;
  config.netArchPi = {32};
  config.netArchVf = {32};
  return config;
}

// Trains on `envs` agents of EnvType for `steps` env steps; returns the mean evaluation return.
template <class EnvType>
double trainAndEvaluate(const PpoConfig& config, int envs, long long steps, std::uint64_t seed) {
  auto train = testing::makeVecEnv<EnvType>(envs, seed);
  PpoAlgorithm ppo(config, train->behaviour(0), seed);
  long long done = 0;
  testing::runTraining(*train, ppo, steps / envs, steps, done);
  auto eval = testing::makeVecEnv<EnvType>(1, seed + 1000);
  return testing::evaluate(*eval, ppo, 20);
}

TEST(PpoAlgorithm, IsRegisteredWithSb3KeyNames) {
  const AlgorithmEntry& entry = testAlgorithms().find("ppo", {}, "algorithm");
  const ParamSet params(entry.paramSpecs());
  for (const char* key : {"learning_rate", "n_steps", "batch_size", "n_epochs", "gamma", "gae_lambda", "clip_range",
                          "clip_range_vf", "normalize_advantage", "ent_coef", "vf_coef", "max_grad_norm", "target_kl",
                          "lr_schedule", "net_arch_pi", "net_arch_vf", "activation_fn", "ortho_init", "log_std_init"})
    EXPECT_TRUE(params.has(key)) << key;
  EXPECT_EQ(params.spec("learning_rate")->when, core::ApplyWhen::Live);
  EXPECT_EQ(params.spec("ent_coef")->when, core::ApplyWhen::Live);
  EXPECT_EQ(params.spec("n_steps")->when, core::ApplyWhen::Restart);
  EXPECT_EQ(params.spec("gamma")->when, core::ApplyWhen::Restart);
  for (const auto& spec : params.specs()) EXPECT_FALSE(spec.help.empty()) << spec.key;
  EXPECT_DOUBLE_EQ(params.number("learning_rate"), 3e-4);
  EXPECT_EQ(std::get<long long>(params.value("n_steps")), 2048);

  const auto box = core::Space::box(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2));
  EXPECT_TRUE(entry.supports(box, core::Space::discrete(3)));
  EXPECT_TRUE(entry.supports(box, box));
  EXPECT_TRUE(entry.supports(box, core::Space::multiDiscrete({2, 2})));
  EXPECT_FALSE(entry.supports(core::Space::discrete(3), box));

  // create() builds a working learner from a ParamSet.
  ParamSet edited = params;
  edited.set("n_steps", 8LL);
  IdentityEnv env;
  auto learner = entry.create(edited, testing::behaviourOf(env, 2), 5);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(4, 2), actions;
  learner->act(obs, actions);
  EXPECT_EQ(actions.rows(), 1);
  EXPECT_EQ(actions.cols(), 2);
}

TEST(PpoAlgorithm, LearnsDiscreteIdentity) {
  // Optimal return is 20 (one point per step); a uniform policy gets 5.
  EXPECT_GE(trainAndEvaluate<IdentityEnv>(smallConfig(), 4, 6000, 1), 19.5);
}

TEST(PpoAlgorithm, LearnsMultiDiscreteIdentity) {
  EXPECT_GE(trainAndEvaluate<MultiIdentityEnv>(smallConfig(), 4, 8000, 2), 18.0);
}

TEST(PpoAlgorithm, LearnsContinuousIdentity) {
  // Return is −Σ(a − o)² over 20 steps; predicting 0 gets about −6.7.
  PpoConfig config = smallConfig();
  config.gamma = 0.0;
  EXPECT_GE(trainAndEvaluate<IdentityBoxEnv>(config, 4, 10000, 3), -0.1);
}

TEST(PpoAlgorithm, ReportsItsStatKeys) {
  PpoConfig config = smallConfig();
  config.nSteps = 8;
  config.clipRangeVf = 0.5;
  auto env = testing::makeVecEnv<IdentityBoxEnv>(2, 4);
  PpoAlgorithm ppo(config, env->behaviour(0), 4);
  long long done = 0;
  const auto result = testing::runTraining(*env, ppo, 8, 100, done);
  ASSERT_EQ(result.updates, 1);
  const auto keys = ppo.updateStatKeys();
  ASSERT_EQ(result.lastUpdate.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(result.lastUpdate[i].first, keys[i]);
  EXPECT_NE(std::find(keys.begin(), keys.end(), "train/std"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "train/clip_range_vf"), keys.end());
  // n_updates counts epochs, as SB3 does.
  const auto nUpdates = std::find_if(result.lastUpdate.begin(), result.lastUpdate.end(),
                                     [](const auto& s) { return s.first == "train/n_updates"; });
  EXPECT_EQ(nUpdates->second, 4.0);
}

TEST(PpoAlgorithm, SchedulesFollowProgress) {
  PpoConfig config = smallConfig();
  config.nSteps = 4;
  config.lrSchedule = ScheduleKind::Linear;
  config.clipRangeSchedule = ScheduleKind::Linear;
  auto env = testing::makeVecEnv<IdentityEnv>(2, 5);
  PpoAlgorithm ppo(config, env->behaviour(0), 5);
  long long done = 0;
  const auto result = testing::runTraining(*env, ppo, 4, 32, done);  // 8 of 32 steps done
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : result.lastUpdate)
      if (k == key) return v;
    return -1.0;
  };
  EXPECT_NEAR(value("train/learning_rate"), 3e-3 * 0.75, 1e-12);
  EXPECT_NEAR(value("train/clip_range"), 0.2 * 0.75, 1e-7);
}

// ML-Agents' schedules: linear decay to the floors 1e-10, 0.1 and 1e-5, β included.
TEST(PpoAlgorithm, SchedulesDecayToTheirFloors) {
  PpoConfig config = smallConfig();
  config.nSteps = 4;
  config.lrSchedule = ScheduleKind::Linear;
  config.lrFloor = 1e-10;
  config.clipRangeSchedule = ScheduleKind::Linear;
  config.clipRangeFloor = 0.1;
  config.entCoef = 0.005;
  config.entCoefSchedule = ScheduleKind::Linear;
  config.entCoefFloor = 1e-5;
  auto env = testing::makeVecEnv<IdentityEnv>(2, 5);
  PpoAlgorithm ppo(config, env->behaviour(0), 5);
  const auto keys = ppo.updateStatKeys();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "train/ent_coef"), keys.end());
  long long done = 0;
  const auto result = testing::runTraining(*env, ppo, 4, 32, done);  // 8 of 32 steps done: 0.75 remaining
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : result.lastUpdate)
      if (k == key) return v;
    return -1.0;
  };
  EXPECT_NEAR(value("train/learning_rate"), 1e-10 + (3e-3 - 1e-10) * 0.75, 1e-12);
  EXPECT_NEAR(value("train/clip_range"), 0.1 + 0.1 * 0.75, 1e-7);
  EXPECT_NEAR(value("train/ent_coef"), 1e-5 + (0.005 - 1e-5) * 0.75, 1e-9);
  // scheduleValues() reports the same entropy coefficient.
  for (const auto& [key, v] : ppo.scheduleValues())
    if (key == "train/ent_coef") {
      EXPECT_NEAR(v, 1e-5 + (0.005 - 1e-5) * 0.75, 1e-9);
    }
  // A constant entropy coefficient keeps train.csv's header as before.
  PpoAlgorithm constant(smallConfig(), env->behaviour(0), 5);
  const auto constantKeys = constant.updateStatKeys();
  EXPECT_EQ(std::find(constantKeys.begin(), constantKeys.end(), "train/ent_coef"), constantKeys.end());
}

// mlagents_init: Kaiming-normal N(0, 1/fan_in) hidden weights, 0.2 × that on the Gaussian head,
// a Xavier-uniform value head and zero biases; swish layers between.
TEST(PpoAlgorithm, MlAgentsInitDrawsKaimingNormalWeights) {
  PpoConfig config;
  config.netArchPi = {256, 256};
  config.netArchVf = {256, 256};
  config.activationFn = nn::Activation::Swish;
  config.mlagentsInit = true;
  const auto observations = core::Space::box(Eigen::VectorXf::Constant(64, -1.0f), Eigen::VectorXf::Ones(64));
  const auto actions = core::Space::box(Eigen::VectorXf::Constant(20, -1.0f), Eigen::VectorXf::Ones(20));
  BehaviourInfo behaviour;
  behaviour.observationSpace = observations;
  behaviour.actionSpace = actions;
  behaviour.numAgents = 1;
  PpoAlgorithm ppo(config, behaviour, 3);

  // Mean and standard deviation of each Linear layer's weights, in order.
  const auto stats = [](const nn::Network& network) {
    std::vector<std::pair<double, double>> out;
    std::vector<int> fanIns;
    const float* p = network.parameters().data();
    for (const auto& layer : network.layers()) {
      if (layer->kind() == "linear") {
        const int n = layer->inputSize() * layer->outputSize();
        double sum = 0.0, squares = 0.0;
        for (int i = 0; i < n; ++i) sum += p[i];
        const double mean = sum / n;
        for (int i = 0; i < n; ++i) squares += (p[i] - mean) * (p[i] - mean);
        out.emplace_back(mean, std::sqrt(squares / (n - 1)));
        for (int i = n; i < layer->parameterCount(); ++i) EXPECT_EQ(p[i], 0.0f) << "bias";
      } else {
        EXPECT_EQ(layer->kind(), "swish");
      }
      p += layer->parameterCount();
    }
    return out;
  };
  const auto actor = stats(ppo.policy().actor());
  ASSERT_EQ(actor.size(), 3u);
  EXPECT_NEAR(actor[0].second, 1.0 / std::sqrt(64.0), 0.02 / std::sqrt(64.0) * 5);
  EXPECT_NEAR(actor[1].second, 1.0 / std::sqrt(256.0), 0.05 / std::sqrt(256.0));
  EXPECT_NEAR(actor[2].second, 0.2 / std::sqrt(256.0), 0.2 * 0.1 / std::sqrt(256.0));
  for (const auto& [mean, sigma] : actor) EXPECT_LT(std::abs(mean), sigma * 0.1);
  const auto critic = stats(ppo.policy().critic());
  ASSERT_EQ(critic.size(), 3u);
  EXPECT_NEAR(critic[1].second, 1.0 / std::sqrt(256.0), 0.05 / std::sqrt(256.0));
  // Xavier-uniform head: U(±√(6 / 257)), standard deviation bound / √3.
  EXPECT_NEAR(critic[2].second, std::sqrt(6.0 / 257.0) / std::sqrt(3.0), 0.25 * std::sqrt(6.0 / 257.0));
  EXPECT_DOUBLE_EQ(ppo.policy().logStd()(0), 0.0);
}

TEST(PpoAlgorithm, LearnsDiscreteIdentityWithMlAgentsNetworks) {
  PpoConfig config = smallConfig();
  config.activationFn = nn::Activation::Swish;
  config.mlagentsInit = true;
  EXPECT_GE(trainAndEvaluate<IdentityEnv>(config, 4, 6000, 1), 19.5);
}

TEST(PpoAlgorithm, SameSeedGivesIdenticalRuns) {
  const auto run = [](std::uint64_t seed) {
    auto env = testing::makeVecEnv<IdentityBoxEnv>(3, 9);
    PpoConfig config = smallConfig();
    config.nSteps = 16;
    config.batchSize = 20;  // a remainder minibatch too
    PpoAlgorithm ppo(config, env->behaviour(0), seed);
    long long done = 0;
    testing::runTraining(*env, ppo, 50, 150, done);
    Eigen::VectorXf all(ppo.policy().actor().parameters().size() + ppo.policy().critic().parameters().size() + 1);
    all << ppo.policy().actor().parameters(), ppo.policy().critic().parameters(), ppo.policy().logStd();
    return all;
  };
  const Eigen::VectorXf a = run(21), b = run(21), c = run(22);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PpoAlgorithm, SaveLoadContinuesIdenticallyMidRollout) {
  PpoConfig config = smallConfig();
  config.nSteps = 16;
  auto envA = testing::makeVecEnv<IdentityEnv>(2, 3);
  PpoAlgorithm a(config, envA->behaviour(0), 3);
  long long doneA = 0;
  testing::runTraining(*envA, a, 16 * 2 + 5, 400, doneA);  // two updates, then mid-rollout

  core::BinaryWriter learnerState, envState;
  a.save(learnerState);
  envA->save(envState);
  auto envB = testing::makeVecEnv<IdentityEnv>(2, 99);
  PpoAlgorithm b(config, envB->behaviour(0), 77);  // other seed: everything must come from the state
  core::BinaryReader learnerIn(learnerState.bytes(), "learner");
  core::BinaryReader envIn(envState.bytes(), "env");
  b.load(learnerIn);
  envB->load(envIn);
  EXPECT_TRUE(learnerIn.atEnd());
  long long doneB = doneA;

  const auto resultA = testing::runTraining(*envA, a, 40, 400, doneA);
  const auto resultB = testing::runTraining(*envB, b, 40, 400, doneB);
  EXPECT_EQ(resultA.updates, 2);
  EXPECT_EQ(resultA.lastUpdate, resultB.lastUpdate);
  EXPECT_EQ(a.policy().actor().parameters(), b.policy().actor().parameters());
  EXPECT_EQ(a.policy().critic().parameters(), b.policy().critic().parameters());
  // The same state written again is byte-identical.
  core::BinaryWriter againA, againB;
  a.save(againA);
  b.save(againB);
  EXPECT_EQ(againA.bytes(), againB.bytes());
}

TEST(PpoAlgorithm, LoadRefusesMalformedState) {
  IdentityEnv env;
  PpoAlgorithm ppo(smallConfig(), testing::behaviourOf(env, 2), 1);
  core::BinaryWriter out;
  ppo.save(out);
  const std::string bytes = out.bytes();
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, bytes.size() / 3, bytes.size() - 1}) {
    core::BinaryReader in(bytes.substr(0, cut), "ckpt");
    EXPECT_THROW(ppo.load(in), core::InputError) << cut;
  }
  // Another architecture is refused too.
  PpoConfig wider = smallConfig();
  wider.netArchPi = {48};
  PpoAlgorithm other(wider, testing::behaviourOf(env, 2), 1);
  core::BinaryReader in(bytes, "ckpt");
  EXPECT_THROW(other.load(in), core::InputError);
}

TEST(PpoAlgorithm, PredictIsDeterministicAndLeavesTheRandomStreamAlone) {
  IdentityEnv env;
  PpoAlgorithm a(smallConfig(), testing::behaviourOf(env, 4), 8), b(smallConfig(), testing::behaviourOf(env, 4), 8);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Identity(4, 4), actionsA, actionsB, mode1, mode2;
  a.predict(obs, mode1);
  a.predict(obs.leftCols(1), mode2);  // another batch size
  a.predict(obs, mode2);
  EXPECT_EQ(mode1, mode2);
  a.act(obs, actionsA);
  b.act(obs, actionsB);
  EXPECT_EQ(actionsA, actionsB);
}

TEST(PpoAlgorithm, LiveEditsApplyAndRestartKeysDoNot) {
  IdentityEnv env;
  PpoAlgorithm ppo(smallConfig(), testing::behaviourOf(env, 1), 1);
  ParamSet edited = ppo.params();
  edited.set("learning_rate", 1e-4);
  edited.set("ent_coef", 0.02);
  edited.set("n_epochs", 2LL);
  edited.set("n_steps", 999LL);  // Restart: ignored
  ppo.setParams(edited);
  EXPECT_DOUBLE_EQ(ppo.config().learningRate, 1e-4);
  EXPECT_DOUBLE_EQ(ppo.config().entCoef, 0.02);
  EXPECT_EQ(ppo.config().nEpochs, 2);
  EXPECT_EQ(ppo.config().nSteps, 32);
  EXPECT_EQ(std::get<long long>(ppo.params().value("n_steps")), 32);
  EXPECT_DOUBLE_EQ(ppo.params().number("learning_rate"), 1e-4);
  const auto schedule = ppo.scheduleValues();
  EXPECT_EQ(schedule.front().first, "train/learning_rate");
  EXPECT_DOUBLE_EQ(schedule.front().second, 1e-4);
}

TEST(PpoAlgorithm, TargetKlStopsEarly) {
  PpoConfig config = smallConfig();
  config.nSteps = 64;
  config.batchSize = 16;
  config.nEpochs = 50;
  config.learningRate = 0.05;
  config.targetKl = 1e-4;
  auto env = testing::makeVecEnv<IdentityEnv>(2, 6);
  PpoAlgorithm ppo(config, env->behaviour(0), 6);
  long long done = 0;
  const auto result = testing::runTraining(*env, ppo, 64, 128, done);
  ASSERT_EQ(result.updates, 1);
  for (const auto& [key, value] : result.lastUpdate) {
    if (key == "train/n_updates") {
      EXPECT_LT(value, 50.0);
    }
  }
}

}  // namespace
}  // namespace dojo::rl
