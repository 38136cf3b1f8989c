#include "core/train/episode_sequence_eval.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/base/rng.h"

namespace dojo::core {

ProportionInterval wilsonInterval(long long successes, long long trials, double z) {
  if (trials < 1 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilsonInterval: need 0 <= successes <= trials and trials >= 1");
  // Centre and half-width of the score interval, clamped against rounding at 0 and 1.
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::uint64_t sequenceEpisodeSeed(std::uint64_t seed, int episode) {
  Rng rng(seed);
  std::uint64_t value = 0;
  for (int k = 0; k <= episode; ++k) value = rng.next();
  return value >> 2;
}

EpisodeSequenceResult evaluateEpisodeSequence(Evaluator& evaluator, const std::vector<rl::Algorithm*>& learners,
                                              int episodes, std::uint64_t seed, AgentBatchEnv* training,
                                              const std::function<void(int)>& progress) {
  if (episodes < 1) throw std::invalid_argument("evaluateEpisodeSequence: episodes must be >= 1");
  // One episode per fresh env, each reset with its own seed of the sequence.
  EpisodeSequenceResult result;
  Rng seeds(seed);
  for (int k = 0; k < episodes; ++k) {
    const std::uint64_t episodeSeed = seeds.next() >> 2;  // = sequenceEpisodeSeed(seed, k)
    const EvalResult one = evaluator.evaluate(learners, 1, episodeSeed, training);
    result.definesSuccess = one.definesSuccess;
    result.returns.push_back(one.meanReturn);
    result.lengths.push_back(one.meanLength);
    const bool success = one.definesSuccess && one.successRate >= 1.0;
    result.successes.push_back(success);
    result.successCount += success ? 1 : 0;
    if (progress) progress(k + 1);
  }

  // Mean, sample standard deviation, success rate and its interval.
  const double n = static_cast<double>(episodes);
  double sum = 0.0, sumLength = 0.0;
  for (int k = 0; k < episodes; ++k) {
    sum += result.returns[static_cast<std::size_t>(k)];
    sumLength += result.lengths[static_cast<std::size_t>(k)];
  }
  result.meanReturn = sum / n;
  result.meanLength = sumLength / n;
  double squares = 0.0;
  for (double r : result.returns) squares += (r - result.meanReturn) * (r - result.meanReturn);
  result.sdReturn = episodes > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  result.successRate = static_cast<double>(result.successCount) / n;
  result.successInterval = wilsonInterval(result.successCount, episodes);
  return result;
}

}  // namespace dojo::core
