#pragma once
// The evaluation protocol of `robodojo eval`: a fixed, seeded sequence of episodes (episode k always
// starts from the same state, whatever the policy did in earlier ones, so every policy meets the
// same objects in the same order) and the success rate with a 95 % Wilson score interval.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/train/evaluator.h"

namespace dojo::core {

/// A binomial proportion's confidence interval, both bounds in [0, 1].
struct ProportionInterval {
  double low = 0.0;
  double high = 1.0;
};

/// The Wilson score interval of `successes` out of `trials` ≥ 1 for the normal quantile z
/// (1.959964: 95 %): (p + z²/2n ± z·sqrt(p(1 − p)/n + z²/4n²)) / (1 + z²/n) with p = successes/n.
ProportionInterval wilsonInterval(long long successes, long long trials, double z = 1.959963984540054);

/// The reset seed of episode k of the sequence that starts from `seed`: the k-th draw of
/// Rng(seed), 62 bits (so it fits every seed field).
std::uint64_t sequenceEpisodeSeed(std::uint64_t seed, int episode);

/// The outcome of a sequence, per episode and summarized.
struct EpisodeSequenceResult {
  /// Per episode: the return (averaged over behaviours when there are several), length, success.
  std::vector<double> returns;
  std::vector<double> lengths;
  std::vector<bool> successes;
  /// Whether the scene defines success (else successCount and the interval are meaningless).
  bool definesSuccess = false;
  /// Episodes in which every behaviour reached success.
  long long successCount = 0;
  /// successCount / episodes and its 95 % Wilson interval.
  double successRate = 0.0;
  ProportionInterval successInterval;
  /// Mean return and its sample standard deviation (n − 1; 0 for one episode).
  double meanReturn = 0.0;
  double sdReturn = 0.0;
  double meanLength = 0.0;
};

/// Plays `episodes` episodes with predict(): episode k on a fresh env from `evaluator`'s maker,
/// reset with sequenceEpisodeSeed(seed, k), one episode per behaviour (Evaluator::evaluate with 1:
/// with several agents the last one plays it, so makers build one copy, trainer.n_envs = 1, and
/// episode k is agent 0's first episode from that seed). `training` lends its frozen normalizer statistics as in
/// Evaluator::evaluate. `progress` (optional) is called after each episode with the count done.
EpisodeSequenceResult evaluateEpisodeSequence(Evaluator& evaluator, const std::vector<rl::Algorithm*>& learners,
                                              int episodes, std::uint64_t seed, AgentBatchEnv* training = nullptr,
                                              const std::function<void(int)>& progress = {});

}  // namespace dojo::core
