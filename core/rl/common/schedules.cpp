#include "core/rl/common/schedules.h"

#include <algorithm>

namespace dojo::rl {

const std::vector<std::pair<std::string, ScheduleKind>>& scheduleKindNames() {
  static const std::vector<std::pair<std::string, ScheduleKind>> names = {{"constant", ScheduleKind::Constant},
                                                                          {"linear", ScheduleKind::Linear}};
  return names;
}

double scheduleValue(ScheduleKind kind, double initial, double progressRemaining, double floor) {
  // Linear: from initial at the start to floor at the end (ML-Agents' polynomial_decay with power 1).
  const double remaining = std::clamp(progressRemaining, 0.0, 1.0);
  return kind == ScheduleKind::Linear ? floor + (initial - floor) * remaining : initial;
}

double linearInterpolation(double start, double end, double endFraction, double progressRemaining) {
  // Fraction of training done, rescaled so the ramp ends at endFraction.
  const double done = 1.0 - std::clamp(progressRemaining, 0.0, 1.0);
  if (endFraction <= 0.0 || done >= endFraction) return end;
  return start + done / endFraction * (end - start);
}

double stepsOrFractionRamp(double start, double end, long long steps, double fraction, long long stepsDone,
                           double progressRemaining) {
  if (steps > 0) {
    const double done = std::min(1.0, static_cast<double>(stepsDone) / static_cast<double>(steps));
    return start + done * (end - start);
  }
  return linearInterpolation(start, end, fraction, progressRemaining);
}

}  // namespace dojo::rl
