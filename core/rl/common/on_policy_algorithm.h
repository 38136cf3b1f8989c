#pragma once
// The on-policy base (SB3's OnPolicyAlgorithm): it fills a rollout buffer from act()/observe(),
// bootstraps truncated episodes, computes GAE when the rollout is complete and leaves the
// gradient phase to the derived algorithm.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/base/rng.h"
#include "core/rl/common/algorithm.h"
#include "core/rl/common/rollout_buffer.h"
#include "core/rl/common/stat_report.h"

namespace dojo::rl {

/// Settings of the rollout phase.
struct RolloutSettings {
  /// Steps per agent in one rollout (SB3's n_steps), ≥ 1.
  int nSteps = 2048;
  /// Discount factor γ ∈ [0, 1].
  float gamma = 0.99f;
  /// GAE λ ∈ [0, 1].
  float gaeLambda = 0.95f;
};

/// Base class of on-policy learners. It owns the random stream, the rollout buffer and the
/// rollout bookkeeping; a derived class supplies the policy (sampling, mode, values), the
/// update from a full buffer, and the serialization of its own state.
class OnPolicyAlgorithm : public Algorithm {
 public:
  /// A learner for `behaviour` (Box observations; Box, Discrete or MultiDiscrete actions) whose
  /// random stream starts from `seed`.
  OnPolicyAlgorithm(const BehaviourInfo& behaviour, const RolloutSettings& settings, std::uint64_t seed);

  /// Samples actions for every agent, remembers the step in the buffer and writes the actions
  /// for the env (Box actions clipped to the bounds; the buffer keeps the unclipped sample).
  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) final;
  /// The policy's most likely actions (clipped like act()); no random draws.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) final;
  /// Stores the rewards of the step act() chose (adding γ·V(final observation) where an episode
  /// was truncated but not terminated); on the last step of a rollout computes the advantages.
  void observe(const AgentBatch& batch, const TrainingProgress& progress) final;
  /// True when the rollout buffer holds nSteps steps of every agent.
  bool wantsUpdate() const final { return m_buffer.full(); }
  /// Runs train() on the full buffer, then empties it; returns the update's statistics.
  UpdateStats update(const TrainingProgress& progress) final;
  /// The statistics the derived class declared, in order.
  std::vector<std::string> updateStatKeys() const final { return m_report.keys(); }

  /// Writes the rollout state and then the derived class's state (saveLearner).
  void save(core::BinaryWriter& out) const final;
  /// Reads save() output; throws InputError when it does not match this configuration.
  void load(core::BinaryReader& in) final;

 protected:
  /// Draws actions (actionSize × agents, unclipped), their log-probabilities and V(s) from `rng`.
  virtual void policySample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions,
                            Eigen::VectorXf& values, Eigen::VectorXf& logProbs) = 0;
  /// The deterministic actions (argmax or mean), unclipped.
  virtual void policyMode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) = 0;
  /// V(s) per column.
  virtual void policyValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) = 0;
  /// The gradient phase on buffer() (advantages and returns are computed); writes its statistics
  /// into `stats`, one value per declareStat() index (the vector arrives sized and zeroed).
  virtual void train(const TrainingProgress& progress, std::vector<double>& stats) = 0;
  /// Declares a statistic of an update (reported as train() sets it) and returns its index.
  int declareStat(std::string key) { return m_report.declare(std::move(key), StatReduction::Last); }
  /// Writes the derived class's learning state (weights, optimizer moments, counters).
  virtual void saveLearner(core::BinaryWriter& out) const = 0;
  /// Reads saveLearner() output; throws InputError when it does not fit.
  virtual void loadLearner(core::BinaryReader& in) = 0;

  /// The behaviour this learner serves.
  const BehaviourInfo& behaviour() const { return m_behaviour; }
  /// Flat sizes of one observation and one action.
  int observationSize() const { return m_observationSize; }
  int actionSize() const { return m_actionSize; }
  /// The learner's only random stream (initialization, sampling, shuffling); saved in checkpoints.
  core::Rng& rng() { return m_rng; }
  /// The rollout being collected (full when train() runs).
  RolloutBuffer& buffer() { return m_buffer; }
  const RolloutBuffer& buffer() const { return m_buffer; }
  /// γ and λ may change between rollouts (λ is a Live parameter).
  RolloutSettings& rolloutSettings() { return m_settings; }
  /// Environment steps observed so far (summed over agents).
  long long numTimesteps() const { return m_numTimesteps; }

 private:
  // Writes the env actions: Box values clipped to the space's bounds, indices unchanged.
  void clipActions(const Eigen::MatrixXf& sampled, Eigen::MatrixXf& actions) const;

  BehaviourInfo m_behaviour;
  RolloutSettings m_settings;
  int m_observationSize, m_actionSize, m_nAgents;
  bool m_clipToBox;
  Eigen::VectorXf m_actionLow, m_actionHigh;
  core::Rng m_rng;
  RolloutBuffer m_buffer;
  // 1 where the next observation starts an episode (SB3's _last_episode_starts).
  Eigen::VectorXf m_lastEpisodeStarts;
  // True between act() and the matching observe().
  bool m_pendingStep = false;
  long long m_numTimesteps = 0;
  // The declared statistics and the values of the update being run.
  StatReport m_report;
  std::vector<double> m_stats;
  // Per-step scratch, sized once.
  Eigen::MatrixXf m_stepActions, m_modeActions, m_bootstrapObservations;
  Eigen::VectorXf m_stepValues, m_stepLogProbs, m_stepRewards, m_bootstrapValues, m_lastValues;
};

}  // namespace dojo::rl
