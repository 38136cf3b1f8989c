#pragma once
// A tiny real learner for the divergence guard's tests: a linear value function fitted to the
// step reward by plain SGD every step. With a large learning rate (1e3) the weights genuinely
// diverge to infinity and then NaN, as a real network's do.

#include <memory>
#include <utility>
#include <vector>

#include "core/params/param_binding.h"
#include "core/rl/common/algorithm.h"

namespace dojo::core::testing {

/// The learner's one hyperparameter.
struct SgdTestConfig {
  /// SGD step size, in [0, 1e6]; Live so a test can raise it mid-run.
  double learningRate = 0.01;

  template <class Binder>
  void describe(Binder& b) {
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "SGD step size of the linear value fit.",
                           .min = 0.0,
                           .max = 1e6,
                           .when = ApplyWhen::Live});
  }
};

/// V(s) = w · s fitted to the reward: w ← w − lr · mean over agents of 2 (w · s − r) s, every step;
/// acts with zeros. Reports train/loss (mean squared error) and train/grad_norm.
class SgdTestLearner final : public rl::Algorithm {
 public:
  SgdTestLearner(const SgdTestConfig& config, const BehaviourInfo& behaviour, std::uint64_t /*seed*/)
      : m_config(config),
        m_params(paramSetOf(config)),
        m_weights(Eigen::VectorXf::Zero(behaviour.observationSpace.flatSize())),
        m_actionSize(behaviour.actionSpace.flatSize()) {}

  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override {
    actions.setZero(m_actionSize, observations.cols());
    m_observations = observations;
  }
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override {
    actions.setZero(m_actionSize, observations.cols());
  }
  void observe(const AgentBatch& batch, const rl::TrainingProgress& /*progress*/) override {
    m_rewards = batch.rewards;
  }
  bool wantsUpdate() const override { return true; }
  rl::UpdateStats update(const rl::TrainingProgress& /*progress*/) override {
    // One SGD step on the mean squared error over the agents.
    const Eigen::VectorXf errors = (m_weights.transpose() * m_observations).transpose() - m_rewards;
    const Eigen::VectorXf gradient = 2.0f * m_observations * errors / static_cast<float>(errors.size());
    m_weights -= static_cast<float>(m_config.learningRate) * gradient;
    return {{"train/loss", static_cast<double>(errors.squaredNorm()) / static_cast<double>(errors.size())},
            {"train/grad_norm", static_cast<double>(gradient.norm())}};
  }
  std::vector<std::string> updateStatKeys() const override { return {"train/loss", "train/grad_norm"}; }
  void setParams(const ParamSet& params) override {
    applyLiveEdits(m_config, params);
    m_params = paramSetOf(m_config);
  }
  const ParamSet& params() const override { return m_params; }
  std::vector<rl::ParameterBlock> parameterBlocks() const override {
    return {{"weights", m_weights.data(), static_cast<std::size_t>(m_weights.size())}};
  }
  void save(BinaryWriter& out) const override {
    out.write(m_config.learningRate);
    out.writeMatrix(m_weights);
  }
  void load(BinaryReader& in) override {
    m_config.learningRate = in.read<double>();
    m_weights = in.readMatrix<Eigen::VectorXf>(m_weights.size(), 1);
    m_params = paramSetOf(m_config);
  }

  /// The weights, for checks.
  const Eigen::VectorXf& weights() const { return m_weights; }

 private:
  SgdTestConfig m_config;
  ParamSet m_params;
  Eigen::VectorXf m_weights;
  Eigen::Index m_actionSize;
  Eigen::MatrixXf m_observations;
  Eigen::VectorXf m_rewards;
};

/// Adds "sgd_test" (any Box observation, any action) to a registry.
inline void registerSgdTestLearner(rl::AlgorithmRegistry& registry) {
  registry.add({.id = "sgd_test",
                .displayName = "SGD value fit (test)",
                .description = "A linear value fit by SGD, for the divergence guard's tests.",
                .paramSpecs = [] { return paramSpecsOf<SgdTestConfig>(); },
                .supports = [](const Space& observation, const Space&) { return observation.kind == Space::Kind::Box; },
                .create = [](const ParamSet& params, const BehaviourInfo& behaviour,
                             std::uint64_t seed) -> std::unique_ptr<rl::Algorithm> {
                  return std::make_unique<SgdTestLearner>(configFrom<SgdTestConfig>(params), behaviour, seed);
                }});
}

}  // namespace dojo::core::testing
