#pragma once
// The run's generic reward edits (a terminal penalty, scaling and a bound), declared once as ParamSpecs.

#include "core/params/param_binding.h"

namespace dojo::core {

/// Scene-free changes to the reward a learner sees, applied by RewardEditEnv. The defaults change
/// nothing. Order per step: r + terminal_reward on a terminating step, then × reward_scale, then
/// clipped to ±reward_bound.
struct RewardEdits {
  /// Added to the reward of a step that ends its episode in a terminal state (not of a time-limit
  /// truncation); it becomes the reward term `terminal` with this weight (terminal_reward, any sign).
  double terminalReward = 0.0;
  /// Factor on the learner's reward, e.g. 1/140 maps LunarLander's ±100 into [−1, 1] (reward_scale, > 0).
  double rewardScale = 1.0;
  /// After scaling, the learner's reward is clipped to ±reward_bound; 0 leaves it unbounded (reward_bound, ≥ 0).
  double rewardBound = 0.0;

  /// Whether any edit changes something.
  bool active() const { return terminalReward != 0.0 || rewardScale != 1.0 || rewardBound > 0.0; }

  template <class Binder>
  void describe(Binder& b) {
    b.field(terminalReward,
            {.key = "terminal_reward",
             .label = "Terminal reward",
             .help = "Added to the reward of a step that ends its episode in a terminal state (a crash), "
                     "not a time-limit truncation; logged as the reward term 'terminal'.",
             .min = -1e6,
             .max = 1e6,
             .group = "Reward edits",
             .when = ApplyWhen::Restart});
    b.field(rewardScale, {.key = "reward_scale",
                          .label = "Reward scale",
                          .help = "Factor on the reward the learner sees (metrics keep the scene's reward).",
                          .min = 1e-9,
                          .max = 1e9,
                          .logScale = true,
                          .group = "Reward edits",
                          .when = ApplyWhen::Restart});
    b.field(rewardBound, {.key = "reward_bound",
                          .label = "Reward bound",
                          .help = "The scaled reward the learner sees is clipped to ±this value; 0: no bound.",
                          .min = 0.0,
                          .max = 1e9,
                          .group = "Reward edits",
                          .when = ApplyWhen::Restart});
  }
};

}  // namespace dojo::core
