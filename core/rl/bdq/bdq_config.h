#pragma once
// BDQ hyperparameters: the bdq_sb settings of the gripper seed (spec §4), Stable-Baselines key names.

#include <vector>

#include "core/nn/network.h"
#include "core/params/param_binding.h"
#include "core/rl/common/feature_extractor.h"
#include "core/rl/common/off_policy_algorithm.h"

namespace dojo::rl {

/// The TD loss per branch.
enum class BdqLoss {
  Mse,   ///< (Q_d − y)², the paper's and bdq_sb's
  Huber  ///< smooth L1 with threshold 1
};

/// Settings of the Branching Dueling Q-Network; the defaults are the seed's "small" BDQ (spec §4).
struct BdqConfig : OffPolicySettings {
  /// bdq_sb: batch 64, one gradient step per env step, 1000 random steps first.
  BdqConfig() : OffPolicySettings{.learningStarts = 1000, .batchSize = 64, .trainFreq = 1} {}

  /// Adam step size (learning_rate, > 0).
  double learningRate = 1e-4;
  /// Discount factor (gamma, in [0, 1]).
  double gamma = 0.99;
  /// Env steps (summed over agents) between hard target copies (target_update_interval, ≥ 1).
  int targetUpdateInterval = 1000;
  /// Fraction of the run over which ε falls (exploration_fraction, in [0, 1]).
  double explorationFraction = 0.1;
  /// Env steps of the ε ramp; > 0 replaces exploration_fraction (exploration_steps, ≥ 0).
  long long explorationSteps = 0;
  /// ε at the start (exploration_initial_eps).
  double explorationInitialEps = 1.0;
  /// ε after the ramp (exploration_final_eps).
  double explorationFinalEps = 0.1;
  /// Loss per branch (loss).
  BdqLoss loss = BdqLoss::Mse;
  /// Global gradient-norm limit over every part of the network; 0 disables it (max_grad_norm).
  double maxGradNorm = 10.0;
  /// Widths of the shared trunk (shared_arch): small [64, 64], big [512, 256].
  std::vector<int> sharedArch = {64, 64};
  /// Hidden widths of each branch's advantage head (branch_arch): small [32], big [128].
  std::vector<int> branchArch = {32};
  /// Hidden widths of the state-value head (value_arch): small [32], big [128].
  std::vector<int> valueArch = {32};
  /// Hidden activation of every part (activation_fn).
  nn::Activation activationFn = nn::Activation::Relu;
  /// Double-Q target: the online network picks each branch's a′, the target network scores it (double_q).
  bool doubleQ = true;
  /// Proportional prioritized replay (prioritized_replay); off reproduces bdq_sb's effectively uniform replay.
  bool prioritizedReplay = false;
  /// Prioritization exponent α (prioritized_replay_alpha).
  double prioritizedReplayAlpha = 0.6;
  /// Initial importance exponent β (prioritized_replay_beta0).
  double prioritizedReplayBeta0 = 0.4;
  /// Env steps over which β reaches 1; 0 anneals over the whole run (prioritized_replay_beta_steps).
  long long prioritizedReplayBetaSteps = 0;
  /// Added to the TD error for the priority (prioritized_replay_eps).
  double prioritizedReplayEps = 1e-6;
  /// Optional CNN in front of the shared trunk (extractor, conv, features_dim, extra_channels, learner_threads).
  ExtractorSettings features;

