#pragma once
// N copies of one Env stepped together as one behaviour with N agents (SB3's VecEnv semantics).

#include <memory>
#include <vector>

#include "core/env/agent_batch_env.h"

namespace dojo::core {

/// Runs copies of a single-agent Env side by side: agent i is copy i. A copy whose episode ends
/// reports an EpisodeSummary, keeps its last observation in finalObservations and is reset at
/// once, so observations always hold the next step's input. Steady-state stepping allocates nothing.
class VecEnv final : public AgentBatchEnv {
 public:
  /// Takes ownership of ≥ 1 copies with identical spaces and reward terms; `name` names the behaviour.
  explicit VecEnv(std::vector<std::unique_ptr<Env>> envs, std::string name = "agent");

  int numBehaviours() const override { return 1; }
  const BehaviourInfo& behaviour(int b) const override;
  AgentBatch& batch(int b) override;

  /// Resets every copy. The first call seeds copy i with seed + i (Gymnasium's vector-env
  /// convention); later calls, like auto-resets, continue each copy's own random stream and ignore
  /// `seed`, so repeated resets (evaluation rounds) see fresh episodes.
  void reset(std::uint64_t seed) override;
  /// Steps every copy with its column of batch(0).actions; requires a prior reset().
  void step() override;

  /// Sets every copy's reward weights; throws InputError when the size differs from the term count.
  void setRewardWeights(int b, const Eigen::VectorXd& weights) override;
  /// Stores the parameters; each copy applies them just before its next episode starts.
  void setSceneParams(const ParamSet& params) override;

  /// Every copy's snapshot, the current observations and the running episode accumulators.
  void save(BinaryWriter& out) const override;
  void load(BinaryReader& in) override;

  RenderDescription renderDescription() const override { return m_envs.front()->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_envs.front()->poses(out); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_envs.front()->cameraFrames(out); }
  bool applyPush(const ExternalPush& push) override { return m_envs.front()->applyPush(push); }

  /// Copy i (for tests and tools; stepping it directly bypasses the accumulators).
  Env& env(int i) { return *m_envs[static_cast<std::size_t>(i)]; }

 private:
  void applyPendingParams(std::size_t agent);
  void recycleSummaries();
  void finishEpisode(std::size_t agent, bool truncated);

  std::vector<std::unique_ptr<Env>> m_envs;
  BehaviourInfo m_info;
  AgentBatch m_batch;
  // Whether reset() has seeded the copies (saved with the state).
  bool m_hasReset = false;

  // Scratch reused every step.
  Eigen::VectorXf m_action;
  Eigen::VectorXf m_resetObservation;
  StepResult m_result;

  // Per-agent episode accumulators.
  Eigen::VectorXd m_episodeReturn;
  std::vector<long long> m_episodeLength;
  std::vector<std::uint8_t> m_episodeSuccess;
  Eigen::MatrixXd m_termSums;

  // Pre-sized term-sum vectors that EpisodeSummary entries borrow, so reporting allocates nothing.
  std::vector<Eigen::VectorXd> m_spareTermSums;

  // Scene parameters waiting for each copy's next episode.
  ParamSet m_pendingParams;
  std::vector<std::uint8_t> m_paramsPending;
};

}  // namespace dojo::core
