// ONNX export checked by an independent runtime: every learner with a policy network (MLP and CNN
// trunks; discrete, continuous and multi-discrete actions; observation normalization inside the
// graph) is exported, run in ONNX Runtime (scripts/onnxruntime/run_model.js under node) and its
// actions and scores compared with predict() within 1e-5. Skips with a message when the runtime
// is not installed (bash scripts/install-deps.sh --onnx installs it).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/env/vec_normalize.h"
#include "core/rl/register_algorithms.h"
#include "core/train/onnx_model_writer.h"
#include "core/train/policy_model.h"
#include "core/train/session.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/onnx_runtime.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {
using namespace testing;

const std::filesystem::path kSource = DOJO_SOURCE_DIR;

#define SKIP_WITHOUT_ONNX_RUNTIME() \
  if (const auto missing = onnxRuntimeMissing(kSource)) GTEST_SKIP() << *missing;

// |a − b| ≤ 1e-5 · max(1, |b|), element by element.
void expectClose(const Eigen::MatrixXf& actual, const Eigen::MatrixXf& expected, const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  for (Eigen::Index i = 0; i < actual.size(); ++i)
    EXPECT_NEAR(actual.data()[i], expected.data()[i], 1e-5 * std::max(1.0f, std::abs(expected.data()[i])))
        << what << " element " << i;
}

// Exports `model`, runs it in ONNX Runtime on `raw` and compares with `learner.predict(seen)`
// (`seen`: what the learner gets, i.e. `raw` after the run's normalization) and, for the discrete
// rules, the scores with the policy network's outputs.
void expectRuntimeMatchesPredict(const PolicyModel& model, rl::Algorithm& learner, const Eigen::MatrixXf& raw,
                                 const Eigen::MatrixXf& seen) {
  ScratchDir dir;
  const auto file = dir / "policy.onnx";
  std::ofstream(file, std::ios::binary) << writeOnnxModel(model, "test");
  const OnnxBehaviourNames names = onnxBehaviourNames(model, 0);
  const auto outputs = runOnnxRuntime(kSource, file, {{names.input, raw}});

  Eigen::MatrixXf expected;
  learner.predict(seen, expected);
  ASSERT_TRUE(outputs.count(names.action)) << names.action;
  expectClose(outputs.at(names.action), expected, model.algorithm + " action");
  if (!names.scores.empty()) {
    nn::Network network = *learner.exportPolicy().network;
    expectClose(outputs.at(names.scores), network.forward(seen, false), model.algorithm + " " + names.scores);
  }
}

// Random observations in [lo, hi], one column per sample.
Eigen::MatrixXf randomObservations(int rows, int samples, double lo, double hi, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXf x(rows, samples);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.uniform(lo, hi));
  return x;
}

// A short real training run, restored from its checkpoint and exported.
void checkTrainedRun(const std::string& yaml) {
  ScratchDir dir;
  {
    Session session(testing::catalog(), configFromText(testing::catalog(), yaml), dir / "run");
    session.start();
    session.wait();
  }
  const RestoredRun run = restoreRun(testing::catalog(), dir / "run");
  const PolicyModel model = policyModelOf(run);
  const BehaviourModel& b = model.behaviours[0];
  const Eigen::MatrixXf raw = randomObservations(b.observationSpace.flatSize(), 64, -2.0, 2.0, 11);
  // What the learner sees: VecNormalize's normalization of the raw observation, in double.
  Eigen::MatrixXf seen = raw;
  if (const auto& n = b.normalization)
    for (Eigen::Index c = 0; c < raw.cols(); ++c)
      for (Eigen::Index r = 0; r < raw.rows(); ++r)
        seen(r, c) = static_cast<float>(
            std::clamp((raw(r, c) - n->mean[r]) / std::sqrt(n->var[r] + n->epsilon), -n->clip, n->clip));
  expectRuntimeMatchesPredict(model, *run.learners[0], raw, seen);
}

// A learner made from the registry for given spaces (no scene needed), with random weights.
void checkFreshLearner(const std::string& algorithm, const Space& observation, const Space& action,
                       const std::map<std::string, std::string>& params, double lo = -1.0, double hi = 1.0) {
  rl::AlgorithmRegistry registry;
  rl::registerAll(registry);
  const rl::AlgorithmEntry& entry = registry.find(algorithm, {}, "algorithm");
  ParamSet set(entry.paramSpecs());
  for (const auto& [key, value] : params) set.setFromText(key, value);
  BehaviourInfo info;
  info.observationSpace = observation;
  info.actionSpace = action;
  auto learner = entry.create(set, info, 3);
  const rl::PolicyExport policy = learner->exportPolicy();
  ASSERT_TRUE(policy.network);
  PolicyModel model{"synthetic", algorithm, 0, {}};
  model.behaviours.push_back({"agent", observation, action, std::nullopt, policy.actionRule, *policy.network});
  const Eigen::MatrixXf raw = randomObservations(observation.flatSize(), 16, lo, hi, 12);
  expectRuntimeMatchesPredict(model, *learner, raw, raw);
}

