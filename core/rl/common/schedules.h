#pragma once
// Hyperparameter schedules as functions of SB3's progress_remaining (1 at the start, 0 at the end).

#include <string>
#include <utility>
#include <vector>

namespace dojo::rl {

/// How a scheduled hyperparameter moves from its initial value during training.
enum class ScheduleKind {
  Constant,  ///< stays at the initial value
  Linear     ///< floor + (initial − floor) · progress_remaining, reaching the floor (default 0) at the end
             ///< (RL Zoo's "lin_<x>" with floor 0; ML-Agents' linear DecayedValue with its min_value)
};

/// The YAML names of ScheduleKind ("constant", "linear") for config binding.
const std::vector<std::pair<std::string, ScheduleKind>>& scheduleKindNames();

/// The scheduled value for `initial` at `progressRemaining` ∈ [0, 1] (values outside are clamped);
/// a linear schedule ends at `floor` (0: SB3's linear decay; ML-Agents decays the learning rate to
/// 1e-10, ε to 0.1 and β to 1e-5). A constant schedule ignores the floor.
double scheduleValue(ScheduleKind kind, double initial, double progressRemaining, double floor = 0.0);

/// SB3's get_linear_fn: `start` at progress 0, moving linearly to `end` when a fraction
/// `endFraction` ∈ (0, 1] of training has passed, then staying at `end`.
double linearInterpolation(double start, double end, double endFraction, double progressRemaining);

/// Linear from `start` to `end` over `steps` env steps (`stepsDone` so far), or over the run's first
/// `fraction` (linearInterpolation) when steps is 0.
double stepsOrFractionRamp(double start, double end, long long steps, double fraction, long long stepsDone,
                           double progressRemaining);

}  // namespace dojo::rl
