#pragma once
// Hyperparameter schedules as functions of SB3's progress_remaining (1 at the start, 0 at the end).

#include <string>
#include <utility>
#include <vector>

namespace dojo::rl {

/// How a scheduled hyperparameter moves from its initial value during training.
enum class ScheduleKind {
  Constant,  ///< stays at the initial value
  Linear     ///< initial · progress_remaining, reaching 0 at the end (RL Zoo's "lin_<x>")
};

/// The YAML names of ScheduleKind ("constant", "linear") for config binding.
const std::vector<std::pair<std::string, ScheduleKind>>& scheduleKindNames();

/// The scheduled value for `initial` at `progressRemaining` ∈ [0, 1] (values outside are clamped).
double scheduleValue(ScheduleKind kind, double initial, double progressRemaining);

/// SB3's get_linear_fn: `start` at progress 0, moving linearly to `end` when a fraction
/// `endFraction` ∈ (0, 1] of training has passed, then staying at `end`.
double linearInterpolation(double start, double end, double endFraction, double progressRemaining);

}  // namespace dojo::rl
