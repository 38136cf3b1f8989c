#pragma once
// Evaluation of deterministic policies on a separate env copy with a fixed seed.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/env/agent_batch_env.h"
#include "core/rl/common/algorithm.h"
#include "core/train/session_callback.h"

namespace dojo::core {

/// Runs episodes with Algorithm::predict() on an env of its own, built afresh and reset with the
/// given seed at every evaluation (an env's later resets continue its streams, so reusing one would
/// make results depend on earlier evaluations); evaluating never touches the training env's or
/// the learners' streams.
/// Whether `candidate` beats the best evaluation so far (none: it does): by success rate when the
/// scene defines success, a tie broken by the higher mean return; else by mean return alone.
bool isBetterEvaluation(const EvalResult& candidate, const std::optional<EvalResult>& best);

class Evaluator {
 public:
  /// Builds the env of one evaluation; it must match the training env's behaviours and agent counts.
  using EnvMaker = std::function<std::unique_ptr<AgentBatchEnv>()>;

  /// Evaluates on envs made by `makeEnv` (called once per evaluation, so it sees current parameters).
  explicit Evaluator(EnvMaker makeEnv);

  /// Plays until every behaviour has finished `episodes` ≥ 1 episodes, spread over its agents as
  /// Stable-Baselines3's evaluate_policy does (agent i runs (episodes + i) / agents of them), and
  /// returns statistics of those episodes. When `training` normalizes observations, the evaluation
  /// env takes its statistics frozen. `abort` (optional) is polled every step; when it returns true
  /// the evaluation stops early with the episodes finished so far.
  EvalResult evaluate(const std::vector<rl::Algorithm*>& learners, int episodes, std::uint64_t seed,
                      AgentBatchEnv* training = nullptr, const std::function<bool()>& abort = {});

 private:
  EnvMaker m_makeEnv;
  // Per behaviour and agent: episodes still wanted from that agent.
  std::vector<std::vector<int>> m_wanted;
  std::vector<double> m_returns, m_lengths;
};

}  // namespace dojo::core