Space box(int n, float bound) {
  return Space::box(Eigen::VectorXf::Constant(n, -bound), Eigen::VectorXf::Constant(n, bound));
}
Space image(int c, int h, int w) {
  return Space::box(Eigen::VectorXf::Zero(c * h * w), Eigen::VectorXf::Ones(c * h * w), {c, h, w});
}

// Trained on real scenes (normalization from the run's VecNormalize).
TEST(OnnxExport, PpoCartpoleWithNormalizationMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkTrainedRun(smallRunYaml(400, "  normalize_observation: true\n"));
}

TEST(OnnxExport, DqnCartpoleMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkTrainedRun(
      "scene: {id: cartpole}\nalgorithm:\n  id: dqn\n  params: {learning_starts: 100, batch_size: 16, train_freq: 4, "
      "buffer_size: 1000, net_arch: [16, 16]}\ntrainer: {seed: 2, steps: 400, eval_every: 0, checkpoint_every: 0, "
      "log_every: 0}\n");
}

TEST(OnnxExport, SacPendulumWithNormalizationMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkTrainedRun(
      "scene: {id: pendulum}\nalgorithm:\n  id: sac\n  params: {learning_starts: 50, batch_size: 16, buffer_size: "
      "1000, net_arch: [16, 16]}\ntrainer: {seed: 3, steps: 150, eval_every: 0, checkpoint_every: 0, log_every: 0, "
      "normalize_observation: true}\n");
}

TEST(OnnxExport, A2cCartpoleMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkTrainedRun(
      "scene: {id: cartpole}\nalgorithm: {id: a2c}\ntrainer: {seed: 4, steps: 300, eval_every: 0, "
      "checkpoint_every: 0, log_every: 0}\n");
}

TEST(OnnxExport, ReinforceCartpoleMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkTrainedRun(
      "scene: {id: cartpole}\nalgorithm: {id: reinforce}\ntrainer: {seed: 5, steps: 300, eval_every: 0, "
      "checkpoint_every: 0, log_every: 0}\n");
}

TEST(OnnxExport, CaclaPendulumMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkTrainedRun(
      "scene: {id: pendulum}\nalgorithm: {id: cacla}\ntrainer: {seed: 6, steps: 300, eval_every: 0, "
      "checkpoint_every: 0, log_every: 0}\n");
}

// Fresh learners on spaces no shipped scene combines, and the other layer kinds.
TEST(OnnxExport, PpoContinuousSwishMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkFreshLearner("ppo", box(5, 3.0f), box(2, 1.0f), {{"activation_fn", "swish"}, {"net_arch_pi", "[8, 8]"}});
}

TEST(OnnxExport, PpoMultiDiscreteMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkFreshLearner("ppo", box(6, 2.0f), Space::multiDiscrete({3, 2, 4}), {{"net_arch_pi", "[16]"}});
}

TEST(OnnxExport, DqnLayerNormMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkFreshLearner("dqn", box(4, 2.0f), Space::discrete(3), {{"normalization", "layer_norm"}, {"net_arch", "[8]"}});
}

TEST(OnnxExport, DqnBatchNormMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkFreshLearner("dqn", box(4, 2.0f), Space::discrete(3), {{"normalization", "batch_norm"}, {"net_arch", "[8]"}});
}

TEST(OnnxExport, DqnCnnWithExtraChannelMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkFreshLearner("dqn", image(3, 12, 12), Space::discrete(4),
                    {{"extractor", "custom"},
                     {"conv", "[8, 3, 1, 8, 3, 2]"},
                     {"features_dim", "16"},
                     {"extra_channels", "1"},
                     {"buffer_size", "64"},
                     {"net_arch", "[16]"}},
                    0.0, 1.0);
}

TEST(OnnxExport, SacCnnMatchesRuntime) {
  SKIP_WITHOUT_ONNX_RUNTIME();
  checkFreshLearner("sac", image(2, 10, 10), box(2, 2.0f),
                    {{"extractor", "custom"},
                     {"conv", "[4, 3, 1]"},
                     {"features_dim", "8"},
                     {"net_arch", "[8]"},
                     {"buffer_size", "64"}},
                    0.0, 1.0);
}

}  // namespace
}  // namespace dojo::core
