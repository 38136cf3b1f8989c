#pragma once
// The `trainer:` section of a run: how long to train, how many env copies, evaluation and checkpoints.

#include <string>

#include "core/env/action_discretization.h"
#include "core/env/reward_edits.h"
#include "core/params/param_binding.h"
#include "core/train/curriculum_settings.h"
#include "core/train/observation_settings.h"

namespace dojo::core {

/// Settings of the training loop itself (not of the scene or the learner).
struct TrainerConfig {
  /// Master seed; every env, learner and session stream is derived from it. Range 0..2^62.
  long long seed = 1;
  /// Total env steps to train for, summed over all agents. Range 1..10^12.
  long long steps = 100000;
  /// Parallel copies of the scene (agents of its behaviour). Range 1..1024.
  int nEnvs = 1;
  /// Normalize observations by a running mean/std (SB3 VecNormalize semantics).
  bool normalizeObservation = false;
  /// Scale rewards by the running std of the discounted return (SB3 VecNormalize semantics).
  bool normalizeReward = false;
  /// Normalized observations are clipped to ±clip_obs. Range (0, 10^6].
  double clipObs = 10.0;
  /// Normalized rewards are clipped to ±clip_reward. Range (0, 10^6].
  double clipReward = 10.0;
  /// Generic reward edits: terminal_reward, reward_scale, reward_bound (core/env/reward_edits.h).
  RewardEdits rewardEdits;
  /// Evaluate every this many steps (0: never). Range 0..10^12.
  long long evalEvery = 10000;
  /// Episodes per evaluation. Range 1..10^6.
  int evalEpisodes = 10;
  /// Seed of the evaluation env, the same at every evaluation. Range 0..2^62.
  long long evalSeed = 1000;
  /// Scene parameters evaluations use instead of the training ones: "key=value; key=value" (empty: none).
  std::string evalSet;
  /// Write a checkpoint every this many steps (0: only at the end). Range 0..10^12.
  long long checkpointEvery = 10000;
  /// How many periodic checkpoints to keep (the newest ones; best.ckpt is kept apart). Range 1..10^6.
  int keepCheckpoints = 3;
  /// Report progress every this many steps (0: never). Range 0..10^12.
  long long logEvery = 1000;
  /// Also write a TensorBoard event file (events.out.tfevents.*) in the run folder.
  bool tensorboard = false;
  /// Keep about one training episode per this many episodes of the run as a replay (0: off). Range 0..10^9.
  long long recordEveryN = 0;
  /// Keep each training episode whose return beats every earlier kept-as-best one.
  bool recordBest = true;
  /// Keep each training episode whose return is below every earlier kept-as-worst one.
  bool recordWorst = false;
  /// Keep the most recent training episode (written at checkpoints and at the end).
  bool recordLatest = true;
  /// Keep the first episode of every evaluation.
  bool recordEval = false;
  /// Disk budget of the run's replays folder in MiB. Range [0.01, 10^6].
  double replayBudgetMb = 100.0;
  /// Store the scene's camera images (depth, RGB, mask) at every step of a replay.
  bool recordCameras = true;
  /// Name of the behaviour of a scene run as copies (logs, plots, exports); empty: the default "agent".
  std::string behaviourName;
  /// Discrete pads over the scene's Box actions: discretize_pads, discretize_mode (core/env/action_discretization.h).
  ActionDiscretization actionDiscretization;
  /// The curriculum keys (`curriculum.enabled`, `curriculum.window`, ...; core/train/curriculum_settings.h).
  CurriculumSettings curriculum;
  /// What the learner observes (`observation`, `encoder_file`; core/train/observation_settings.h).
  ObservationSettings observation;

