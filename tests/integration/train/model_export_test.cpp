// Model export: the JSON alone, read by a small independent evaluator written here, reproduces
// the learner's deterministic actions — for PPO (discrete, with observation normalization),
// DQN (discrete) and SAC (continuous, tanh-rescaled).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/env/vec_normalize.h"
#include "core/train/model_export.h"
#include "core/train/session.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {
using namespace testing;

// A reader of the exported format that knows nothing of RoboDojo's classes: plain vectors and loops.
std::vector<double> readArray(const YAML::Node& node) {
  std::vector<double> out;
  for (const auto& x : node) out.push_back(x.IsNull() ? NAN : x.as<double>());
  return out;
}

std::vector<double> evaluateModel(const YAML::Node& behaviour, std::vector<double> x) {
  // Normalize as the document says.
  const YAML::Node norm = behaviour["observation_normalization"];
  if (norm && !norm.IsNull()) {
    const auto mean = readArray(norm["mean"]), var = readArray(norm["var"]);
    const double eps = norm["epsilon"].as<double>(), clip = norm["clip"].as<double>();
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = std::clamp((x[i] - mean[i]) / std::sqrt(var[i] + eps), -clip, clip);
  }
  // Run the layers.
  for (const auto& layer : behaviour["network"]["layers"]) {
    const std::string kind = layer["kind"].as<std::string>();
    if (kind == "linear") {
      const auto bias = readArray(layer["bias"]);
      std::vector<double> y(bias);
      std::size_t r = 0;
      for (const auto& row : layer["weight"]) {
        const auto w = readArray(row);
        for (std::size_t c = 0; c < w.size(); ++c) y[r] += w[c] * x[c];
        ++r;
      }
      x = y;
    } else if (kind == "tanh") {
      for (auto& v : x) v = std::tanh(v);
    } else if (kind == "relu") {
      for (auto& v : x) v = std::max(0.0, v);
    } else {
      ADD_FAILURE() << "unexpected layer kind " << kind;
    }
  }
  // Turn outputs into an action.
  const std::string rule = behaviour["action_rule"].as<std::string>();
  if (rule == "argmax") return {static_cast<double>(std::max_element(x.begin(), x.end()) - x.begin())};
  const auto low = readArray(behaviour["action_space"]["low"]), high = readArray(behaviour["action_space"]["high"]);
  std::vector<double> action(low.size());
  for (std::size_t i = 0; i < low.size(); ++i) {
    if (rule == "tanh_rescale")
      action[i] = low[i] + (std::tanh(x[i]) + 1.0) / 2.0 * (high[i] - low[i]);
    else
      action[i] = std::clamp(x[i], low[i], high[i]);
  }
  return action;
}

// Trains a tiny run, exports its last checkpoint and compares actions on random observations.
void checkExportMatchesPredict(const std::string& yaml, bool normalized = false) {
  ScratchDir dir;
  {
    Session session(testing::catalog(), configFromText(testing::catalog(), yaml), dir / "run");
    session.start();
    session.wait();
  }
  const RestoredRun run = restoreRun(testing::catalog(), dir / "run");
  const YAML::Node model = YAML::Load(exportModelJson(run));
  ASSERT_EQ(model["format"].as<std::string>(), "robodojo-model");
  const YAML::Node behaviour = model["behaviours"][0];
  const int obsSize = behaviour["network"]["input_size"].as<int>();
  EXPECT_EQ(!behaviour["observation_normalization"].IsNull(), normalized);

  Rng rng(5);
  auto* normalizer = findNormalizer(*run.env);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXf raw(obsSize, 1);
    for (int i = 0; i < obsSize; ++i) raw(i, 0) = static_cast<float>(rng.uniform(-1.0, 1.0));
    // What the learner sees: the training env's normalization of the raw observation.
    Eigen::MatrixXf seen = raw;
    if (normalizer) {
      const NormalizerStatistics s = normalizer->statistics(0);
      if (s.normalizeObservation)
        for (int i = 0; i < obsSize; ++i)
          seen(i, 0) = static_cast<float>(
              std::clamp((raw(i, 0) - s.obsMean[i]) / std::sqrt(s.obsVar[i] + s.epsilon), -s.clipObs, s.clipObs));
    }
    Eigen::MatrixXf expected;
    run.learners[0]->predict(seen, expected);
    std::vector<double> x(raw.data(), raw.data() + obsSize);
    const auto actual = evaluateModel(behaviour, x);
    ASSERT_EQ(static_cast<Eigen::Index>(actual.size()), expected.rows());
    for (std::size_t k = 0; k < actual.size(); ++k)
      EXPECT_NEAR(actual[k], expected(static_cast<Eigen::Index>(k), 0), 1e-4);
  }
}

TEST(ModelExport, PpoWithObservationNormalizationReproducesPredict) {
  checkExportMatchesPredict(smallRunYaml(800, "  normalize_observation: true\n"), true);
}

TEST(ModelExport, DqnReproducesPredict) {
  checkExportMatchesPredict(
      "scene: {id: cartpole}\nalgorithm:\n  id: dqn\n  params: {learning_starts: 100, batch_size: 16, train_freq: 4, "
      "gradient_steps: 1, buffer_size: 1000, net_arch: [16, 16]}\ntrainer: {seed: 2, steps: 600, eval_every: 0, "
      "checkpoint_every: 0, log_every: 0}\n");
}

TEST(ModelExport, SacReproducesPredict) {
  checkExportMatchesPredict(
      "scene: {id: pendulum}\nalgorithm:\n  id: sac\n  params: {learning_starts: 50, batch_size: 16, buffer_size: "
      "1000, "
      "net_arch: [16, 16]}\ntrainer: {seed: 3, steps: 150, eval_every: 0, checkpoint_every: 0, log_every: 0}\n");
}

}  // namespace
}  // namespace dojo::core
