#pragma once
// PPO hyperparameters, with SB3's key names, declared once for YAML, CLI and GUI.

#include <vector>

#include "core/nn/network.h"
#include "core/params/param_binding.h"
#include "core/rl/common/schedules.h"

namespace dojo::rl {

/// The hyperparameters of PpoAlgorithm; defaults are SB3's PPO defaults.
struct PpoConfig {
  /// Adam step size at the start of training (the schedule scales it), in (0, 1].
  double learningRate = 3e-4;
  /// Learning-rate schedule: constant, or linear decay to lr_floor over the run.
  ScheduleKind lrSchedule = ScheduleKind::Constant;
  /// Value a linear learning-rate schedule ends at, in [0, 1] (SB3: 0; ML-Agents: 1e-10).
  double lrFloor = 0.0;
  /// Steps per agent per rollout; a rollout holds n_steps · n_envs samples.
  int nSteps = 2048;
  /// Samples per minibatch, ≥ 1 (the last minibatch is smaller if it does not divide the rollout).
  int batchSize = 64;
  /// Passes over the rollout per update, ≥ 1.
  int nEpochs = 10;
  /// Discount factor γ ∈ [0, 1].
  double gamma = 0.99;
  /// GAE λ ∈ [0, 1]: 0 is one-step TD, 1 is Monte-Carlo.
  double gaeLambda = 0.95;
  /// Clipping ε of the probability ratio, > 0 (the schedule scales it).
  double clipRange = 0.2;
  /// Clip-range schedule: constant, or linear decay to clip_range_floor over the run.
  ScheduleKind clipRangeSchedule = ScheduleKind::Constant;
  /// Value a linear clip-range schedule ends at, in [0, 10] (SB3: 0; ML-Agents: 0.1).
  double clipRangeFloor = 0.0;
  /// Clipping of the value change around the rollout's values, in return units; 0 disables it.
  double clipRangeVf = 0.0;
  /// Normalize advantages per minibatch to zero mean, unit standard deviation.
  bool normalizeAdvantage = true;
  /// Weight of the entropy bonus, ≥ 0 (the schedule scales it).
  double entCoef = 0.0;
  /// Entropy-coefficient schedule: constant, or linear decay to ent_coef_floor over the run (ML-Agents' beta_schedule).
  ScheduleKind entCoefSchedule = ScheduleKind::Constant;
  /// Value a linear entropy-coefficient schedule ends at, in [0, 1] (ML-Agents: 1e-5).
  double entCoefFloor = 0.0;
  /// Weight of the value loss, ≥ 0.
  double vfCoef = 0.5;
  /// Maximum global L2 norm of the gradient; 0 disables clipping.
  double maxGradNorm = 0.5;
  /// Stop the update's epochs early once the approximate KL exceeds 1.5 · target_kl; 0 disables.
  double targetKl = 0.0;
  /// Hidden layer widths of the policy network.
  std::vector<int> netArchPi = {64, 64};
  /// Hidden layer widths of the value network.
  std::vector<int> netArchVf = {64, 64};
  /// Hidden activation of both networks: tanh, relu or swish (x·σ(x), ML-Agents').
  nn::Activation activationFn = nn::Activation::Tanh;
  /// Orthogonal initialization (gains √2 hidden, 0.01 policy output, 1 value output) instead of PyTorch's default.
  bool orthoInit = true;
  /// ML-Agents' initialization instead (overrides ortho_init): Kaiming-normal weights N(0, 1/fan_in) in hidden
  /// layers, × 0.2 on a Gaussian policy head (× 0.1 on logits), Xavier-uniform value head, zero biases.
  bool mlagentsInit = false;
  /// Initial log σ of the Gaussian policy (Box actions).
  double logStdInit = 0.0;

