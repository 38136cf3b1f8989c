// The divergence guard's checks.
//
// 1. Statistics: every value of an update's report is tested with std::isfinite, in report order,
//    so the event names the first key a learner published as NaN or ±inf.
// 2. Parameters: each block of Algorithm::parameterBlocks() is summed; a finite sum proves every
//    value finite (a NaN or inf term makes the sum non-finite, while floats below 3.5e38 cannot
//    overflow a double sum), and only a non-finite sum pays for the scan that finds the bad value.
#include "core/train/divergence_guard.h"

#include <cmath>

namespace dojo::core {

std::string Divergence::valueText() const {
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

std::string Divergence::message() const {
  std::string text = statistic + " is " + valueText() + " at step " + std::to_string(step) + " (update " +
                     std::to_string(update) + ", behaviour " + behaviourName + "); the learner was paused";
  text += lastGoodCheckpoint.empty() ? "; no checkpoint with finite weights was written yet"
                                     : "; the newest valid checkpoint is " + lastGoodCheckpoint;
  return text;
}

std::optional<Divergence> firstNonFiniteStatistic(const rl::UpdateStats& stats) {
  // The first non-finite value in the learner's own order.
  for (const auto& [key, value] : stats)
    if (!std::isfinite(value)) {
      Divergence found;
      found.statistic = key;
      found.value = value;
      return found;
    }
  return std::nullopt;
}

std::optional<Divergence> firstNonFiniteParameter(const rl::Algorithm& learner) {
  for (const rl::ParameterBlock& block : learner.parameterBlocks()) {
    // A finite double sum of floats means every value is finite (|float| < 3.5e38 cannot overflow it).
    double sum = 0.0;
    for (std::size_t i = 0; i < block.size; ++i) sum += static_cast<double>(block.values[i]);
    if (std::isfinite(sum)) continue;
    for (std::size_t i = 0; i < block.size; ++i)
      if (!std::isfinite(block.values[i])) {
        Divergence found;
        found.statistic = "parameters/" + block.name;
        found.value = static_cast<double>(block.values[i]);
        return found;
      }
  }
  return std::nullopt;
}

}  // namespace dojo::core
