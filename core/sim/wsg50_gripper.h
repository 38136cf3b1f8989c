#pragma once
// A Schunk WSG-50-like parallel gripper without an arm: prismatic x, y, z, a revolute yaw and two
// prismatic fingers, all position servos (the grasping scene's robot, gripper-spec §1.2).

#include <array>
#include <numbers>
#include <vector>

#include "core/params/param_binding.h"
#include "core/sim/robot_builder.h"

namespace dojo::sim {

/// The gripper's geometry, masses, joint ranges and servos. Defaults are the spec's WSG-50 values
/// where it gives them (finger range, open and closed targets, finger boxes, their gap, fingertip
/// depth, 100 N servos); palm size, masses, speeds and gain are our choices.
struct Wsg50GripperConfig {
  /// Finger joint range (lower, upper), m; q grows as a finger closes.
  std::vector<double> fingerLimits{-0.01, 0.05};
  /// Finger target when open, m, in [−0.05, 0.1].
  double fingerOpen = 0.0;
  /// Finger target when closed, m, in [−0.05, 0.1]; the width formula's reference.
  double fingerClosed = 0.05;
  /// Finger collider box (x, y across the gap, z length), m, each in [0.001, 0.5].
  std::array<double, 3> fingerSize{0.02, 0.02, 0.15};
  /// Gap between the fingers' inner faces at q = 0, m, in [0.001, 0.5].
  double fingerGap = 0.104;
  /// Depth of the fingertips below the base link, m, in [0.01, 1]; more than the finger length.
  double fingertipDepth = 0.262;
  /// Palm (housing) extents x and y, m, each in [0.01, 0.5]; it fills the height from the base
  /// link down to the fingers.
  std::vector<double> palmSize{0.05, 0.146};
  /// Palm mass, kg, in [0.01, 20].
  double palmMass = 1.0;
  /// Mass of each finger, kg, in [0.001, 5].
  double fingerMass = 0.1;
  /// Mass of each of the three invisible carriages that carry the x, y and z slides, kg, in [0.001, 5].
  double carriageMass = 0.05;
  /// Lower ends of the x, y, z slides, relative to the robot's pose, m, each in [−10, 10].
  std::array<double, 3> travelLower{-1.0, -1.0, -1.0};
  /// Upper ends of the x, y, z slides, m, each in [−10, 10].
  std::array<double, 3> travelUpper{1.0, 1.0, 1.0};
  /// Yaw range (lower, upper) about the vertical, degrees, in [−360, 360].
  std::vector<double> yawLimitsDeg{-180.0, 180.0};
  /// Largest servo force of every joint, N (yaw: N·m), in [0.01, 10000].
  double maxForce = 100.0;
  /// Largest slide and finger speed, m/s, in [0.001, 10].
  double maxSpeed = 1.0;
  /// Largest yaw speed, deg/s, in [1, 3600].
  double maxYawSpeedDeg = 360.0;
  /// Servo position gain (fraction of the error removed per physics step), in [0.01, 1].
  double positionGain = 0.3;
  /// Friction coefficient of fingers and palm, in [0, 10].
  double friction = 1.0;

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    const auto R = core::ApplyWhen::Restart;
    b.field(fingerLimits, {.key = "finger_limits",
                           .label = "Finger range",
                           .help = "Lower and upper finger joint position in m (it grows as the finger closes).",
                           .min = -0.1,
                           .max = 0.2,
                           .unit = "m",
                           .group = "Fingers",
                           .when = R});
    b.field(fingerOpen, {.key = "finger_open",
                         .label = "Open target",
                         .help = "Finger joint target when the gripper is open, m.",
                         .min = -0.05,
                         .max = 0.1,
                         .unit = "m",
                         .group = "Fingers",
                         .when = R});
    b.field(fingerClosed, {.key = "finger_closed",
                           .label = "Closed target",
                           .help = "Finger joint target when the gripper is closed, m (width = Σ (closed − q)).",
                           .min = -0.05,
                           .max = 0.1,
                           .unit = "m",
                           .group = "Fingers",
                           .when = R});
    b.field(fingerSize, {.key = "finger_size",
                         .label = "Finger box",
                         .help = "Finger collider extents (x, y across the gap, z length) in m.",
                         .min = 0.001,
                         .max = 0.5,
                         .unit = "m",
                         .group = "Fingers",
                         .when = R});
    b.field(fingerGap, {.key = "finger_gap",
                        .label = "Finger gap",
                        .help = "Gap between the fingers' inner faces at joint position 0, m.",
                        .min = 0.001,
                        .max = 0.5,
                        .unit = "m",
                        .group = "Fingers",
                        .when = R});
    b.field(fingertipDepth, {.key = "fingertip_depth",
                             .label = "Fingertip depth",
                             .help = "Depth of the fingertips below the base link, m.",
                             .min = 0.01,
                             .max = 1.0,
                             .unit = "m",
                             .group = "Body",
                             .when = R});
    b.field(palmSize, {.key = "palm_size",
                       .label = "Palm",
                       .help = "Palm extents x and y in m; it reaches from the base link down to the fingers.",
                       .min = 0.01,
                       .max = 0.5,
                       .unit = "m",
                       .group = "Body",
                       .when = R});
    b.field(palmMass, {.key = "palm_mass",
                       .label = "Palm mass",
                       .help = "Mass of the palm in kg.",
                       .min = 0.01,
                       .max = 20.0,
                       .unit = "kg",
                       .group = "Body",
                       .when = R});
    b.field(fingerMass, {.key = "finger_mass",
                         .label = "Finger mass",
                         .help = "Mass of each finger in kg.",
                         .min = 0.001,
                         .max = 5.0,
                         .unit = "kg",
                         .group = "Fingers",
                         .when = R});
    b.field(carriageMass, {.key = "carriage_mass",
                           .label = "Carriage mass",
                           .help = "Mass of each invisible carriage of the x, y and z slides in kg.",
                           .min = 0.001,
                           .max = 5.0,
                           .unit = "kg",
                           .group = "Body",
                           .when = R});
    b.field(travelLower, {.key = "travel_lower",
                          .label = "Travel lower",
                          .help = "Lower ends of the x, y, z slides relative to the robot's pose, m.",
                          .min = -10.0,
                          .max = 10.0,
                          .unit = "m",
                          .group = "Joints",
                          .when = R});
    b.field(travelUpper, {.key = "travel_upper",
                          .label = "Travel upper",
                          .help = "Upper ends of the x, y, z slides relative to the robot's pose, m.",
                          .min = -10.0,
                          .max = 10.0,
                          .unit = "m",
                          .group = "Joints",
                          .when = R});
    b.field(yawLimitsDeg, {.key = "yaw_limits",
                           .label = "Yaw range",
                           .help = "Lower and upper yaw about the vertical in degrees.",
                           .min = -360.0,
                           .max = 360.0,
                           .unit = "deg",
                           .group = "Joints",
                           .when = R});
    b.field(maxForce, {.key = "max_force",
                       .label = "Servo force",
                       .help = "Largest force of every servo in N (the yaw servo's torque in N·m).",
                       .min = 0.01,
                       .max = 10000.0,
                       .unit = "N",
                       .group = "Servos",
                       .when = R});
    b.field(maxSpeed, {.key = "max_speed",
                       .label = "Slide speed",
                       .help = "Largest speed of the slides and fingers in m/s.",
                       .min = 0.001,
                       .max = 10.0,
                       .unit = "m/s",
                       .group = "Servos",
                       .when = R});
    b.field(maxYawSpeedDeg, {.key = "max_yaw_speed",
                             .label = "Yaw speed",
                             .help = "Largest yaw speed in deg/s.",
                             .min = 1.0,
                             .max = 3600.0,
                             .unit = "deg/s",
                             .group = "Servos",
                             .when = R});
    b.field(positionGain, {.key = "position_gain",
                           .label = "Position gain",
                           .help = "Fraction of the position error a servo removes per physics step.",
                           .min = 0.01,
                           .max = 1.0,
                           .group = "Servos",
                           .when = R});
    b.field(friction, {.key = "friction",
                       .label = "Friction",
                       .help = "Coulomb friction coefficient of the fingers and the palm.",
                       .min = 0.0,
                       .max = 10.0,
                       .group = "Body",
                       .when = R});
  }
};

