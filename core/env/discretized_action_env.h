#pragma once
// Applies a run's ActionDiscretization to another AgentBatchEnv: its learners act in discrete pads of the Box.

#include <memory>
#include <optional>
#include <vector>

#include "core/env/action_discretization.h"
#include "core/env/agent_batch_env.h"

namespace dojo::core {

/// Decorates an AgentBatchEnv so each behaviour's Box action space becomes the discretized space
/// (MultiDiscrete or Discrete, see ActionDiscretization). The learner writes indices into batch(b).actions;
/// step() maps them to Box actions for the inner env. Observations, rewards, ends and episode
/// summaries pass through unchanged.
class DiscretizedActionEnv final : public AgentBatchEnv {
 public:
  /// Wraps `inner` (not null); throws InputError naming trainer.discretize_pads for pads outside 2..33
  /// or a behaviour whose action space is not a bounded Box.
  DiscretizedActionEnv(std::unique_ptr<AgentBatchEnv> inner, const ActionDiscretization& options);

  int numBehaviours() const override { return m_inner->numBehaviours(); }
  /// The inner behaviour with the discretized action space.
  const BehaviourInfo& behaviour(int b) const override { return m_behaviours.at(static_cast<std::size_t>(b)).info; }
  AgentBatch& batch(int b) override { return m_behaviours.at(static_cast<std::size_t>(b)).batch; }

  void reset(std::uint64_t seed) override;
  /// Maps every agent's discrete action to its Box action, then steps the inner env.
  void step() override;

  void setRewardWeights(int b, const Eigen::VectorXd& weights) override { m_inner->setRewardWeights(b, weights); }
  void setSceneParams(const ParamSet& params) override { m_inner->setSceneParams(params); }
  /// The inner env's state (the mapping comes from the run's config).
  void save(BinaryWriter& out) const override { m_inner->save(out); }
  void load(BinaryReader& in) override { m_inner->load(in); }

  RenderDescription renderDescription() const override { return m_inner->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_inner->poses(out); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_inner->cameraFrames(out); }
  bool applyPush(const ExternalPush& push) override { return m_inner->applyPush(push); }

  /// Behaviour b's mapping.
  const ActionDiscretizer& discretizer(int b) const { return m_behaviours.at(static_cast<std::size_t>(b)).map; }
  /// The wrapped env.
  AgentBatchEnv& inner() { return *m_inner; }

 private:
  struct Behaviour {
    ActionDiscretizer map;
    BehaviourInfo info;
    AgentBatch batch;
  };

  void copyBatch(AgentBatch& outer, const AgentBatch& inner) const;

  std::unique_ptr<AgentBatchEnv> m_inner;
  std::vector<Behaviour> m_behaviours;
};

}  // namespace dojo::core
