#pragma once
// The gripper_grasp scene's parameters (gripper-spec §1–§3), each described once.

#include <string>
#include <vector>

#include "core/params/param_binding.h"
#include "core/sim/grasp_objects.h"
#include "core/sim/stability_bounds.h"

namespace dojo::scenes {

/// Which episode: the full 5-D task or the simplified scripted-descent task (§1.6).
enum class GraspTask { Full, Simplified };
/// The full task's reward (§3): shaped (−200 per step, +100 + 1000·Δz while grasping, 10 000 on
/// success) or sparse (−0.01 per step, +1 on success). The simplified task is always binary.
enum class GraspReward { Shaped, Sparse };
/// The observation tensor (§2): depth (1 channel), depth plus the width pixel (2), RGB-D plus the
/// width pixel (5).
enum class GraspObservation { Depth, DepthWidth, Rgbd };

/// Parameters of the gripper_grasp scene. Defaults are the full task at curriculum level 1 on the
/// floor scene with training objects (the seed's evaluation setting).
struct GripperGraspConfig {
  /// `floor`, `tray` or a scene-file path.
  std::string scene = "floor";
  /// A scene file to use instead of `scene` (empty: none); `robodojo train --scene-file` sets it.
  std::string sceneFile;
  GraspTask task = GraspTask::Full;
  GraspReward reward = GraspReward::Shaped;
  GraspObservation observation = GraspObservation::DepthWidth;
  sim::GraspObjectSet objectSet = sim::GraspObjectSet::Random;
  sim::ObjectSplit objectSplit = sim::ObjectSplit::Train;
  /// Random objects only: draw from these ids (each in the split) instead of the whole split.
  std::vector<int> objectIds;
  /// Objects per episode, in [1, 5] (curriculum: round(3 + 2λ)).
  int objectCount = 5;
  /// Spawn half-width e, m, in [0, 0.2] (curriculum 0.01 → 0.10).
  double extent = 0.10;
  /// Start height h₀ of the base link, m, in [0.1, 0.5] (curriculum 0.15 → 0.25; the simplified
  /// task adds `simplified_height_offset`).
  double startHeight = 0.25;
  /// Base rise while grasping that counts as success, m, in [0.005, 0.3] (curriculum 0.01 → 0.10).
  double liftDist = 0.10;
  /// Simplified task: h₀ − start_height, m, in [0, 0.2] (0.02: the spec's 0.17 → 0.27).
  double simplifiedHeightOffset = 0.02;
  /// Steps after which an episode is truncated, in [1, 10000].
  int maxEpisodeSteps = 150;
  /// Constraint solver iterations, in [1, 1000] (overrides the scene file).
  int solverIterations = 150;
  /// Largest translation per action, m, in [0.001, 0.2].
  double maxTranslation = 0.03;
  /// Largest yaw per action, rad, in [0.001, 1].
  double maxYaw = 0.15;
  /// Physics steps per move (24 at 240 Hz: 0.1 s), in [1, 1000].
  int actionSubsteps = 24;
  /// Physics steps per open or close (0.2 s), in [1, 1000].
  int gripperSubsteps = 48;
  /// Physics steps each object falls alone at reset (0.4 s), in [0, 10000].
  int dropSteps = 96;
  /// Physics steps everything settles before the gripper is added (1 s), in [0, 10000].
  int settleSteps = 240;
  /// A drop or the settle ends early once every object has moved slower than this for
  /// kSettleRestSteps physics steps in a row, m/s; 0 always runs the full steps (the seed), in [0, 1].
  double settleRestSpeed = 0.005;
  /// A grasp is detected when closed with a width above this, m, in [0, 0.05].
  double graspWidth = 0.005;
  /// Simplified: descent per step, m, in [0.001, 0.05].
  double descent = 0.005;
  /// Simplified: the gripper closes once the base is below this height, m, in [−0.2, 0.5].
  double closeHeight = 0.07;
  /// Simplified: lift moves after a grasp, in [1, 100], each `lift_step` m.
  int liftSteps = 10;
  double liftStep = 0.005;
  /// Simplified: a step that descends less than this stalls the episode (failure), m, in [0, 0.01].
  double stallDistance = 0.002;
  /// Resets redrawn when the camera sees no object, in [1, 100].
  int maxResetAttempts = 20;
  /// Render RGB even when the observation is depth only (for the studio's camera dock).
  bool renderRgb = false;

