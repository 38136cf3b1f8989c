#include "core/base/text_match.h"

#include <algorithm>
#include <numeric>

namespace dojo::core {

int editDistance(std::string_view a, std::string_view b) {
  // Classic two-row dynamic programme over prefixes of a and b.
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  // Accept up to a third of the word's length in edits (at least 2), the nearest one winning.
  const int allowed = std::max<int>(2, static_cast<int>(word.size()) / 3);
  std::string best;
  int bestDistance = allowed + 1;
  for (const auto& candidate : candidates) {
    const int distance = editDistance(word, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = closestMatch(word, candidates);
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

}  // namespace dojo::core
