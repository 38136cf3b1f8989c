#pragma once
// What the trainer steps: one or more behaviours, each a batch of agents, all advancing together.
//
// A plain env run as N copies is one behaviour with N agents (VecEnv). A two-arm robot with a
// learner per arm is two behaviours of one agent each; 25 crawlers learning one gait are one
// behaviour of 25 agents. A learner sees only its behaviour's AgentBatch.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/env/env.h"

namespace dojo::core {

/// One finished episode of one agent, reported on the step where it ends.
struct EpisodeSummary {
  /// Agent index within its behaviour.
  int agent = 0;
  /// Undiscounted sum of (unnormalized) rewards.
  double episodeReturn = 0.0;
  /// Number of steps.
  long long length = 0;
  /// Whether success was reached during the episode (only meaningful if the scene defines success).
  bool success = false;
  /// Whether it ended by truncation (time limit) rather than termination.
  bool truncated = false;
  /// Σ over the episode of each unweighted reward term, in rewardTerms() order.
  Eigen::VectorXd termSums;
  /// Non-empty when a physics bound ended it (StepResult::instability): the session's sim_unstable event.
  std::string simUnstable;
};

/// Static facts about one behaviour.
struct BehaviourInfo {
  /// Name shown in the GUI and used as a metric prefix when there are several ("left_hand").
  std::string name = "agent";
  Space observationSpace;
  Space actionSpace;
  int numAgents = 1;
  std::vector<RewardTermSpec> rewardTerms;
  bool definesSuccess = false;
};

/// The per-step data exchanged with one behaviour's learner; every matrix has one column per agent.
/// Buffers are sized once, so stepping allocates nothing.
struct AgentBatch {
  /// Current observations (after an auto-reset: the new episode's first observation).
  Eigen::MatrixXf observations;
  /// Actions for the next step, written by the learner before step().
  Eigen::MatrixXf actions;
  /// Rewards of the last step (after reward normalization, if a wrapper applies it).
  Eigen::VectorXf rewards;
  /// Per agent: the last step ended its episode in a terminal state.
  std::vector<std::uint8_t> terminated;
  /// Per agent: the last step truncated its episode (time limit).
  std::vector<std::uint8_t> truncated;
  /// The last observation of an episode that just ended (before auto-reset), valid where
  /// terminated or truncated is set; used to bootstrap values on truncation.
  Eigen::MatrixXf finalObservations;
  /// Unweighted reward terms of the last step (terms × agents).
  Eigen::MatrixXd rewardTerms;
  /// Unnormalized rewards of the last step (what the scene returned).
  Eigen::VectorXf rawRewards;
  /// Episodes that ended on the last step.
  std::vector<EpisodeSummary> finishedEpisodes;
};

/// A set of behaviours stepped in lockstep, with automatic reset of agents whose episode ended.
class AgentBatchEnv {
 public:
  virtual ~AgentBatchEnv() = default;

  /// Number of behaviours (≥ 1).
  virtual int numBehaviours() const = 0;
  /// Facts about behaviour b.
  virtual const BehaviourInfo& behaviour(int b) const = 0;
  /// The batch of behaviour b (observations to read, actions to write).
  virtual AgentBatch& batch(int b) = 0;

  /// Resets every agent; agent i of the whole env draws its episodes from seed-derived streams.
  virtual void reset(std::uint64_t seed) = 0;
  /// Applies every behaviour's actions, advances one step and auto-resets finished agents.
  virtual void step() = 0;

  /// Sets behaviour b's reward weights (applies from the next step).
  virtual void setRewardWeights(int b, const Eigen::VectorXd& weights) = 0;
  /// Applies changed scene parameters; each agent picks them up at its next episode.
  virtual void setSceneParams(const ParamSet& params) = 0;

  /// The full dynamic state (every agent, random streams, episode accumulators, wrapper statistics).
  virtual void save(class BinaryWriter& out) const = 0;
  /// Restores save(); throws InputError on malformed data.
  virtual void load(class BinaryReader& in) = 0;

  /// Drawing: the scene's bodies (of agent 0, or of the shared world) and their poses now.
  virtual RenderDescription renderDescription() const = 0;
  virtual void poses(PoseSnapshot& out) const = 0;
  /// What agent 0's cameras saw at its last reset or step (empty for scenes without cameras).
  virtual void cameraFrames(std::vector<CameraFrame>& out) const { out.clear(); }
  /// Pushes a drawable of agent 0 (or of the shared world) during the next step (Env::applyPush).
  virtual bool applyPush(const ExternalPush& push) { return false; }
};

}  // namespace dojo::core
