#pragma once
// The on-policy rollout storage: n_steps steps of n_agents agents, filled step by step.

#include <cstdint>

#include <Eigen/Core>

#include "core/base/binary_io.h"

namespace dojo::rl {

/// Holds one rollout for an on-policy learner (SB3's RolloutBuffer). Sample k = t · nAgents + i
/// is agent i at step t: observations and actions are columns k of their matrices, the scalar
/// series are entries (i, t) of nAgents × nSteps matrices, whose column-major data is indexed
/// by the same k. Everything is allocated once at construction.
class RolloutBuffer {
 public:
  /// Storage for nSteps ≥ 1 steps of nAgents ≥ 1 agents with the given flat sizes.
  RolloutBuffer(int nSteps, int nAgents, int observationSize, int actionSize);

  /// Steps per agent in a full rollout.
  int nSteps() const { return m_nSteps; }
  /// Agents stepped together.
  int nAgents() const { return m_nAgents; }
  /// nSteps · nAgents.
  int size() const { return m_nSteps * m_nAgents; }
  /// Steps stored so far (0 … nSteps).
  int position() const { return m_position; }
  /// True when all nSteps steps are stored.
  bool full() const { return m_position == m_nSteps; }

  /// Observations of step `position()` (observationSize × nAgents), to be filled before commit().
  auto stepObservations() {
    return m_observations.middleCols(static_cast<Eigen::Index>(m_position) * m_nAgents, m_nAgents);
  }
  /// Actions (as sampled, before clipping) of step `position()` (actionSize × nAgents).
  auto stepActions() { return m_actions.middleCols(static_cast<Eigen::Index>(m_position) * m_nAgents, m_nAgents); }
  /// Value estimates V(s_t) of step `position()`, one per agent.
  auto stepValues() { return m_values.col(m_position); }
  /// log π(a_t | s_t) of step `position()`, one per agent.
  auto stepLogProbs() { return m_logProbs.col(m_position); }
  /// Episode-start flags (1: s_t began an episode) of step `position()`.
  auto stepEpisodeStarts() { return m_episodeStarts.col(m_position); }
  /// Rewards r_t of step `position()` (including any truncation bootstrap).
  auto stepRewards() { return m_rewards.col(m_position); }
  /// Marks the step at position() complete and advances; throws std::logic_error when full.
  void commit();

  /// Computes advantages and returns with GAE(λ) from the values after the last step
  /// (`lastValues`) and whether the last step ended each agent's episode (`lastDones`, 0/1).
  void computeReturnsAndAdvantages(const Eigen::VectorXf& lastValues, const Eigen::VectorXf& lastDones, float gamma,
                                   float gaeLambda);
  /// Empties the buffer for the next rollout (the storage is kept).
  void reset() { m_position = 0; }

  /// Stored observations (observationSize × size()) and unclipped actions (actionSize × size()).
  const Eigen::MatrixXf& observations() const { return m_observations; }
  const Eigen::MatrixXf& actions() const { return m_actions; }
  /// Stored per-sample series (nAgents × nSteps): rewards, episode starts, V(s_t), log π(a_t|s_t).
  const Eigen::MatrixXf& rewards() const { return m_rewards; }
  const Eigen::MatrixXf& episodeStarts() const { return m_episodeStarts; }
  const Eigen::MatrixXf& values() const { return m_values; }
  const Eigen::MatrixXf& logProbs() const { return m_logProbs; }
  /// GAE advantages and λ-returns (nAgents × nSteps), valid after computeReturnsAndAdvantages().
  const Eigen::MatrixXf& advantages() const { return m_advantages; }
  const Eigen::MatrixXf& returns() const { return m_returns; }

  /// Writes the contents and position.
  void save(core::BinaryWriter& out) const;
  /// Reads save() output of a buffer with the same shape; a mismatch throws InputError.
  void load(core::BinaryReader& in);

 private:
  int m_nSteps, m_nAgents;
  int m_position = 0;
  Eigen::MatrixXf m_observations, m_actions;
  Eigen::MatrixXf m_rewards, m_episodeStarts, m_values, m_logProbs, m_advantages, m_returns;
};

}  // namespace dojo::rl