  template <class Binder>
  void describe(Binder& b) {
    constexpr double kMaxSeed = 4611686018427387904.0;  // 2^62
    b.field(seed, {.key = "seed",
                   .label = "Seed",
                   .help = "Master seed from which every random stream of the run is derived.",
                   .min = 0,
                   .max = kMaxSeed,
                   .group = "Run",
                   .when = ApplyWhen::Restart});
    b.field(steps, {.key = "steps",
                    .label = "Total steps",
                    .help = "Env steps to train for, summed over all agents.",
                    .min = 1,
                    .max = 1e12,
                    .unit = "steps",
                    .group = "Run",
                    .when = ApplyWhen::Live});
    b.field(nEnvs, {.key = "n_envs",
                    .label = "Parallel envs",
                    .help = "Number of copies of the scene stepped together.",
                    .min = 1,
                    .max = 1024,
                    .group = "Run",
                    .when = ApplyWhen::Restart});
    b.field(normalizeObservation, {.key = "normalize_observation",
                                   .label = "Normalize observations",
                                   .help = "Normalize observations by a running mean and standard deviation.",
                                   .group = "Normalization",
                                   .when = ApplyWhen::Restart});
    b.field(normalizeReward, {.key = "normalize_reward",
                              .label = "Normalize rewards",
                              .help = "Divide rewards by the running standard deviation of the discounted return.",
                              .group = "Normalization",
                              .when = ApplyWhen::Restart});
    b.field(clipObs, {.key = "clip_obs",
                      .label = "Observation clip",
                      .help = "Normalized observations are clipped to plus or minus this value.",
                      .min = 1e-6,
                      .max = 1e6,
                      .group = "Normalization",
                      .when = ApplyWhen::Restart});
    b.field(clipReward, {.key = "clip_reward",
                         .label = "Reward clip",
                         .help = "Normalized rewards are clipped to plus or minus this value.",
                         .min = 1e-6,
                         .max = 1e6,
                         .group = "Normalization",
                         .when = ApplyWhen::Restart});
    rewardEdits.describe(b);
    b.field(evalEvery, {.key = "eval_every",
                        .label = "Evaluate every",
                        .help = "Steps between evaluations (0 disables evaluation).",
                        .min = 0,
                        .max = 1e12,
                        .unit = "steps",
                        .group = "Evaluation",
                        .when = ApplyWhen::Live});
    b.field(evalEpisodes, {.key = "eval_episodes",
                           .label = "Evaluation episodes",
                           .help = "Episodes run with the deterministic policy per evaluation.",
                           .min = 1,
                           .max = 1e6,
                           .group = "Evaluation",
                           .when = ApplyWhen::Live});
    b.field(evalSeed, {.key = "eval_seed",
                       .label = "Evaluation seed",
                       .help = "Seed of the evaluation env, reused at every evaluation so results are comparable.",
                       .min = 0,
                       .max = kMaxSeed,
                       .group = "Evaluation",
                       .when = ApplyWhen::Live});
    b.field(evalSet, {.key = "eval_set",
                      .label = "Evaluation scene parameters",
                      .help = "Scene parameters evaluations use instead of the training ones, as key=value pairs "
                              "separated by ';' (such as object_split=validation); empty: the training ones.",
                      .group = "Evaluation",
                      .when = ApplyWhen::Live});
    b.field(checkpointEvery, {.key = "checkpoint_every",
                              .label = "Checkpoint every",
                              .help = "Steps between checkpoints (0: only at the end of the run).",
                              .min = 0,
                              .max = 1e12,
                              .unit = "steps",
                              .group = "Checkpoints",
                              .when = ApplyWhen::Live});
    b.field(keepCheckpoints, {.key = "keep_checkpoints",
                              .label = "Keep checkpoints",
                              .help = "Number of newest periodic checkpoints kept on disk.",
                              .min = 1,
                              .max = 1e6,
                              .group = "Checkpoints",
                              .when = ApplyWhen::Live});
    b.field(logEvery, {.key = "log_every",
                       .label = "Progress every",
                       .help = "Steps between progress reports (0 disables them).",
                       .min = 0,
                       .max = 1e12,
                       .unit = "steps",
                       .group = "Run",
                       .when = ApplyWhen::Live});
    b.field(tensorboard, {.key = "tensorboard",
                          .label = "TensorBoard log",
                          .help = "Also write a TensorBoard event file (events.out.tfevents.*) in the run folder: "
                                  "returns, lengths, reward terms, learner statistics, evaluations and events.",
                          .group = "Run",
                          .when = ApplyWhen::Restart});
    b.field(recordEveryN,
            {.key = "record_every_n",
             .label = "Record every N episodes",
             .help = "Keep about one training episode per this many episodes as a replay (0 disables it).",
             .min = 0,
             .max = 1e9,
             .unit = "episodes",
             .group = "Recording",
             .when = ApplyWhen::Live});
    b.field(recordBest, {.key = "record_best",
                         .label = "Record best episodes",
                         .help = "Keep each training episode whose return beats every earlier one as a replay.",
                         .group = "Recording",
                         .when = ApplyWhen::Live});
    b.field(recordWorst, {.key = "record_worst",
                          .label = "Record worst episodes",
                          .help = "Keep each training episode whose return is below every earlier one as a replay.",
                          .group = "Recording",
                          .when = ApplyWhen::Live});
    b.field(recordLatest,
            {.key = "record_latest",
             .label = "Record latest episode",
             .help = "Keep the most recent training episode as a replay, written at checkpoints and at the end.",
             .group = "Recording",
             .when = ApplyWhen::Live});
    b.field(recordEval, {.key = "record_eval",
                         .label = "Record evaluations",
                         .help = "Keep the first episode of every evaluation as a replay.",
                         .group = "Recording",
                         .when = ApplyWhen::Live});
    b.field(replayBudgetMb,
            {.key = "replay_budget_mb",
             .label = "Replay budget",
             .help = "Disk space the replays folder may use; the least valuable files are deleted first.",
             .min = 0.01,
             .max = 1e6,
             .unit = "MiB",
             .group = "Recording",
             .when = ApplyWhen::Live});
    b.field(recordCameras,
            {.key = "record_cameras",
             .label = "Record camera images",
             .help = "Store what the scene's cameras saw (depth, RGB, mask) at every step of a replay; scenes "
                     "without cameras store nothing.",
             .group = "Recording",
             .when = ApplyWhen::Live});
    b.field(behaviourName, {.key = "behaviour_name",
                            .label = "Behaviour name",
                            .help = "Name of the behaviour in logs, plots and exports for a scene run as copies "
                                    "(empty: agent); an ML-Agents config's behaviour name lands here.",
                            .group = "Run",
                            .when = ApplyWhen::Restart});
    actionDiscretization.describe(b);
    curriculum.describe(b);
    observation.describe(b);
  }
};

}  // namespace dojo::core