  /// Declares every field's ParamSpec once.
  /// Physics blow-up bounds (unstable_speed, unstable_angular_speed, unstable_distance; core/sim/stability_bounds.h).
  sim::StabilityBounds stability;

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    const auto R = ApplyWhen::Restart;
    const auto E = ApplyWhen::NextEpisode;
    b.field(scene, {.key = "scene",
                    .label = "Scene",
                    .help = "'floor' (plane at z = −0.196), 'tray' (table and tray) or the path of a scene file "
                            "with a wsg50_gripper robot and a camera.",
                    .group = "Scene",
                    .when = R});
    b.field(sceneFile, {.key = "scene_file",
                        .label = "Scene file",
                        .help = "Scene file (YAML) used instead of 'scene' when not empty: static scenery, one "
                                "wsg50_gripper robot and its camera.",
                        .group = "Scene",
                        .when = R});
    b.enumField(task,
                {.key = "task",
                 .label = "Task",
                 .help = "'full': 5-D moves and gripper commands; 'simplified': x, y, yaw with a scripted descent, "
                         "close and lift.",
                 .group = "Task",
                 .when = R},
                {{"full", GraspTask::Full}, {"simplified", GraspTask::Simplified}});
    b.enumField(reward,
                {.key = "reward",
                 .label = "Reward",
                 .help = "Full task: 'shaped' (−200 per step, +100 + 1000·Δz while grasping, 10000 on success) or "
                         "'sparse' (−0.01 per step, +1 on success); the simplified task is binary.",
                 .group = "Reward",
                 .when = R},
                {{"shaped", GraspReward::Shaped}, {"sparse", GraspReward::Sparse}});
    b.enumField(observation,
                {.key = "observation",
                 .label = "Observation",
                 .help = "'depth' (1 × 64 × 64, m), 'depth_width' (plus a channel whose pixel [0, 0] is width/0.1) "
                         "or 'rgbd' (RGB 0–255, depth, width channel).",
                 .group = "Observation",
                 .when = R},
                {{"depth", GraspObservation::Depth},
                 {"depth_width", GraspObservation::DepthWidth},
                 {"rgbd", GraspObservation::Rgbd}});
    b.enumField(objectSet,
                {.key = "object_set",
                 .label = "Objects",
                 .help = "'random': procedural objects of the split; 'blocks': the six wooden blocks.",
                 .group = "Objects",
                 .when = R},
                {{"random", sim::GraspObjectSet::Random}, {"blocks", sim::GraspObjectSet::Blocks}});
    b.enumField(objectSplit,
                {.key = "object_split",
                 .label = "Object split",
                 .help = "Random objects: 'train' (ids 0–699), 'validation' (700–849) or 'test' (850–999).",
                 .group = "Objects",
                 .when = R},
                {{"train", sim::ObjectSplit::Train},
                 {"validation", sim::ObjectSplit::Validation},
                 {"test", sim::ObjectSplit::Test}});
    b.field(objectIds,
            {.key = "object_ids",
             .label = "Object ids",
             .help = "Random objects: draw only these ids (each within the split); empty for the whole split.",
             .min = 0,
             .max = 999,
             .group = "Objects",
             .when = R});
    b.field(objectCount, {.key = "object_count",
                          .label = "Object count",
                          .help = "Objects dropped per episode (curriculum round(3 + 2λ)).",
                          .min = 1,
                          .max = 5,
                          .group = "Curriculum",
                          .when = E});
    b.field(extent, {.key = "extent",
                     .label = "Spawn extent",
                     .help = "Objects spawn uniformly in ±extent m in x and y (curriculum 0.01 → 0.10).",
                     .min = 0.0,
                     .max = 0.2,
                     .unit = "m",
                     .group = "Curriculum",
                     .when = E});
    b.field(startHeight, {.key = "start_height",
                          .label = "Start height h0",
                          .help = "Height of the base link at the start in m (curriculum 0.15 → 0.25; the simplified "
                                  "task adds simplified_height_offset).",
                          .min = 0.1,
                          .max = 0.5,
                          .unit = "m",
                          .group = "Curriculum",
                          .when = E});
    b.field(liftDist, {.key = "lift_dist",
                       .label = "Lift distance",
                       .help = "Full task: the base must rise this far in m while grasping (curriculum 0.01 → 0.10).",
                       .min = 0.005,
                       .max = 0.3,
                       .unit = "m",
                       .group = "Curriculum",
                       .when = E});
    b.field(simplifiedHeightOffset, {.key = "simplified_height_offset",
                                     .label = "Simplified h0 offset",
                                     .help = "Simplified task: start height minus start_height in m (0.02 gives "
                                             "the spec's 0.17 → 0.27).",
                                     .min = 0.0,
                                     .max = 0.2,
                                     .unit = "m",
                                     .group = "Task",
                                     .when = R});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode limit",
                              .help = "Steps after which an episode is truncated (the seed: 150).",
                              .min = 1,
                              .max = 10000,
                              .unit = "steps",
                              .group = "Task",
                              .when = E});
    b.field(solverIterations, {.key = "solver_iterations",
                               .label = "Solver iterations",
                               .help = "Constraint solver iterations per physics step (the seed: 150).",
                               .min = 1,
                               .max = 1000,
                               .group = "Physics",
                               .when = R});
    b.field(maxTranslation, {.key = "max_translation",
                             .label = "Largest move",
                             .help = "Translation of a full action in m (the norm is clipped to it).",
                             .min = 0.001,
                             .max = 0.2,
                             .unit = "m",
                             .group = "Task",
                             .when = R});
    b.field(maxYaw, {.key = "max_yaw",
                     .label = "Largest turn",
                     .help = "Yaw of a full action in rad.",
                     .min = 0.001,
                     .max = 1.0,
                     .unit = "rad",
                     .group = "Task",
                     .when = R});
    b.field(actionSubsteps, {.key = "action_substeps",
                             .label = "Physics steps per move",
                             .help = "Physics steps simulated after a move (24 at 240 Hz is 0.1 s).",
                             .min = 1,
                             .max = 1000,
                             .unit = "steps",
                             .group = "Physics",
                             .when = R});
    b.field(gripperSubsteps, {.key = "gripper_substeps",
                              .label = "Physics steps per grip",
                              .help = "Physics steps simulated after opening or closing (48 is 0.2 s).",
                              .min = 1,
                              .max = 1000,
                              .unit = "steps",
                              .group = "Physics",
                              .when = R});
    b.field(dropSteps, {.key = "drop_steps",
                        .label = "Drop steps",
                        .help = "Physics steps each object falls alone at reset (96 is 0.4 s).",
                        .min = 0,
                        .max = 10000,
                        .unit = "steps",
                        .group = "Physics",
                        .when = R});
    b.field(settleSteps, {.key = "settle_steps",
                          .label = "Settle steps",
                          .help = "Physics steps the objects settle before the gripper is added (240 is 1 s).",
                          .min = 0,
                          .max = 10000,
                          .unit = "steps",
                          .group = "Physics",
                          .when = R});
    b.field(settleRestSpeed,
            {.key = "settle_rest_speed",
             .label = "Rest speed",
             .help = "A drop or the settle at reset ends early once every object has moved slower than "
                     "this for 12 physics steps in a row; 0 always runs drop_steps and settle_steps, "
                     "as the seed.",
             .min = 0.0,
             .max = 1.0,
             .unit = "m/s",
             .group = "Physics",
             .when = R});
    b.field(graspWidth, {.key = "grasp_width",
                         .label = "Grasp width",
                         .help = "A grasp is detected while closed with a finger width above this, in m.",
                         .min = 0.0,
                         .max = 0.05,
                         .unit = "m",
                         .group = "Task",
                         .when = R});
    b.field(descent, {.key = "descent",
                      .label = "Descent",
                      .help = "Simplified task: scripted descent per step in m.",
                      .min = 0.001,
                      .max = 0.05,
                      .unit = "m",
                      .group = "Simplified",
                      .when = R});
    b.field(closeHeight, {.key = "close_height",
                          .label = "Close height",
                          .help = "Simplified task: the gripper closes when the base link is below this height, m.",
                          .min = -0.2,
                          .max = 0.5,
                          .unit = "m",
                          .group = "Simplified",
                          .when = R});
    b.field(liftSteps, {.key = "lift_steps",
                        .label = "Lift moves",
                        .help = "Simplified task: lift moves after a grasp.",
                        .min = 1,
                        .max = 100,
                        .group = "Simplified",
                        .when = R});
    b.field(liftStep, {.key = "lift_step",
                       .label = "Lift move",
                       .help = "Simplified task: rise of each lift move in m.",
                       .min = 0.001,
                       .max = 0.05,
                       .unit = "m",
                       .group = "Simplified",
                       .when = R});
    b.field(stallDistance, {.key = "stall_distance",
                            .label = "Stall distance",
                            .help = "Simplified task: a step descending less than this in m fails the episode.",
                            .min = 0.0,
                            .max = 0.01,
                            .unit = "m",
                            .group = "Simplified",
                            .when = R});
    b.field(maxResetAttempts, {.key = "max_reset_attempts",
                               .label = "Reset attempts",
                               .help = "Times a reset is redrawn when the camera sees no object.",
                               .min = 1,
                               .max = 100,
                               .group = "Objects",
                               .when = R});
    b.field(renderRgb, {.key = "render_rgb",
                        .label = "Render RGB",
                        .help = "Render the camera's RGB image even for depth observations (for the camera dock).",
                        .group = "Observation",
                        .when = R});
    stability.describe(b);
  }
};

}  // namespace dojo::scenes
