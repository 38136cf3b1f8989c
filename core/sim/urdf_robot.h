#pragma once
// The `urdf` robot builder: a URDF model (urdf_model.h) mapped onto a MultiBodyRobot spec the way
// Bullet's URDF2Bullet does (link frames in the principal inertial frames, joint offsets between them).

#include <filesystem>
#include <string>

#include "core/sim/robot_builder.h"
#include "core/sim/urdf_model.h"

namespace dojo::sim {

/// The `urdf` builder's parameters (scene files set them under `params:`).
struct UrdfRobotConfig {
  /// The URDF file; a relative path is resolved against the scene file's folder.
  std::string file;
  /// Fix the root link in place even when it has a mass (a root without mass is always fixed).
  bool fixedBase = false;
  /// Coulomb friction of every link, in [0, 10].
  double friction = 0.8;
  /// Motor position gain of every joint (fraction of the error removed per step), in (0, 1].
  double positionGain = 0.3;
  /// Joint speed limit for joints whose URDF velocity is 0 (no limit given), rad/s or m/s, in (0, 1000].
  double defaultVelocity = 100.0;

  template <class Binder>
  void describe(Binder& b) {
    b.field(file, {.key = "file",
                   .label = "URDF file",
                   .help = "The robot's .urdf file; relative paths start at the scene file's folder.",
                   .group = "URDF"});
    b.field(fixedBase, {.key = "fixed_base",
                        .label = "Fixed base",
                        .help = "Fix the root link in place (a root without mass is always fixed).",
                        .group = "URDF"});
    b.field(friction, {.key = "friction",
                       .label = "Friction",
                       .help = "Coulomb friction coefficient of every link.",
                       .min = 0.0,
                       .max = 10.0,
                       .group = "URDF"});
    b.field(positionGain, {.key = "position_gain",
                           .label = "Position gain",
                           .help = "Fraction of the joint error each motor removes per step.",
                           .min = 1e-4,
                           .max = 1.0,
                           .group = "URDF"});
    b.field(defaultVelocity, {.key = "default_velocity",
                              .label = "Default joint speed",
                              .help = "Speed limit of joints whose URDF <limit velocity> is 0 or missing.",
                              .min = 1e-3,
                              .max = 1000.0,
                              .unit = "rad/s",
                              .group = "URDF"});
  }
};

/// The robot spec of a URDF model: the base is the root link (fixed when massless or `fixedBase`),
/// placed so that the root link frame is at `pose`; each joint becomes a link whose frame is the
/// child's principal inertial frame, turned and offset from its parent's as the joint origin says;
/// collisions become one shape or a compound in that frame; effort → maxForce, velocity → maxSpeed.
RobotSpec urdfRobotSpec(const UrdfModel& model, const UrdfRobotConfig& config, const Pose& pose,
                        const std::string& name);

/// Registers `urdf` (key `file`, resolved against the scene file's folder).
void registerUrdfRobot(RobotBuilderRegistry& registry);

}  // namespace dojo::sim
