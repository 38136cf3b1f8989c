#pragma once
// EpisodeTally: a SessionCallback that follows one agent's episodes as they play — the episode
// under way (steps, return so far) and the finished ones (count, last and mean return) — for the
// studio's Play read-out of a model file.

#include <mutex>
#include <optional>

#include "core/train/session_callback.h"

namespace dojo::core {

/// What the tally has seen so far.
struct EpisodeTallyState {
  /// Episodes of the followed agent that have ended.
  long long finishedEpisodes = 0;
  /// Steps of the episode under way (0 right after a reset).
  long long episodeSteps = 0;
  /// Sum of the rewards of the episode under way (the scene's unnormalized rewards).
  double episodeReturn = 0.0;
  /// The return of the last finished episode (nothing before the first ends).
  std::optional<double> lastReturn;
  /// Whether the last finished episode succeeded, for scenes that define success.
  std::optional<bool> lastSuccess;
  /// Mean return over every finished episode (0 before the first ends).
  double meanReturn = 0.0;
  /// Session steps at the last step seen.
  long long steps = 0;
};

/// Follows agent `agent` of behaviour `behaviour` (default: the first agent of the first
/// behaviour). Callbacks run on the session's worker; state() may be read from any thread.
class EpisodeTally final : public SessionCallback {
 public:
  explicit EpisodeTally(int behaviour = 0, int agent = 0) : m_behaviour(behaviour), m_agent(agent) {}

  void onStep(const AgentBatchEnv& env, long long step) override;
  /// A copy of the tally now.
  EpisodeTallyState state() const;

 private:
  int m_behaviour;
  int m_agent;
  double m_returnSum = 0.0;
  mutable std::mutex m_mutex;
  EpisodeTallyState m_state;
};

}  // namespace dojo::core
