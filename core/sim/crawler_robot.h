#pragma once
// The ML-Agents Crawler quadruped: a sphere body and four legs of hip yaw, hip lift and knee, with
// the PhysX-like position drive of Unity's ConfigurableJoint mapped onto Bullet motors.

#include <array>
#include <string>
#include <vector>

#include "core/params/param_binding.h"
#include "core/sim/robot_builder.h"

namespace dojo::sim {

/// The crawler's geometry, masses, limits and drive (crawler spec §1.1–1.4). Frames: z up, x forward.
struct CrawlerConfig {
  /// Body sphere radius, m, in [0.05, 5].
  double bodyRadius = 0.5;
  /// Body mass, kg, in [0.1, 1000].
  double bodyMass = 20.0;
  /// Radius of every leg capsule, m, in [0.01, 1].
  double legRadius = 0.15;
  /// Upper leg (thigh) capsule length including the caps, m, in [0.05, 10].
  double upperLegLength = 0.95;
  /// Lower leg (shin) capsule length including the caps, m, in [0.05, 10].
  double lowerLegLength = 1.5;
  /// Masses of an upper and a lower leg, kg, each in [0.01, 100].
  double upperLegMass = 2.0;
  double lowerLegMass = 1.0;
  /// Hip pivot distance from the body centre, horizontally, m, in [0, 5].
  double hipOffset = 0.40;
  /// Hip pivots sit this far below the body centre, m, in [−5, 5].
  double hipDrop = 0.15;
  /// Hip pivot to knee along the thigh, m, in [0.01, 10].
  double kneeOffset = 0.83;
  /// Hip lift limits (lower, upper), degrees; negative raises the thigh above horizontal.
  std::vector<double> hipLiftLimitsDeg{-60.0, 0.0};
  /// Hip yaw limit ± degrees, in [0, 90].
  double hipYawLimitDeg = 20.0;
  /// Knee limits (lower, upper), degrees; positive folds the shin down.
  std::vector<double> kneeLimitsDeg{0.0, 150.0};
  /// Drive spring K (PhysX positionSpring), N·m/rad, in [1, 1e7].
  double driveSpring = 40000.0;
  /// Drive damper D (PhysX positionDamper), N·m·s/rad, in [0, 1e7].
  double driveDamper = 5000.0;
  /// Strongest drive torque (maximumJointForceLimit), N·m, in [1, 1e7]; actions scale it per decision.
  double maxForce = 20000.0;
  /// Joint speed clamp of the motors, rad/s, in [0.1, 1000].
  double maxSpeed = 30.0;
  /// Physics step the drive gain is computed for, s (a scene overrides it with its world's), in [1e-4, 0.1].
  double driveTimeStep = 1.0 / 75.0;
  /// Coulomb friction of every part, in [0, 10].
  double friction = 0.6;
  /// Linear and angular velocity damping of every part, per second, in [0, 1].
  double damping = 0.05;

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b);
};

/// Links per leg: hip yaw (massless-like carrier), upper leg (hip lift), lower leg (knee).
inline constexpr int kCrawlerLinksPerLeg = 3;
inline constexpr int kCrawlerLegs = 4;
/// Leg azimuths about +z from forward +x, degrees: leg0 rear right … leg3 front right.
inline constexpr std::array<double, kCrawlerLegs> kCrawlerLegAzimuthDeg{225.0, 135.0, 45.0, 315.0};
/// Link index of leg `leg`'s yaw (part 0), upper (1) or lower (2) link.
inline int crawlerLink(int leg, int part) { return leg * kCrawlerLinksPerLeg + part; }

/// Bullet's motor position gain that reproduces a PhysX implicit spring-damper drive (spec §3.2):
/// K·dt / (D + K·dt) with erp 1 and velocity gain 1, the joint inertia neglected against dt·D.
double crawlerPositionGain(double spring, double damper, double timeStep);

/// The crawler's robot spec at `pose` (the body centre); legs start straight and horizontal.
RobotSpec buildCrawler(const CrawlerConfig& config, const Pose& pose, const std::string& name);

/// Adds `crawler` to a builder registry.
void registerCrawler(RobotBuilderRegistry& registry);

