#pragma once
// A policy-only model behaving as a learner that never learns, so the Evaluator, rollouts and the
// studio's Play can run a model file in its scene without a training run.

#include <memory>
#include <string>
#include <vector>

#include "core/rl/common/algorithm.h"
#include "core/train/catalog.h"
#include "core/train/policy_model.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// rl::Algorithm over one BehaviourModel: act() and predict() both give the model's deterministic
/// action for raw observations (the model normalizes them itself); no updates, no state.
class ModelPolicy final : public rl::Algorithm {
 public:
  explicit ModelPolicy(BehaviourModel model) : m_model(std::move(model)) {}

  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override { predict(observations, actions); }
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override {
    evaluatePolicy(m_model, observations, actions);
  }
  void observe(const AgentBatch&, const rl::TrainingProgress&) override {}
  bool wantsUpdate() const override { return false; }
  rl::UpdateStats update(const rl::TrainingProgress&) override { return {}; }
  std::vector<std::string> updateStatKeys() const override { return {}; }
  void setParams(const ParamSet&) override {}
  const ParamSet& params() const override { return m_params; }
  rl::PolicyExport exportPolicy() const override { return {m_model.actionRule, &m_model.network}; }
  /// A model has no learning state; save() writes nothing and load() reads nothing.
  void save(BinaryWriter&) const override {}
  void load(BinaryReader&) override {}

 private:
  BehaviourModel m_model;
  ParamSet m_params;
};

/// A model file opened for a scene: the run config its evaluation env is built from (the scene's
/// preset for the model's algorithm when there is one, no normalization wrapper — the model
/// normalizes) and one ModelPolicy per behaviour.
struct OpenedModel {
  PolicyModel model;
  RunConfig config;
  std::vector<std::unique_ptr<rl::Algorithm>> policies;
  /// Non-owning pointers, as the Evaluator takes them.
  std::vector<rl::Algorithm*> pointers() const;
};

/// Reads `file` (JSON or ONNX) and checks it against `sceneId` (empty: the model's own scene):
/// behaviours and spaces must match. Throws InputError naming the file and field otherwise.
OpenedModel openModelForScene(const Catalog& catalog, const std::filesystem::path& file, const std::string& sceneId,
                              const std::filesystem::path& presetDir);

}  // namespace dojo::core
