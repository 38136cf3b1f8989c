// Re-scoring recorded episodes with new reward weights: reward(t) = Σ_k w_k · term_k(t) from the
// stored unweighted terms, summed over steps in order (as the session sums an episode's return).
#include "core/train/replay_rescore.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/base/input_error.h"
#include "core/base/text_match.h"

namespace dojo::core {

Eigen::VectorXd rescoreWeights(const ReplayEpisode& episode, const std::map<std::string, double>& changes) {
  // Start from the recorded weights, then overwrite the named ones.
  const auto& terms = episode.header.terms;
  Eigen::VectorXd weights(static_cast<Eigen::Index>(terms.size()));
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    weights[static_cast<Eigen::Index>(k)] = terms[k].weight;
    keys.push_back(terms[k].key);
  }
  for (const auto& [key, weight] : changes) {
    std::size_t k = 0;
    while (k < keys.size() && keys[k] != key) ++k;
    if (k == keys.size())
      throw InputError({"", 0, 0, "--rescore " + key},
                       "the replay has no reward term '" + key + "'" + didYouMean(key, keys));
    weights[static_cast<Eigen::Index>(k)] = weight;
  }
  return weights;
}

RescoreResult rescoreEpisode(const ReplayEpisode& episode, const Eigen::VectorXd& weights) {
  if (weights.size() != episode.termValues.rows())
    throw InputError({"", 0, 0, "weights"}, "expected " + std::to_string(episode.termValues.rows()) + " weights, got " +
                                                std::to_string(weights.size()));
  RescoreResult result;
  result.oldReturn = episode.header.recordedReturn;
  result.weights = weights;
  result.rewards.resize(episode.steps());
  // Per step: the weighted terms added left to right; then the steps added in order.
  double total = 0.0;
  for (int t = 0; t < episode.steps(); ++t) {
    double reward = 0.0;
    for (Eigen::Index k = 0; k < weights.size(); ++k) reward += weights[k] * episode.termValues(k, t);
    result.rewards[t] = reward;
    total += reward;
  }
  result.newReturn = total;
  return result;
}

RescoreResult rescoreEpisode(const ReplayEpisode& episode, const std::map<std::string, double>& changes) {
  return rescoreEpisode(episode, rescoreWeights(episode, changes));
}

std::map<std::string, double> parseWeightList(const std::string& text, const std::string& flag) {
  // Comma-separated key=value pairs, each value a finite number.
  std::map<std::string, double> weights;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InputError({"", 0, 0, flag}, "expected key=weight[,key=weight...], got '" + item + "'");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    char* stop = nullptr;
    errno = 0;
    const double weight = std::strtod(value.c_str(), &stop);
    if (errno != 0 || stop != value.c_str() + value.size() || !std::isfinite(weight))
      throw InputError({"", 0, 0, flag + " " + key}, "expected a number, got '" + value + "'");
    weights[key] = weight;
    begin = end + 1;
  }
  return weights;
}

}  // namespace dojo::core