template <class Binder>
void CrawlerConfig::describe(Binder& b) {
  constexpr auto R = core::ApplyWhen::Restart;
  b.field(bodyRadius, {.key = "body_radius",
                       .label = "Body radius",
                       .help = "Radius of the body sphere in m.",
                       .min = 0.05,
                       .max = 5.0,
                       .unit = "m",
                       .group = "Body",
                       .when = R});
  b.field(bodyMass, {.key = "body_mass",
                     .label = "Body mass",
                     .help = "Mass of the body sphere in kg.",
                     .min = 0.1,
                     .max = 1000.0,
                     .unit = "kg",
                     .group = "Body",
                     .when = R});
  b.field(legRadius, {.key = "leg_radius",
                      .label = "Leg radius",
                      .help = "Radius of every leg capsule in m.",
                      .min = 0.01,
                      .max = 1.0,
                      .unit = "m",
                      .group = "Legs",
                      .when = R});
  b.field(upperLegLength, {.key = "upper_leg_length",
                           .label = "Upper leg length",
                           .help = "Thigh capsule length in m, caps included.",
                           .min = 0.05,
                           .max = 10.0,
                           .unit = "m",
                           .group = "Legs",
                           .when = R});
  b.field(lowerLegLength, {.key = "lower_leg_length",
                           .label = "Lower leg length",
                           .help = "Shin capsule length in m, caps included; it starts at the knee.",
                           .min = 0.05,
                           .max = 10.0,
                           .unit = "m",
                           .group = "Legs",
                           .when = R});
  b.field(upperLegMass, {.key = "upper_leg_mass",
                         .label = "Upper leg mass",
                         .help = "Mass of a thigh in kg.",
                         .min = 0.01,
                         .max = 100.0,
                         .unit = "kg",
                         .group = "Legs",
                         .when = R});
  b.field(lowerLegMass, {.key = "lower_leg_mass",
                         .label = "Lower leg mass",
                         .help = "Mass of a shin in kg.",
                         .min = 0.01,
                         .max = 100.0,
                         .unit = "kg",
                         .group = "Legs",
                         .when = R});
  b.field(hipOffset, {.key = "hip_offset",
                      .label = "Hip offset",
                      .help = "Horizontal distance in m from the body centre to each hip pivot.",
                      .min = 0.0,
                      .max = 5.0,
                      .unit = "m",
                      .group = "Legs",
                      .when = R});
  b.field(hipDrop, {.key = "hip_drop",
                    .label = "Hip drop",
                    .help = "Hip pivots sit this far in m below the body centre.",
                    .min = -5.0,
                    .max = 5.0,
                    .unit = "m",
                    .group = "Legs",
                    .when = R});
  b.field(kneeOffset, {.key = "knee_offset",
                       .label = "Knee offset",
                       .help = "Distance in m from the hip pivot to the knee along the thigh.",
                       .min = 0.01,
                       .max = 10.0,
                       .unit = "m",
                       .group = "Legs",
                       .when = R});
  b.field(hipLiftLimitsDeg, {.key = "hip_lift_limits",
                             .label = "Hip lift limits",
                             .help = "Lower and upper hip lift angle in degrees; negative raises the thigh.",
                             .min = -180.0,
                             .max = 180.0,
                             .unit = "deg",
                             .group = "Joints",
                             .when = R});
  b.field(hipYawLimitDeg, {.key = "hip_yaw_limit",
                           .label = "Hip yaw limit",
                           .help = "Hip yaw range ± degrees about the vertical.",
                           .min = 0.0,
                           .max = 90.0,
                           .unit = "deg",
                           .group = "Joints",
                           .when = R});
  b.field(kneeLimitsDeg, {.key = "knee_limits",
                          .label = "Knee limits",
                          .help = "Lower and upper knee angle in degrees; positive folds the shin down.",
                          .min = -180.0,
                          .max = 180.0,
                          .unit = "deg",
                          .group = "Joints",
                          .when = R});
  b.field(driveSpring, {.key = "drive_spring",
                        .label = "Drive spring",
                        .help = "PhysX drive positionSpring K in N·m/rad.",
                        .min = 1.0,
                        .max = 1e7,
                        .unit = "N·m/rad",
                        .group = "Drive",
                        .when = R});
  b.field(driveDamper, {.key = "drive_damper",
                        .label = "Drive damper",
                        .help = "PhysX drive positionDamper D in N·m·s/rad.",
                        .min = 0.0,
                        .max = 1e7,
                        .unit = "N·m·s/rad",
                        .group = "Drive",
                        .when = R});
  b.field(maxForce, {.key = "max_force",
                     .label = "Drive force limit",
                     .help = "Strongest drive torque in N·m (maximumJointForceLimit); actions pick a fraction.",
                     .min = 1.0,
                     .max = 1e7,
                     .unit = "N·m",
                     .group = "Drive",
                     .when = R});
  b.field(maxSpeed, {.key = "max_speed",
                     .label = "Joint speed clamp",
                     .help = "Largest joint speed in rad/s.",
                     .min = 0.1,
                     .max = 1000.0,
                     .unit = "rad/s",
                     .group = "Drive",
                     .when = R});
  b.field(driveTimeStep, {.key = "drive_time_step",
                          .label = "Drive time step",
                          .help = "Physics step in s the drive gain is computed for; scenes use their world's.",
                          .min = 1e-4,
                          .max = 0.1,
                          .unit = "s",
                          .group = "Drive",
                          .when = R});
  b.field(friction, {.key = "friction",
                     .label = "Friction",
                     .help = "Coulomb friction coefficient of every part.",
                     .min = 0.0,
                     .max = 10.0,
                     .group = "Body",
                     .when = R});
  b.field(damping, {.key = "damping",
                    .label = "Damping",
                    .help = "Linear and angular velocity damping of every part per second (Unity drag).",
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "1/s",
                    .group = "Body",
                    .when = R});
}

}  // namespace dojo::sim
