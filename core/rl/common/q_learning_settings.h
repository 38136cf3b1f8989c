#pragma once
// The settings every Q-learner shares (DQN, BDQ): step size, discount, target copies, the linear ε
// ramp, gradient clipping and proportional prioritized replay, declared once with their
// Stable-Baselines key names. Also the ε / target-clock state both save after their networks.

#include <cstdint>
#include <memory>

#include "core/base/binary_io.h"
#include "core/params/param_binding.h"
#include "core/rl/common/off_policy_algorithm.h"

namespace dojo::rl {

/// A Q-learner's config derives from this and calls the describe helpers where the keys belong in
/// its own list; each learner keeps its own defaults through the constructor.
struct QLearningSettings : OffPolicySettings {
  QLearningSettings(const OffPolicySettings& loop, int targetInterval, double finalEps)
      : OffPolicySettings(loop), targetUpdateInterval(targetInterval), explorationFinalEps(finalEps) {}

  /// Optimizer step size (learning_rate, > 0).
  double learningRate = 1e-4;
  /// Discount factor (gamma, in [0, 1]).
  double gamma = 0.99;
  /// Env steps (summed over agents) between target-network updates (target_update_interval, ≥ 1).
  int targetUpdateInterval;
  /// Use Double-Q targets: the online network picks a′, the target network scores it (double_q).
  bool doubleQ = false;
  /// Fraction of the run over which ε falls from its initial to its final value (exploration_fraction, in [0, 1]).
  double explorationFraction = 0.1;
  /// Env steps over which ε falls to its final value; when > 0 it replaces exploration_fraction, so
  /// the ramp does not depend on the run length (exploration_steps, ≥ 0).
  long long explorationSteps = 0;
  /// ε at the start (exploration_initial_eps, in [0, 1]).
  double explorationInitialEps = 1.0;
  /// ε after the decay (exploration_final_eps, in [0, 1]).
  double explorationFinalEps;
  /// Global gradient-norm limit; 0 disables clipping (max_grad_norm, ≥ 0).
  double maxGradNorm = 10.0;
  /// Sample transitions in proportion to their TD error (prioritized_replay).
  bool prioritizedReplay = false;
  /// Prioritization exponent α (prioritized_replay_alpha, in [0, 1]).
  double prioritizedReplayAlpha = 0.6;
  /// Initial importance exponent β, annealed linearly to 1 (prioritized_replay_beta0, in [0, 1]).
  double prioritizedReplayBeta0 = 0.4;
  /// Added to |TD error| for the priority (prioritized_replay_eps, > 0).
  double prioritizedReplayEps = 1e-6;

