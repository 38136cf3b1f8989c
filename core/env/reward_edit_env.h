#pragma once
// Applies a run's RewardEdits to another AgentBatchEnv: a terminal reward term, scaling and a bound.

#include <memory>
#include <vector>

#include "core/env/agent_batch_env.h"
#include "core/env/reward_edits.h"

namespace dojo::core {

/// Decorates an AgentBatchEnv with RewardEdits.
///
/// With terminal_reward ≠ 0 every behaviour gets one more reward term, `terminal` (1 on a step whose
/// agent terminated, 0 otherwise, also on a truncation; default weight terminal_reward), so the
/// penalty is part of reward = Σ weight · term everywhere: in the rewards, rawRewards, episode
/// returns and the `reward/terminal` column of metrics.csv, and in replays. reward_scale and
/// reward_bound change only `rewards`, what learners see (as VecNormalize does); rawRewards and
/// episode summaries keep the unscaled reward, so the plots stay comparable with the scene's.
class RewardEditEnv final : public AgentBatchEnv {
 public:
  /// The key of the added reward term.
  static constexpr const char* kTerminalTermKey = "terminal";

  /// Wraps `inner` (not null); throws InputError for a scale ≤ 0 or a negative bound, and when a
  /// behaviour already has a term named `terminal`.
  RewardEditEnv(std::unique_ptr<AgentBatchEnv> inner, const RewardEdits& edits);

  int numBehaviours() const override { return m_inner->numBehaviours(); }
  /// The inner behaviour, plus the `terminal` term when a terminal reward is set.
  const BehaviourInfo& behaviour(int b) const override { return m_behaviours.at(static_cast<std::size_t>(b)).info; }
  AgentBatch& batch(int b) override { return m_behaviours.at(static_cast<std::size_t>(b)).batch; }

  void reset(std::uint64_t seed) override;
  /// Steps the inner env and writes the edited batch.
  void step() override;

  /// Weights in this behaviour's term order: the inner env's terms, then `terminal` when present
  /// (a vector of the inner env's length keeps the terminal weight).
  void setRewardWeights(int b, const Eigen::VectorXd& weights) override;
  void setSceneParams(const ParamSet& params) override { m_inner->setSceneParams(params); }

  /// The inner env's state (the edits have none of their own: they come from the run's config).
  void save(BinaryWriter& out) const override { m_inner->save(out); }
  void load(BinaryReader& in) override { m_inner->load(in); }

  RenderDescription renderDescription() const override { return m_inner->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_inner->poses(out); }
  bool applyPush(const ExternalPush& push) override { return m_inner->applyPush(push); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_inner->cameraFrames(out); }

  /// The edits in use.
  const RewardEdits& edits() const { return m_edits; }
  /// The wrapped env.
  AgentBatchEnv& inner() { return *m_inner; }

 private:
  struct Behaviour {
    BehaviourInfo info;
    AgentBatch batch;
    double terminalWeight = 0.0;
  };

  void copyBatch(Behaviour& behaviour, AgentBatch& inner) const;

  std::unique_ptr<AgentBatchEnv> m_inner;
  RewardEdits m_edits;
  bool m_addsTerm = false;
  std::vector<Behaviour> m_behaviours;
};

}  // namespace dojo::core
