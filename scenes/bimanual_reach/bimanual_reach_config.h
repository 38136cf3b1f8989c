#pragma once
// The bimanual reach scene's parameters.

#include <string>
#include <vector>

#include "core/params/param_binding.h"

namespace dojo::scenes {

/// How reach targets are chosen at the start of an episode.
enum class TargetMode {
  Set,     ///< uniformly from the scene file's <hand>_target_* markers (five by default)
  Sampled  ///< uniformly inside the <hand>_sample_area marker
};

/// Parameters of the bimanual reach scene. Defaults follow the thesis (30-step episodes,
/// d_max = 0.65 m, 9 neurons per coordinate) and the issue (±10° per step, 240 Hz physics).
struct BimanualReachConfig {
  /// Scene file (YAML); empty: resources/scenes/bimanual_reach.yaml of this build.
  std::string sceneFile;
  /// Steps after which an episode is truncated, in [1, 10000].
  int maxEpisodeSteps = 30;
  /// Largest joint-angle change per step (an action of ±1), degrees, in [0.1, 90].
  double maxDeltaDeg = 10.0;
  /// Physics steps per action step (at the scene file's time step), in [1, 1000].
  int actionSubsteps = 24;
  /// The episode terminates when the palm is this close to the target, m, in [0, 0.5].
  double tolerance = 0.01;
  /// The reward's maximal distance d_max, m, in [0.01, 10].
  double dMax = 0.65;
  /// How targets are chosen.
  TargetMode targetMode = TargetMode::Set;
  /// Gaussian tuning neurons per target coordinate, in [2, 64]; the observation has 4 + 3·n entries.
  int neuronsPerAxis = 9;
  /// Tuning curve width as a multiple of the spacing between neuron centres, in [0.1, 10].
  double tuningWidth = 1.0;
  /// Start pose of each arm (shoulder pitch, roll, yaw, elbow), degrees.
  std::vector<double> startPoseDeg{-10.0, 10.0, 0.0, 30.0};
  /// Uniform noise added to each start angle, ± degrees, in [0, 20].
  double startNoiseDeg = 1.0;
  /// The hand a single-agent env trains ("left" or "right"); the batch env runs both.
  std::string hand = "right";

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(sceneFile, {.key = "scene_file",
                        .label = "Scene file",
                        .help = "Scene file (YAML) with the table, object, robot and target markers; empty for the "
                                "built-in resources/scenes/bimanual_reach.yaml.",
                        .group = "Scene",
                        .when = ApplyWhen::Restart});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode limit",
                              .help = "Steps after which an episode is truncated (the thesis: 30 movements).",
                              .min = 1,
                              .max = 10000,
                              .unit = "steps",
                              .group = "Task",
                              .when = ApplyWhen::NextEpisode});
    b.field(maxDeltaDeg, {.key = "max_delta",
                          .label = "Largest step",
                          .help = "Joint-angle change of an action of ±1, in degrees.",
                          .min = 0.1,
                          .max = 90.0,
                          .unit = "deg",
                          .group = "Task",
                          .when = ApplyWhen::NextEpisode});
    b.field(actionSubsteps, {.key = "action_substeps",
                             .label = "Physics steps per action",
                             .help = "Physics steps simulated per action step (24 at 240 Hz is 0.1 s).",
                             .min = 1,
                             .max = 1000,
                             .unit = "steps",
                             .group = "Physics",
                             .when = ApplyWhen::NextEpisode});
    b.field(tolerance, {.key = "tolerance",
                        .label = "Reach tolerance",
                        .help = "Palm-to-target distance in m below which the episode ends successfully.",
                        .min = 0.0,
                        .max = 0.5,
                        .unit = "m",
                        .group = "Task",
                        .when = ApplyWhen::NextEpisode});
    b.field(dMax, {.key = "d_max",
                   .label = "Reward distance d_max",
                   .help = "Distance in m at which the reward f(d)²·sgn f(d), f = 1 − 2d/d_max, reaches −1.",
                   .min = 0.01,
                   .max = 10.0,
                   .unit = "m",
                   .group = "Reward",
                   .when = ApplyWhen::NextEpisode});
    b.enumField(targetMode,
                {.key = "target_mode",
                 .label = "Targets",
                 .help = "'set': one of the scene file's target markers; 'sampled': uniform in the "
                         "hand's sample area (the thesis found this much harder).",
                 .group = "Task",
                 .when = ApplyWhen::NextEpisode},
                {{"set", TargetMode::Set}, {"sampled", TargetMode::Sampled}});
    b.field(neuronsPerAxis, {.key = "neurons_per_axis",
                             .label = "Neurons per coordinate",
                             .help = "Gaussian tuning neurons coding each target coordinate (observation 4 + 3·n).",
                             .min = 2,
                             .max = 64,
                             .group = "Observation",
                             .when = ApplyWhen::Restart});
    b.field(tuningWidth, {.key = "tuning_width",
                          .label = "Tuning width",
                          .help = "Standard deviation of each tuning curve, in neuron spacings.",
                          .min = 0.1,
                          .max = 10.0,
                          .group = "Observation",
                          .when = ApplyWhen::NextEpisode});
    b.field(startPoseDeg, {.key = "start_pose",
                           .label = "Start pose",
                           .help = "Shoulder pitch, roll, yaw and elbow at the start of an episode, in degrees.",
                           .min = -180.0,
                           .max = 180.0,
                           .unit = "deg",
                           .group = "Task",
                           .when = ApplyWhen::NextEpisode});
    b.field(startNoiseDeg, {.key = "start_noise",
                            .label = "Start noise",
                            .help = "Uniform noise in ± degrees added to each start angle.",
                            .min = 0.0,
                            .max = 20.0,
                            .unit = "deg",
                            .group = "Task",
                            .when = ApplyWhen::NextEpisode});
    b.field(hand, {.key = "hand",
                   .label = "Hand (single env)",
                   .help = "The hand a single-agent copy trains; sessions with both hands use the batch env.",
                   .group = "Task",
                   .when = ApplyWhen::Restart,
                   .choices = {"left", "right"}});
  }
};

}  // namespace dojo::scenes
