#pragma once
// "Did you mean" suggestions for unknown keys, ids and flags.

#include <string>
#include <string_view>
#include <vector>

namespace dojo::core {

/// Levenshtein edit distance between two strings.
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a likely typo, else an empty string.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" when a close candidate exists, else an empty string; for error messages.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace dojo::core
