#pragma once
// Per-agent episodes in progress for learners that step once per episode (REINFORCE's returns,
// A2C's actor on stored TD errors): observations, the discrete action and one value per step.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/base/binary_io.h"

namespace dojo::rl {

/// One growing episode per agent. Storage doubles when full, so a steady state allocates nothing.
class EpisodeBuffer {
 public:
  /// Episodes of `agents` agents with `features` observation elements and actions in [0, actionCount).
  EpisodeBuffer(int agents, int features, int actionCount);

  /// Appends column `agent` of `observations` and the action taken, with value 0.
  void append(int agent, const Eigen::MatrixXf& observations, int action);
  /// Steps stored for the agent's episode.
  int length(int agent) const { return episode(agent).length; }
  /// Steps the agent's storage holds before it grows.
  Eigen::Index capacity(int agent) const { return episode(agent).observations.cols(); }
  /// The episode's observations (features × length), actions and values.
  auto observations(int agent) const { return episode(agent).observations.leftCols(length(agent)); }
  auto actions(int agent) const { return episode(agent).actions.head(length(agent)); }
  auto values(int agent) const { return episode(agent).values.head(length(agent)); }
  /// The value of the last stored step (the episode must not be empty).
  float& lastValue(int agent) {
    Episode& e = m_episodes[static_cast<std::size_t>(agent)];
    return e.values[e.length - 1];
  }
  /// Empties the agent's episode (its storage stays).
  void clear(int agent) { m_episodes[static_cast<std::size_t>(agent)].length = 0; }

  /// Writes every agent's stored steps.
  void save(core::BinaryWriter& out) const;
  /// Reads save() of a buffer of the same shape; throws InputError (naming `learner`) otherwise.
  void load(core::BinaryReader& in, const char* learner);

 private:
  struct Episode {
    Eigen::MatrixXf observations;  // features × capacity
    Eigen::VectorXi actions;
    Eigen::VectorXf values;
    int length = 0;
  };
  const Episode& episode(int agent) const { return m_episodes[static_cast<std::size_t>(agent)]; }

  std::vector<Episode> m_episodes;
  int m_features;
  int m_actionCount;
};

}  // namespace dojo::rl
