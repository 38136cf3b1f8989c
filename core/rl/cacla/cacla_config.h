#pragma once
// CACLA hyperparameters, declared once for YAML, CLI and GUI. Defaults are those of the bimanual
// reaching thesis (α = β = γ = 0.1, 20 hidden units, σ = 0.25 decaying by 0.99 per episode, the
// reward rule for the first 50 episodes).

#include <string>
#include <utility>
#include <vector>

#include "core/params/param_binding.h"
#include "core/rl/common/online_algorithm.h"

namespace dojo::rl {

/// Which actor-update rule CaclaAlgorithm uses after the reward-rule episodes.
enum class CaclaVariant {
  /// One actor update towards the explored action whenever δ > 0 (van Hasselt & Wiering 2007).
  Cacla,
  /// ⌈δ / √var⌉ actor updates when δ > 0, var a running average of δ² (Var-CACLA, same paper).
  VarCacla
};

/// The names of CaclaVariant for the `variant` parameter.
inline const std::vector<std::pair<std::string, CaclaVariant>>& caclaVariantChoices() {
  static const std::vector<std::pair<std::string, CaclaVariant>> choices = {{"cacla", CaclaVariant::Cacla},
                                                                            {"var_cacla", CaclaVariant::VarCacla}};
  return choices;
}

/// The hyperparameters of CaclaAlgorithm.
struct CaclaConfig {
  /// Critic SGD step size α on ½·δ², in (0, 10].
  double alpha = 0.1;
  /// Actor SGD step size β on ½·‖Ac(s) − a‖², in (0, 10].
  double beta = 0.1;
  /// Discount factor γ ∈ [0, 1].
  double gamma = 0.1;
  /// Exploration standard deviation σ at the start, in action units, ≥ 0.
  double sigma = 0.25;
  /// Factor σ is multiplied by after every finished episode (exploration degradation), in (0, 1].
  double sigmaDecay = 0.99;
  /// Floor the decaying σ never goes below, in action units, ≥ 0.
  double sigmaMin = 0.0;
  /// Episodes (counted over all agents) during which the actor learns when r(t+1) > r(t) instead of δ > 0, ≥ 0.
  int rewardRuleEpisodes = 50;
  /// Actor-update rule after the reward-rule episodes.
  CaclaVariant variant = CaclaVariant::Cacla;
  /// Var-CACLA: rate of the running average of δ², in (0, 1].
  double varBeta = 0.001;
  /// Var-CACLA: most actor updates per transition, ≥ 1.
  int maxActorUpdates = 100;
  /// Hidden units of the one hidden layer of the actor and of the critic, ≥ 1.
  int hiddenUnits = 20;
  /// Env steps per agent (observe() calls) summarized in one train.csv row, ≥ 1.
  int logInterval = 30;

  template <class B>
  void describe(B& b) {
    using core::ApplyWhen;
    b.field(alpha, {.key = "alpha",
                    .label = "Critic learning rate",
                    .help = "SGD step size alpha of the critic on the squared TD error.",
                    .min = 1e-6,
                    .max = 10.0,
                    .logScale = true,
                    .group = "Learning",
                    .when = ApplyWhen::Live});
    b.field(beta, {.key = "beta",
                   .label = "Actor learning rate",
                   .help = "SGD step size beta of the actor towards the explored action.",
                   .min = 1e-6,
                   .max = 10.0,
                   .logScale = true,
                   .group = "Learning",
                   .when = ApplyWhen::Live});
    b.field(gamma, {.key = "gamma",
                    .label = "Discount",
                    .help = "Discount factor gamma per step of the TD error, in [0, 1].",
                    .min = 0.0,
                    .max = 1.0,
                    .step = 0.01,
                    .group = "Learning",
                    .when = ApplyWhen::Live});
    b.field(sigma, {.key = "sigma",
                    .label = "Exploration sigma",
                    .help = "Standard deviation of the Gaussian exploration noise added to the actor output, in "
                            "action units; an edit restarts the decay from the new value.",
                    .min = 0.0,
                    .max = 10.0,
                    .step = 0.01,
                    .group = "Exploration",
                    .when = ApplyWhen::Live});
    b.field(sigmaDecay, {.key = "sigma_decay",
                         .label = "Exploration degradation",
                         .help = "Factor sigma is multiplied by after every finished episode; 1 keeps it constant.",
                         .min = 1e-6,
                         .max = 1.0,
                         .step = 0.001,
                         .group = "Exploration",
                         .when = ApplyWhen::Live});
    b.field(sigmaMin, {.key = "sigma_min",
                       .label = "Minimum sigma",
                       .help = "Floor of the decaying exploration sigma, in action units.",
                       .min = 0.0,
                       .max = 10.0,
                       .step = 0.01,
                       .group = "Exploration",
                       .when = ApplyWhen::Live});
    b.field(rewardRuleEpisodes, {.key = "reward_rule_episodes",
                                 .label = "Reward-rule episodes",
                                 .help = "First episodes in which the actor learns when the reward rose "
                                         "(r(t+1) > r(t)) instead of when the TD error is positive.",
                                 .min = 0,
                                 .max = 1e9,
                                 .unit = "episodes",
                                 .group = "Learning",
                                 .when = ApplyWhen::Live});
    b.enumField(variant,
                {.key = "variant",
                 .label = "Variant",
                 .help = "cacla: one actor update when the TD error is positive; var_cacla: "
                         "ceil(delta / sqrt(var)) updates, var a running mean of delta squared.",
                 .group = "Learning",
                 .when = ApplyWhen::Live},
                caclaVariantChoices());
    b.field(varBeta, {.key = "var_beta",
                      .label = "Variance rate",
                      .help = "Var-CACLA: rate of the running average of the squared TD error, in (0, 1].",
                      .min = 1e-9,
                      .max = 1.0,
                      .logScale = true,
                      .group = "Learning",
                      .when = ApplyWhen::Live});
    b.field(maxActorUpdates, {.key = "max_actor_updates",
                              .label = "Max actor updates",
                              .help = "Var-CACLA: most actor updates for one transition.",
                              .min = 1,
                              .max = 10000,
                              .unit = "updates",
                              .group = "Learning",
                              .when = ApplyWhen::Live});
    b.field(hiddenUnits, {.key = "hidden_units",
                          .label = "Hidden units",
                          .help = "Units of the single tanh hidden layer of the actor and of the critic.",
                          .min = 1,
                          .max = 4096,
                          .unit = "units",
                          .group = "Network"});
    describeLogInterval(b, logInterval);
  }
};

}  // namespace dojo::rl