/// The gripper's joints (= link indices): the x, y, z slides, the yaw hinge (the palm link) and
/// the two fingers.
enum Wsg50Joint : int { kGripperX = 0, kGripperY, kGripperZ, kGripperYaw, kGripperLeftFinger, kGripperRightFinger };

/// The gripper's robot spec: a fixed base at `pose`, the slides along the pose's x, y, z, the
/// yaw about its z, the palm hanging below the base link and the fingers below the palm.
RobotSpec buildWsg50Gripper(const Wsg50GripperConfig& config, const Pose& pose, const std::string& name);

/// Adds `wsg50_gripper` to a builder registry.
void registerWsg50Gripper(RobotBuilderRegistry& registry);

/// Commands and reads a gripper built by buildWsg50Gripper. Positions are the base link's, in the
/// robot's frame relative to its pose (= the x, y, z joint positions); yaw is about the robot's
/// +z (up). The gripper frame of the spec points down: Rz(yaw)·Rx(π) at the base link.
class Wsg50Gripper {
 public:
  /// Binds to `robot` (which must outlive this object); `config` gives the open and closed targets.
  /// Throws std::invalid_argument when the robot is not a WSG-50 gripper.
  Wsg50Gripper(MultiBodyRobot& robot, const Wsg50GripperConfig& config);

  /// Sets the servo targets of the base link's position (m, clamped to the travel) and yaw (rad).
  void setTarget(const Eigen::Vector3d& position, double yaw);
  /// Sets the targets one move away from the current pose, given in the spec's gripper frame (z
  /// down): `delta` in m turned by Rz(yaw)·Rx(π) into the robot frame, and `deltaYaw` in rad
  /// about the gripper's z (so the yaw about +z changes by −deltaYaw). The scene clips the move.
  void moveInGripperFrame(const Eigen::Vector3d& delta, double deltaYaw);
  /// Teleports the gripper to a pose at rest, fingers open or closed, and makes it the target.
  void resetPose(const Eigen::Vector3d& position, double yaw, bool open);
  /// Commands both fingers to the open target.
  void open();
  /// Commands both fingers to the closed target.
  void close();
  /// True while the last finger command was close().
  bool closeCommanded() const { return m_closed; }
  /// Width w = (closed − q_left) + (closed − q_right), m (0.10 open with the defaults).
  double width() const;
  /// The base link's position (the x, y, z joint positions), m.
  Eigen::Vector3d position() const;
  /// The yaw joint's angle, rad.
  double yaw() const;
  /// The base link's world pose in the spec's gripper frame (z pointing down).
  Pose gripperFramePose() const;
  /// The robot it commands.
  MultiBodyRobot& robot() { return m_robot; }

 private:
  MultiBodyRobot& m_robot;
  double m_openTarget;
  double m_closedTarget;
  bool m_closed = false;
};

}  // namespace dojo::sim