  /// learning_rate (group "Optimizer", live).
  template <class Binder>
  void describeLearningRate(Binder& b) {
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "Optimizer step size.",
                           .min = 1e-7,
                           .max = 1.0,
                           .logScale = true,
                           .group = "Optimizer",
                           .when = core::ApplyWhen::Live});
  }

  /// gamma (group "Targets").
  template <class Binder>
  void describeGamma(Binder& b) {
    b.field(gamma, {.key = "gamma",
                    .label = "Discount γ",
                    .help = "Discount factor per step.",
                    .min = 0.0,
                    .max = 1.0,
                    .group = "Targets"});
  }

  /// target_update_interval (group "Targets", live).
  template <class Binder>
  void describeTargetInterval(Binder& b) {
    b.field(targetUpdateInterval, {.key = "target_update_interval",
                                   .label = "Target interval",
                                   .help = "Env steps between target-network updates.",
                                   .min = 1,
                                   .max = 1e9,
                                   .unit = "steps",
                                   .group = "Targets",
                                   .when = core::ApplyWhen::Live});
  }

  /// double_q (group "Targets").
  template <class Binder>
  void describeDoubleQ(Binder& b) {
    b.field(doubleQ, {.key = "double_q",
                      .label = "Double Q",
                      .help = "The online network picks the next action (per branch for BDQ) and the target network "
                              "scores it.",
                      .group = "Targets"});
  }

  /// The ε ramp: exploration_fraction, exploration_steps, exploration_initial_eps, exploration_final_eps
  /// (group "Exploration", live).
  template <class Binder>
  void describeExploration(Binder& b) {
    using core::ApplyWhen;
    b.field(explorationFraction, {.key = "exploration_fraction",
                                  .label = "ε decay fraction",
                                  .help = "Fraction of the run over which ε falls to its final value.",
                                  .min = 0.0,
                                  .max = 1.0,
                                  .group = "Exploration",
                                  .when = ApplyWhen::Live});
    b.field(explorationSteps, {.key = "exploration_steps",
                               .label = "ε decay steps",
                               .help = "Env steps over which ε falls to its final value; 0 uses exploration_fraction "
                                       "of the run instead.",
                               .min = 0,
                               .max = 1e12,
                               .unit = "steps",
                               .group = "Exploration",
                               .when = ApplyWhen::Live});
    b.field(explorationInitialEps, {.key = "exploration_initial_eps",
                                    .label = "Initial ε",
                                    .help = "Probability of a random action (per branch for BDQ) at the start.",
                                    .min = 0.0,
                                    .max = 1.0,
                                    .group = "Exploration",
                                    .when = ApplyWhen::Live});
    b.field(explorationFinalEps, {.key = "exploration_final_eps",
                                  .label = "Final ε",
                                  .help = "Probability of a random action (per branch for BDQ) after the decay.",
                                  .min = 0.0,
                                  .max = 1.0,
                                  .group = "Exploration",
                                  .when = ApplyWhen::Live});
  }

  /// max_grad_norm (group "Optimizer", live).
  template <class Binder>
  void describeGradientClip(Binder& b) {
    b.field(maxGradNorm, {.key = "max_grad_norm",
                          .label = "Max gradient norm",
                          .help = "Global L2 norm the gradient of the whole network is clipped to; 0 disables it.",
                          .min = 0.0,
                          .max = 1e6,
                          .group = "Optimizer",
                          .when = core::ApplyWhen::Live});
  }

  /// prioritized_replay, prioritized_replay_alpha, prioritized_replay_beta0, prioritized_replay_eps
  /// (group "Replay").
  template <class Binder>
  void describePrioritizedReplay(Binder& b) {
    b.field(prioritizedReplay, {.key = "prioritized_replay",
                                .label = "Prioritized replay",
                                .help = "Sample transitions in proportion to their TD error (Schaul et al. 2016; "
                                        "BDQ: the mean |TD error| over branches).",
                                .group = "Replay"});
    b.field(prioritizedReplayAlpha, {.key = "prioritized_replay_alpha",
                                     .label = "Priority α",
                                     .help = "Prioritization exponent; 0 is uniform sampling.",
                                     .min = 0.0,
                                     .max = 1.0,
                                     .group = "Replay"});
    b.field(prioritizedReplayBeta0, {.key = "prioritized_replay_beta0",
                                     .label = "Initial β",
                                     .help = "Importance-sampling exponent at the start, annealed to 1.",
                                     .min = 0.0,
                                     .max = 1.0,
                                     .group = "Replay"});
    b.field(prioritizedReplayEps, {.key = "prioritized_replay_eps",
                                   .label = "Priority ε",
                                   .help = "Added to the absolute TD error to form the priority.",
                                   .min = 1e-12,
                                   .max = 1.0,
                                   .logScale = true,
                                   .group = "Replay"});
  }
};

/// ε and the env steps since the last target update: what a Q-learner saves after its networks.
struct QExplorationState {
  double explorationRate = 1.0;
  long long stepsSinceTargetUpdate = 0;

  /// Moves ε along the settings' ramp for this step and counts `numAgents` env steps toward the
  /// next target update; true when the target is due (the count restarts).
  bool advance(const QLearningSettings& settings, const TrainingProgress& progress, int numAgents);

  void save(core::BinaryWriter& out) const;
  /// Reads save() output; a rate outside [0, 1] or a negative count is corrupt (`learner` names it).
  void load(core::BinaryReader& in, const char* learner);
};

/// The learner's replay buffer: proportional prioritized when prioritized_replay is on, else
/// uniform; pixel observations are stored as bytes. `actionSize` values per stored action.
std::unique_ptr<ReplayBuffer> makeQReplayBuffer(const QLearningSettings& settings, const BehaviourInfo& behaviour,
                                                int actionSize);

}  // namespace dojo::rl