  const OffPolicySettings& loopSettings() const { return *this; }

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "Adam step size.",
                           .min = 1e-7,
                           .max = 1.0,
                           .logScale = true,
                           .group = "Optimizer",
                           .when = ApplyWhen::Live});
    describeReplay(b);
    b.field(gamma, {.key = "gamma",
                    .label = "Discount γ",
                    .help = "Discount factor per step.",
                    .min = 0.0,
                    .max = 1.0,
                    .group = "Targets"});
    describeSchedule(b);
    b.field(targetUpdateInterval, {.key = "target_update_interval",
                                   .label = "Target interval",
                                   .help = "Env steps between copies of the network into its target.",
                                   .min = 1,
                                   .max = 1e9,
                                   .unit = "steps",
                                   .group = "Targets",
                                   .when = ApplyWhen::Live});
    b.field(doubleQ, {.key = "double_q",
                      .label = "Double Q",
                      .help = "Each branch's next action is the online network's argmax, scored by the target network.",
                      .group = "Targets"});
    b.field(explorationFraction, {.key = "exploration_fraction",
                                  .label = "ε decay fraction",
                                  .help = "Fraction of the run over which ε falls to its final value.",
                                  .min = 0.0,
                                  .max = 1.0,
                                  .group = "Exploration",
                                  .when = ApplyWhen::Live});
    b.field(explorationSteps, {.key = "exploration_steps",
                               .label = "ε decay steps",
                               .help = "Env steps over which ε falls; 0 uses exploration_fraction of the run.",
                               .min = 0,
                               .max = 1e12,
                               .unit = "steps",
                               .group = "Exploration",
                               .when = ApplyWhen::Live});
    b.field(explorationInitialEps, {.key = "exploration_initial_eps",
                                    .label = "Initial ε",
                                    .help = "Per-branch probability of a random sub-action at the start.",
                                    .min = 0.0,
                                    .max = 1.0,
                                    .group = "Exploration",
                                    .when = ApplyWhen::Live});
    b.field(explorationFinalEps, {.key = "exploration_final_eps",
                                  .label = "Final ε",
                                  .help = "Per-branch probability of a random sub-action after the decay.",
                                  .min = 0.0,
                                  .max = 1.0,
                                  .group = "Exploration",
                                  .when = ApplyWhen::Live});
    b.enumField(loss,
                {.key = "loss",
                 .label = "Loss",
                 .help = "TD loss per branch, averaged over branches and the batch: mse (Q − y)² or huber (smooth "
                         "L1, threshold 1).",
                 .group = "Optimizer",
                 .when = ApplyWhen::Live},
                {{"mse", BdqLoss::Mse}, {"huber", BdqLoss::Huber}});
    b.field(maxGradNorm, {.key = "max_grad_norm",
                          .label = "Max gradient norm",
                          .help = "Global L2 norm the gradient of the whole network is clipped to; 0 disables it.",
                          .min = 0.0,
                          .max = 1e6,
                          .group = "Optimizer",
                          .when = ApplyWhen::Live});
    b.field(sharedArch, {.key = "shared_arch",
                         .label = "Shared layers",
                         .help = "Widths of the shared trunk (small [64, 64], big [512, 256]).",
                         .min = 1,
                         .max = 4096,
                         .group = "Network"});
    b.field(branchArch, {.key = "branch_arch",
                         .label = "Branch layers",
                         .help = "Hidden widths of each action branch's advantage head (small [32], big [128]).",
                         .min = 1,
                         .max = 4096,
                         .group = "Network"});
    b.field(valueArch, {.key = "value_arch",
                        .label = "Value layers",
                        .help = "Hidden widths of the state-value head (small [32], big [128]).",
                        .min = 1,
                        .max = 4096,
                        .group = "Network"});
    b.enumField(activationFn,
                {.key = "activation_fn", .label = "Activation", .help = "Hidden-layer activation.", .group = "Network"},
                nn::activationChoices());
    b.field(prioritizedReplay, {.key = "prioritized_replay",
                                .label = "Prioritized replay",
                                .help = "Sample transitions in proportion to their mean |TD error| over branches.",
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
    b.field(prioritizedReplayBetaSteps, {.key = "prioritized_replay_beta_steps",
                                         .label = "β steps",
                                         .help = "Env steps over which β reaches 1; 0 anneals over the whole run.",
                                         .min = 0,
                                         .max = 1e12,
                                         .unit = "steps",
                                         .group = "Replay"});
    b.field(prioritizedReplayEps, {.key = "prioritized_replay_eps",
                                   .label = "Priority ε",
                                   .help = "Added to the TD error to form the priority.",
                                   .min = 1e-12,
                                   .max = 1e9,
                                   .logScale = true,
                                   .group = "Replay"});
    features.describeExtractor(b);
  }
};

}  // namespace dojo::rl
