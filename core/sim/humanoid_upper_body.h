#pragma once
// An iCub-like humanoid upper body: a torso on a fixed base and two 4-joint arms with flat palms.

#include <numbers>
#include <vector>

#include "core/params/param_binding.h"
#include "core/sim/robot_builder.h"

namespace dojo::sim {

/// The humanoid's dimensions, masses, joint limits and motors. Defaults follow the iCub's arm
/// (segment lengths and the limits of its first four arm joints).
struct HumanoidUpperBodyConfig {
  /// Upper arm length, shoulder to elbow, m, in [0.05, 1].
  double upperArmLength = 0.15;
  /// Forearm length, elbow to wrist, m, in [0.05, 1].
  double forearmLength = 0.14;
  /// Palm length (wrist to finger tips), m, in [0.02, 0.3].
  double palmLength = 0.07;
  /// Palm width, m, in [0.02, 0.3].
  double palmWidth = 0.06;
  /// Palm thickness, m, in [0.005, 0.1].
  double palmThickness = 0.02;
  /// Distance between the two shoulder joints, m, in [0.05, 1].
  double shoulderWidth = 0.22;
  /// Torso extents (depth x, width y, height z), m, each in [0.02, 2].
  std::array<double, 3> torsoSize{0.12, 0.18, 0.30};
  /// Masses of upper arm, forearm and palm, kg, each in [0.01, 10].
  std::array<double, 3> linkMasses{0.5, 0.4, 0.2};
  /// Shoulder pitch limits (lower, upper), degrees; negative raises the arm forward.
  std::vector<double> shoulderPitchLimitsDeg{-95.0, 10.0};
  /// Shoulder roll limits, degrees; positive moves the arm away from the body.
  std::vector<double> shoulderRollLimitsDeg{0.0, 160.0};
  /// Shoulder yaw limits, degrees; positive turns the forearm towards the body's midline.
  std::vector<double> shoulderYawLimitsDeg{-37.0, 80.0};
  /// Elbow limits, degrees; positive flexes the forearm forward.
  std::vector<double> elbowLimitsDeg{15.0, 106.0};
  /// Largest motor torque of every joint, N·m, in [0.01, 1000].
  double maxTorque = 10.0;
  /// Largest joint speed, deg/s, in [1, 2000].
  double maxSpeedDeg = 120.0;
  /// Motor position gain (fraction of the error removed per physics step), in [0.01, 1].
  double positionGain = 0.3;
  /// Palm friction coefficient, in [0, 10].
  double palmFriction = 1.5;

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    const auto R = ApplyWhen::Restart;
    b.field(upperArmLength, {.key = "upper_arm_length",
                             .label = "Upper arm",
                             .help = "Shoulder to elbow in m.",
                             .min = 0.05,
                             .max = 1.0,
                             .unit = "m",
                             .group = "Body",
                             .when = R});
    b.field(forearmLength, {.key = "forearm_length",
                            .label = "Forearm",
                            .help = "Elbow to wrist in m.",
                            .min = 0.05,
                            .max = 1.0,
                            .unit = "m",
                            .group = "Body",
                            .when = R});
    b.field(palmLength, {.key = "palm_length",
                         .label = "Palm length",
                         .help = "Wrist to finger tips in m.",
                         .min = 0.02,
                         .max = 0.3,
                         .unit = "m",
                         .group = "Body",
                         .when = R});
    b.field(palmWidth, {.key = "palm_width",
                        .label = "Palm width",
                        .help = "Palm width in m.",
                        .min = 0.02,
                        .max = 0.3,
                        .unit = "m",
                        .group = "Body",
                        .when = R});
    b.field(palmThickness, {.key = "palm_thickness",
                            .label = "Palm thickness",
                            .help = "Palm thickness in m.",
                            .min = 0.005,
                            .max = 0.1,
                            .unit = "m",
                            .group = "Body",
                            .when = R});
    b.field(shoulderWidth, {.key = "shoulder_width",
                            .label = "Shoulder width",
                            .help = "Distance between the two shoulder joints in m.",
                            .min = 0.05,
                            .max = 1.0,
                            .unit = "m",
                            .group = "Body",
                            .when = R});
    b.field(torsoSize, {.key = "torso_size",
                        .label = "Torso",
                        .help = "Torso extents (depth, width, height) in m.",
                        .min = 0.02,
                        .max = 2.0,
                        .unit = "m",
                        .group = "Body",
                        .when = R});
    b.field(linkMasses, {.key = "link_masses",
                         .label = "Link masses",
                         .help = "Masses of upper arm, forearm and palm in kg.",
                         .min = 0.01,
                         .max = 10.0,
                         .unit = "kg",
                         .group = "Body",
                         .when = R});
    b.field(shoulderPitchLimitsDeg, {.key = "shoulder_pitch_limits",
                                     .label = "Shoulder pitch limits",
                                     .help = "Lower and upper shoulder pitch in degrees (negative raises forward).",
                                     .min = -180.0,
                                     .max = 180.0,
                                     .unit = "deg",
                                     .group = "Joints",
                                     .when = R});
    b.field(shoulderRollLimitsDeg, {.key = "shoulder_roll_limits",
                                    .label = "Shoulder roll limits",
                                    .help = "Lower and upper shoulder roll in degrees (positive moves outwards).",
                                    .min = -180.0,
                                    .max = 180.0,
                                    .unit = "deg",
                                    .group = "Joints",
                                    .when = R});
    b.field(shoulderYawLimitsDeg, {.key = "shoulder_yaw_limits",
                                   .label = "Shoulder yaw limits",
                                   .help = "Lower and upper shoulder yaw in degrees (positive turns inwards).",
                                   .min = -180.0,
                                   .max = 180.0,
                                   .unit = "deg",
                                   .group = "Joints",
                                   .when = R});
    b.field(elbowLimitsDeg, {.key = "elbow_limits",
                             .label = "Elbow limits",
                             .help = "Lower and upper elbow flexion in degrees.",
                             .min = -180.0,
                             .max = 180.0,
                             .unit = "deg",
                             .group = "Joints",
                             .when = R});
    b.field(maxTorque, {.key = "max_torque",
                        .label = "Motor torque",
                        .help = "Largest torque of each joint motor in N·m.",
                        .min = 0.01,
                        .max = 1000.0,
                        .unit = "N·m",
                        .group = "Motors",
                        .when = R});
    b.field(maxSpeedDeg, {.key = "max_speed",
                          .label = "Motor speed",
                          .help = "Largest joint speed in deg/s.",
                          .min = 1.0,
                          .max = 2000.0,
                          .unit = "deg/s",
                          .group = "Motors",
                          .when = R});
    b.field(positionGain, {.key = "position_gain",
                           .label = "Position gain",
                           .help = "Fraction of the angle error a motor removes per physics step.",
                           .min = 0.01,
                           .max = 1.0,
                           .group = "Motors",
                           .when = R});
    b.field(palmFriction, {.key = "palm_friction",
                           .label = "Palm friction",
                           .help = "Coulomb friction coefficient of the palms and forearms.",
                           .min = 0.0,
                           .max = 10.0,
                           .group = "Body",
                           .when = R});
  }
};

/// Index of an arm's links in the humanoid: side 0 is the left arm, 1 the right; within an arm
/// joint 0..3 are shoulder pitch, roll, yaw and elbow, and 4 is the palm (fixed).
inline constexpr int kHumanoidLinksPerArm = 5;
/// The link index of `joint` (0..4) of arm `side` (0 left, 1 right).
inline int humanoidLink(int side, int joint) { return side * kHumanoidLinksPerArm + joint; }

/// The humanoid's robot spec for a config, at a pose (the torso's centre).
RobotSpec buildHumanoidUpperBody(const HumanoidUpperBodyConfig& config, const Pose& pose, const std::string& name);

/// Adds `humanoid_upper_body` to a builder registry.
void registerHumanoidUpperBody(RobotBuilderRegistry& registry);

}  // namespace dojo::sim
