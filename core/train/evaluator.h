#pragma once
// Evaluation of deterministic policies on a separate env copy with a fixed seed.

#include <functional>
#include <memory>
#include <vector>

#include "core/env/agent_batch_env.h"
#include "core/rl/common/algorithm.h"
#include "core/train/session_callback.h"

namespace dojo::core {

/// Runs episodes with Algorithm::predict() on its own env, which it resets with the same seed at
/// every evaluation, so evaluating never touches the training env's or the learners' streams.
class Evaluator {
 public:
  /// Evaluates on `env` (not null), which must have the training env's behaviours and agent counts.
  explicit Evaluator(std::unique_ptr<AgentBatchEnv> env);

  /// Plays until every behaviour has finished `episodes` ≥ 1 episodes, spread over its agents as
  /// Stable-Baselines3's evaluate_policy does (agent i runs (episodes + i) / agents of them), and
  /// returns statistics of those episodes. When `training` normalizes observations, the evaluation
  /// env takes its statistics frozen. `abort` (optional) is polled every step; when it returns true
  /// the evaluation stops early with the episodes finished so far.
  EvalResult evaluate(const std::vector<rl::Algorithm*>& learners, int episodes, std::uint64_t seed,
                      AgentBatchEnv* training = nullptr, const std::function<bool()>& abort = {});

  /// The evaluation env, for live parameter and reward-weight edits.
  AgentBatchEnv& env() { return *m_env; }

 private:
  std::unique_ptr<AgentBatchEnv> m_env;
  // Per behaviour and agent: episodes still wanted from that agent.
  std::vector<std::vector<int>> m_wanted;
  std::vector<double> m_returns, m_lengths;
};

}  // namespace dojo::core
