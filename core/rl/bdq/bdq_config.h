#pragma once
// BDQ hyperparameters: the bdq_sb settings of the gripper seed (spec §4), Stable-Baselines key names.

#include <vector>

#include "core/nn/network.h"
#include "core/params/param_binding.h"
#include "core/rl/common/feature_extractor.h"
#include "core/rl/common/q_learning_settings.h"

namespace dojo::rl {

/// The TD loss per branch.
enum class BdqLoss {
  Mse,   ///< (Q_d − y)², the paper's and bdq_sb's
  Huber  ///< smooth L1 with threshold 1
};

/// Settings of the Branching Dueling Q-Network; the defaults are the seed's "small" BDQ (spec §4).
/// The keys every Q-learner shares are QLearningSettings'.
struct BdqConfig : QLearningSettings {
  /// bdq_sb: batch 64, one gradient step per env step, 1000 random steps first, a target copy every
  /// 1000 env steps, final ε 0.1, Double-Q targets.
  BdqConfig() : QLearningSettings({.learningStarts = 1000, .batchSize = 64, .trainFreq = 1}, 1000, 0.1) {
    doubleQ = true;
  }

  /// Loss per branch (loss).
  BdqLoss loss = BdqLoss::Mse;
  /// Widths of the shared trunk (shared_arch): small [64, 64], big [512, 256].
  std::vector<int> sharedArch = {64, 64};
  /// Hidden widths of each branch's advantage head (branch_arch): small [32], big [128].
  std::vector<int> branchArch = {32};
  /// Hidden widths of the state-value head (value_arch): small [32], big [128].
  std::vector<int> valueArch = {32};
  /// Hidden activation of every part (activation_fn).
  nn::Activation activationFn = nn::Activation::Relu;
  /// Env steps over which β reaches 1; 0 anneals over the whole run (prioritized_replay_beta_steps).
  long long prioritizedReplayBetaSteps = 0;
  /// Optional CNN in front of the shared trunk (extractor, conv, features_dim, extra_channels, learner_threads).
  ExtractorSettings features;

  const OffPolicySettings& loopSettings() const { return *this; }

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    describeLearningRate(b);
    describeReplay(b);
    describeGamma(b);
    describeSchedule(b);
    describeTargetInterval(b);
    describeDoubleQ(b);
    describeExploration(b);
    b.enumField(loss,
                {.key = "loss",
                 .label = "Loss",
                 .help = "TD loss per branch, averaged over branches and the batch: mse (Q − y)² or huber (smooth "
                         "L1, threshold 1).",
                 .group = "Optimizer",
                 .when = ApplyWhen::Live},
                {{"mse", BdqLoss::Mse}, {"huber", BdqLoss::Huber}});
    describeGradientClip(b);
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
    describePrioritizedReplay(b);
    b.field(prioritizedReplayBetaSteps, {.key = "prioritized_replay_beta_steps",
                                         .label = "β steps",
                                         .help = "Env steps over which β reaches 1; 0 anneals over the whole run.",
                                         .min = 0,
                                         .max = 1e12,
                                         .unit = "steps",
                                         .group = "Replay"});
    features.describeExtractor(b);
  }
};

}  // namespace dojo::rl