  template <class B>
  void describe(B& b) {
    using core::ApplyWhen;
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "Adam step size at the start of training; the schedule scales it.",
                           .min = 1e-7,
                           .max = 1.0,
                           .logScale = true,
                           .group = "Optimizer",
                           .when = ApplyWhen::Live});
    b.enumField(lrSchedule,
                {.key = "lr_schedule",
                 .label = "Learning-rate schedule",
                 .help = "constant, or linear decay from learning_rate to lr_floor over the run.",
                 .group = "Optimizer",
                 .when = ApplyWhen::Live},
                scheduleKindNames());
    b.field(lrFloor, {.key = "lr_floor",
                      .label = "Learning-rate floor",
                      .help = "Learning rate a linear schedule reaches at the end of the run (ML-Agents: 1e-10).",
                      .min = 0.0,
                      .max = 1.0,
                      .group = "Optimizer",
                      .when = ApplyWhen::Live});
    b.field(nSteps, {.key = "n_steps",
                     .label = "Rollout steps",
                     .help = "Steps per agent collected before each update; a rollout holds n_steps x n_envs samples.",
                     .min = 1,
                     .max = 1e6,
                     .unit = "steps",
                     .group = "Rollout"});
    b.field(batchSize, {.key = "batch_size",
                        .label = "Minibatch size",
                        .help = "Samples per gradient step; best a divisor of n_steps x n_envs.",
                        .min = 1,
                        .max = 1e7,
                        .unit = "samples",
                        .group = "Optimizer"});
    b.field(nEpochs, {.key = "n_epochs",
                      .label = "Epochs",
                      .help = "Passes over each rollout per update.",
                      .min = 1,
                      .max = 1000,
                      .group = "Optimizer",
                      .when = ApplyWhen::Live});
    b.field(gamma, {.key = "gamma",
                    .label = "Discount",
                    .help = "Discount factor per step, in [0, 1].",
                    .min = 0.0,
                    .max = 1.0,
                    .step = 0.001,
                    .group = "Returns"});
    b.field(gaeLambda, {.key = "gae_lambda",
                        .label = "GAE lambda",
                        .help = "Bias/variance trade-off of advantages, in [0, 1]: 0 is one-step TD, 1 Monte-Carlo.",
                        .min = 0.0,
                        .max = 1.0,
                        .step = 0.01,
                        .group = "Returns",
                        .when = ApplyWhen::Live});
    b.field(clipRange, {.key = "clip_range",
                        .label = "Clip range",
                        .help = "Clipping epsilon of the probability ratio (dimensionless, typically 0.1-0.3).",
                        .min = 1e-6,
                        .max = 10.0,
                        .step = 0.01,
                        .group = "Loss",
                        .when = ApplyWhen::Live});
    b.enumField(clipRangeSchedule,
                {.key = "clip_range_schedule",
                 .label = "Clip-range schedule",
                 .help = "constant, or linear decay from clip_range to clip_range_floor over the run.",
                 .group = "Loss",
                 .when = ApplyWhen::Live},
                scheduleKindNames());
    b.field(clipRangeFloor, {.key = "clip_range_floor",
                             .label = "Clip-range floor",
                             .help = "Clip range a linear schedule reaches at the end of the run (ML-Agents: 0.1).",
                             .min = 0.0,
                             .max = 10.0,
                             .step = 0.01,
                             .group = "Loss",
                             .when = ApplyWhen::Live});
    b.field(clipRangeVf, {.key = "clip_range_vf",
                          .label = "Value clip range",
                          .help = "Maximum change of the value prediction per update, in return units; 0 disables it.",
                          .min = 0.0,
                          .max = 1e6,
                          .group = "Loss"});
    b.field(normalizeAdvantage, {.key = "normalize_advantage",
                                 .label = "Normalize advantages",
                                 .help = "Normalize advantages per minibatch to zero mean and unit variance.",
                                 .group = "Loss",
                                 .when = ApplyWhen::Live});
    b.field(entCoef, {.key = "ent_coef",
                      .label = "Entropy coefficient",
                      .help = "Weight of the entropy bonus in the loss (0 to 1, typically 0-0.01); the schedule "
                              "scales it.",
                      .min = 0.0,
                      .max = 1.0,
                      .step = 0.001,
                      .group = "Loss",
                      .when = ApplyWhen::Live});
    b.enumField(entCoefSchedule,
                {.key = "ent_coef_schedule",
                 .label = "Entropy schedule",
                 .help = "constant, or linear decay from ent_coef to ent_coef_floor over the run (ML-Agents' "
                         "beta_schedule).",
                 .group = "Loss",
                 .when = ApplyWhen::Live},
                scheduleKindNames());
    b.field(entCoefFloor, {.key = "ent_coef_floor",
                           .label = "Entropy floor",
                           .help = "Entropy coefficient a linear schedule reaches at the end of the run (ML-Agents: "
                                   "1e-5).",
                           .min = 0.0,
                           .max = 1.0,
                           .step = 1e-5,
                           .group = "Loss",
                           .when = ApplyWhen::Live});
    b.field(vfCoef, {.key = "vf_coef",
                     .label = "Value coefficient",
                     .help = "Weight of the value loss in the total loss.",
                     .min = 0.0,
                     .max = 100.0,
                     .step = 0.05,
                     .group = "Loss",
                     .when = ApplyWhen::Live});
    b.field(maxGradNorm, {.key = "max_grad_norm",
                          .label = "Max gradient norm",
                          .help = "Global L2 norm the gradient is clipped to; 0 disables clipping.",
                          .min = 0.0,
                          .max = 1e6,
                          .step = 0.1,
                          .group = "Optimizer",
                          .when = ApplyWhen::Live});
    b.field(targetKl, {.key = "target_kl",
                       .label = "Target KL",
                       .help = "Stops an update's epochs once the approximate KL divergence exceeds 1.5 x target_kl, "
                               "in nats; 0 disables it.",
                       .min = 0.0,
                       .max = 10.0,
                       .step = 0.005,
                       .group = "Optimizer",
                       .when = ApplyWhen::Live});
    b.field(netArchPi, {.key = "net_arch_pi",
                        .label = "Policy layers",
                        .help = "Hidden layer widths of the policy network, e.g. [64, 64].",
                        .min = 1,
                        .max = 4096,
                        .group = "Network"});
    b.field(netArchVf, {.key = "net_arch_vf",
                        .label = "Value layers",
                        .help = "Hidden layer widths of the value network, e.g. [64, 64].",
                        .min = 1,
                        .max = 4096,
                        .group = "Network"});
    b.enumField(activationFn,
                {.key = "activation_fn",
                 .label = "Activation",
                 .help = "Hidden-layer activation of both networks: tanh, relu or swish (x times sigmoid(x), "
                         "ML-Agents').",
                 .group = "Network"},
                nn::activationChoices({nn::Activation::Tanh, nn::Activation::Relu, nn::Activation::Swish}));
    b.field(orthoInit, {.key = "ortho_init",
                        .label = "Orthogonal init",
                        .help = "Orthogonal weights (gain sqrt 2 hidden, 0.01 policy head, 1 value head) instead of "
                                "PyTorch's default uniform init.",
                        .group = "Network"});
    b.field(mlagentsInit, {.key = "mlagents_init",
                           .label = "ML-Agents init",
                           .help = "ML-Agents' initialization, overriding ortho_init: Kaiming-normal hidden weights "
                                   "(std 1/sqrt(fan_in)), policy head x 0.2 (logits x 0.1), Xavier-uniform value head, "
                                   "zero biases.",
                           .group = "Network"});
    b.field(logStdInit, {.key = "log_std_init",
                         .label = "Initial log std",
                         .help = "Initial log standard deviation of the Gaussian policy for Box actions, in log "
                                 "action units.",
                         .min = -20.0,
                         .max = 5.0,
                         .step = 0.1,
                         .group = "Network"});
  }
};

}  // namespace dojo::rl
