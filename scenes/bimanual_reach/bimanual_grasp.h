#pragma once
// The scripted grasp of the thesis's grasping module: reach both palms to opposite sides of an
// object with the trained reach policies, squeeze with bounded force, lift slowly, hold.

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/params/param_binding.h"
#include "scenes/bimanual_reach/arm_reach_task.h"
#include "scenes/bimanual_reach/bimanual_world.h"

namespace dojo::scenes {

/// A trained reach policy of one hand: writes a 4-action in [−1, 1] for a 31-observation.
using ReachPolicy = std::function<void(const Eigen::VectorXf& observation, Eigen::VectorXf& action)>;

/// The grasp script's parameters.
struct GraspConfig {
  /// Gap between each palm and the object's face when the reach ends, m, in [0, 0.2].
  double approachGap = 0.03;
  /// How far behind the object's faces the squeezing palms aim, m, in [0, 0.1].
  double squeezeDepth = 0.03;
  /// Motor torque limit while squeezing, lifting and holding, N·m, in [0.01, 100] (bounds the grip).
  double squeezeTorque = 4.0;
  /// Height the palms lift the object by, m, in [0, 0.3].
  double liftHeight = 0.08;
  /// Lifting speed, m/s, in [0.001, 1].
  double liftSpeed = 0.05;
  /// How long the lifted object must stay up, s, in [0, 60].
  double holdTime = 2.0;
  /// The object counts as lifted this high above its rest height, m, in [0, 0.3].
  double successHeight = 0.05;
  /// Policy steps allowed for the learned reach, in [0, 1000].
  int reachSteps = 30;
  /// Control steps of the scripted correction after the learned reach, in [0, 1000].
  int correctionSteps = 20;

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(approachGap, {.key = "approach_gap",
                          .label = "Approach gap",
                          .help = "Palm-to-face gap after reaching in m.",
                          .min = 0.0,
                          .max = 0.2,
                          .unit = "m",
                          .group = "Grasp",
                          .when = ApplyWhen::NextEpisode});
    b.field(squeezeDepth, {.key = "squeeze_depth",
                           .label = "Squeeze depth",
                           .help = "How far behind the faces the squeezing palms aim in m.",
                           .min = 0.0,
                           .max = 0.1,
                           .unit = "m",
                           .group = "Grasp",
                           .when = ApplyWhen::NextEpisode});
    b.field(squeezeTorque, {.key = "squeeze_torque",
                            .label = "Squeeze torque",
                            .help = "Joint torque limit while squeezing and lifting in N·m.",
                            .min = 0.01,
                            .max = 100.0,
                            .unit = "N·m",
                            .group = "Grasp",
                            .when = ApplyWhen::NextEpisode});
    b.field(liftHeight, {.key = "lift_height",
                         .label = "Lift height",
                         .help = "How high the palms lift in m.",
                         .min = 0.0,
                         .max = 0.3,
                         .unit = "m",
                         .group = "Grasp",
                         .when = ApplyWhen::NextEpisode});
    b.field(liftSpeed, {.key = "lift_speed",
                        .label = "Lift speed",
                        .help = "Lifting speed in m/s.",
                        .min = 0.001,
                        .max = 1.0,
                        .unit = "m/s",
                        .group = "Grasp",
                        .when = ApplyWhen::NextEpisode});
    b.field(holdTime, {.key = "hold_time",
                       .label = "Hold time",
                       .help = "Seconds the object must stay lifted.",
                       .min = 0.0,
                       .max = 60.0,
                       .unit = "s",
                       .group = "Grasp",
                       .when = ApplyWhen::NextEpisode});
    b.field(successHeight, {.key = "success_height",
                            .label = "Success height",
                            .help = "Rise above the rest height in m that counts as lifted.",
                            .min = 0.0,
                            .max = 0.3,
                            .unit = "m",
                            .group = "Grasp",
                            .when = ApplyWhen::NextEpisode});
    b.field(reachSteps, {.key = "reach_steps",
                         .label = "Reach steps",
                         .help = "Policy steps for the learned reach.",
                         .min = 0,
                         .max = 1000,
                         .unit = "steps",
                         .group = "Grasp",
                         .when = ApplyWhen::NextEpisode});
    b.field(correctionSteps, {.key = "correction_steps",
                              .label = "Correction steps",
                              .help = "Scripted control steps that correct the learned reach.",
                              .min = 0,
                              .max = 1000,
                              .unit = "steps",
                              .group = "Grasp",
                              .when = ApplyWhen::NextEpisode});
  }
};

/// What one grasp attempt did.
struct GraspResult {
  /// Object raised ≥ success_height and held for hold_time.
  bool success = false;
  /// Palm-to-pre-grasp-target distance after the learned reach (left, right), m.
  double reachDistance[2] = {0.0, 0.0};
  /// Same after the scripted correction, m.
  double correctedDistance[2] = {0.0, 0.0};
  /// Object rise above its rest height at the end of the hold, m.
  double finalRise = 0.0;
  /// Which phase failed ("" on success): "reach", "lift", "hold".
  std::string failure;
};

/// One grasp attempt in its own world (grasp mode: contacts on). The object is the scene file's
/// `object` body, which the caller may resize and move through the scene description.
class BimanualGrasp {
 public:
  /// Builds the world; `reach` gives the observation coding, start pose and action scale.
  BimanualGrasp(const sim::SceneDescription& scene, const BimanualReachConfig& reach, const GraspConfig& config);

  /// Runs reach → correct → squeeze → lift → hold. Calls `onStep` after every control step (for
  /// drawing or recording), if given.
  GraspResult run(const ReachPolicy& left, const ReachPolicy& right, const std::function<void()>& onStep = {});

  /// The palm targets on either side of the object (left, right), m.
  std::array<Eigen::Vector3f, 2> pregraspTargets() const;
  /// The world (poses for drawing).
  BimanualWorld& world() { return *m_world; }

 private:
  void controlStep(const std::function<void()>& onStep);
  void servo(Hand hand, const Eigen::Vector3f& target);
  void setArmCollisions(bool on);

  sim::SceneDescription m_scene;
  BimanualReachConfig m_reach;
  GraspConfig m_config;
  std::unique_ptr<BimanualWorld> m_world;
  std::unique_ptr<ArmReachTask> m_tasks[2];
  Eigen::Vector3f m_objectSize = Eigen::Vector3f::Zero();
};

/// The 3 × 4 Jacobian of a palm's centre with respect to its arm's four joint angles, m/rad.
Eigen::Matrix<double, 3, 4> palmJacobian(const BimanualWorld& world, Hand hand);

/// A scene description with the object resized (m) and moved so that it rests on the table at
/// (x, y) (m); its mass stays unless `mass` > 0 (kg).
sim::SceneDescription withObject(const sim::SceneDescription& scene, const Eigen::Vector3f& size, float x, float y,
                                 float mass = 0.0f);

}  // namespace dojo::scenes
