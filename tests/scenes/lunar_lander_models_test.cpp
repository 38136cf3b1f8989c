// The trained LunarLander policies shipped in resources/models/ solve the task: each model file,
// read with yaml-cpp and evaluated with plain loops (as core/train/README.md describes the format),
// averages a return of at least 200 over 100 episodes (seeds 0…99, the solved threshold).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scenes/lunar_lander/lunar_lander_env.h"

namespace dojo::scenes {
namespace {

// One dense layer or an activation of an exported network, with its weights in plain vectors.
struct Layer {
  std::string kind;
  std::vector<std::vector<double>> weight;
  std::vector<double> bias;
};

std::vector<double> readArray(const YAML::Node& node) {
  std::vector<double> out;
  for (const auto& x : node) out.push_back(x.as<double>());
  return out;
}

// The deterministic policy of a model file's single behaviour (discrete, argmax, no normalization).
class ExportedPolicy {
 public:
  explicit ExportedPolicy(const std::filesystem::path& file) {
    const YAML::Node root = YAML::LoadFile(file.string());
    const YAML::Node behaviour = root["behaviours"][0];
    EXPECT_EQ(root["scene"].as<std::string>(), "lunar_lander");
    EXPECT_EQ(behaviour["action_rule"].as<std::string>(), "argmax");
    EXPECT_TRUE(!behaviour["observation_normalization"] || behaviour["observation_normalization"].IsNull());
    for (const auto& node : behaviour["network"]["layers"]) {
      Layer layer{.kind = node["kind"].as<std::string>()};
      if (layer.kind == "linear") {
        for (const auto& row : node["weight"]) layer.weight.push_back(readArray(row));
        layer.bias = readArray(node["bias"]);
      }
      m_layers.push_back(std::move(layer));
    }
  }

  int act(const Eigen::VectorXf& observation) const {
    std::vector<double> x(observation.data(), observation.data() + observation.size());
    for (const Layer& layer : m_layers) {
      if (layer.kind == "linear") {
        std::vector<double> y = layer.bias;
        for (std::size_t r = 0; r < y.size(); ++r)
          for (std::size_t c = 0; c < x.size(); ++c) y[r] += layer.weight[r][c] * x[c];
        x = std::move(y);
      } else if (layer.kind == "tanh") {
        for (double& v : x) v = std::tanh(v);
      } else if (layer.kind == "relu") {
        for (double& v : x) v = std::max(0.0, v);
      } else {
        ADD_FAILURE() << "unexpected layer " << layer.kind;
      }
    }
    return static_cast<int>(std::max_element(x.begin(), x.end()) - x.begin());
  }

 private:
  std::vector<Layer> m_layers;
};

double meanReturnOver100Episodes(const ExportedPolicy& policy) {
  LunarLanderEnv env;
  Eigen::VectorXf observation, action(1);
  core::StepResult result;
  double total = 0.0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    env.reset(seed, observation);
    for (int t = 0; t < env.config().maxEpisodeSteps; ++t) {
      action[0] = static_cast<float>(policy.act(observation));
      env.step(action, result);
      total += result.reward;
      observation = result.observation;
      if (result.terminated) break;
    }
  }
  return total / 100.0;
}

class ShippedLunarLanderModel : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedLunarLanderModel, SolvesTheTaskOver100Episodes) {
  const auto file = std::filesystem::path(DOJO_SOURCE_DIR) / "resources/models" / GetParam();
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const double mean = meanReturnOver100Episodes(ExportedPolicy(file));
  RecordProperty("mean_return", std::to_string(mean));
  EXPECT_GE(mean, 200.0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedLunarLanderModel,
                         ::testing::Values("lunar_lander_ppo.json", "lunar_lander_dqn.json"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

}  // namespace
}  // namespace dojo::scenes
