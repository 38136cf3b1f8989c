// The WSG-50 gripper (gripper-spec §1.2).
//
// 1. Frames: the robot's pose is where every slide reads 0; x, y, z slide along its axes, so the
//    base link (the yaw pivot, the top of the palm) is at pose · (q_x, q_y, q_z). The slides sit on
//    three invisible carriages (tiny massive spheres that collide with nothing), because a
//    Featherstone link carries one joint.
// 2. The palm is the yaw link: it turns about the vertical and hangs below the base link, from
//    z = 0 down to the top of the fingers (fingertip depth − finger length).
// 3. The fingers are prismatic children of the palm, left on +y and right on −y; q grows as a
//    finger closes (the left slides along −y, the right along +y). At q = 0 their inner faces are
//    `finger_gap` apart; the fingertips are `fingertip_depth` below the base link.
// 4. Every joint is a position servo of force `max_force` (Bullet's joint motor, see
//    multibody_robot.cpp), so gravity is held by the z servo, not by a kinematic base.
// 5. Palm and fingers collide with static scenery and objects; the base and carriages with nothing.
#include "core/sim/wsg50_gripper.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/base/input_error.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr float kCarriageRadius = 0.002f;

// Two ordered values from a list, or an InputError naming the key.
std::pair<double, double> rangeOf(const std::vector<double>& values, const char* key, const char* what) {
  if (values.size() != 2 || !(values[0] <= values[1]))
    throw core::InputError({.key = key}, std::string("expected two ordered values [lower, upper] in ") + what);
  return {values[0], values[1]};
}

}  // namespace

RobotSpec buildWsg50Gripper(const Wsg50GripperConfig& c, const Pose& pose, const std::string& name) {
  // Check what the ranges of single keys cannot.
  const auto fingers = rangeOf(c.fingerLimits, "finger_limits", "m");
  const auto yaw = rangeOf(c.yawLimitsDeg, "yaw_limits", "degrees");
  if (c.palmSize.size() != 2) throw core::InputError({.key = "palm_size"}, "expected two extents [x, y] in m");
  for (double q : {c.fingerOpen, c.fingerClosed})
    if (q < fingers.first || q > fingers.second)
      throw core::InputError({.key = q == c.fingerOpen ? "finger_open" : "finger_closed"},
                             "must lie within finger_limits");
  if (!(c.fingertipDepth > c.fingerSize[2]))
    throw core::InputError({.key = "fingertip_depth"}, "must exceed the finger length (finger_size z)");
  for (int k = 0; k < 3; ++k)
    if (!(c.travelLower[static_cast<std::size_t>(k)] <= c.travelUpper[static_cast<std::size_t>(k)]))
      throw core::InputError({.key = "travel_upper"}, "each upper end must not be below travel_lower");

  const Eigen::Vector3f finger(static_cast<float>(c.fingerSize[0]), static_cast<float>(c.fingerSize[1]),
                               static_cast<float>(c.fingerSize[2]));
  const float palmHeight = static_cast<float>(c.fingertipDepth) - finger.z();
  const Material surface{.friction = static_cast<float>(c.friction), .restitution = 0.0f};
  const int touches = collision::kStatic | collision::kObject;
  const Eigen::Vector4f invisible(0.3f, 0.3f, 0.3f, 0.0f);

  // The fixed base at the pose; it collides with nothing.
  RobotSpec spec;
  spec.name = name;
  spec.baseShape = {ShapeKind::Sphere, Eigen::Vector3f(kCarriageRadius, 0, 0)};
  spec.baseColor = invisible;
  spec.basePose = pose;
  spec.positionGain = c.positionGain;

  // The x, y, z slides on invisible carriages.
  const char* slideNames[3] = {"slide_x", "slide_y", "slide_z"};
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    spec.links.push_back({.name = slideNames[k],
                          .parent = k - 1,
                          .shape = {ShapeKind::Sphere, Eigen::Vector3f(kCarriageRadius, 0, 0)},
                          .mass = static_cast<float>(c.carriageMass),
                          .color = invisible,
                          .axis = Eigen::Vector3f::Unit(k),
                          .lower = c.travelLower[i],
                          .upper = c.travelUpper[i],
                          .maxForce = c.maxForce,
                          .maxSpeed = c.maxSpeed,
                          .collisionMask = 0,
                          .prismatic = true});
  }

  // The palm turns about the vertical through the base link and hangs below it.
  spec.links.push_back({.name = "palm",
                        .parent = kGripperZ,
                        .shape = {ShapeKind::Box, Eigen::Vector3f(static_cast<float>(c.palmSize[0]),
                                                                  static_cast<float>(c.palmSize[1]), palmHeight)},
                        .material = surface,
                        .mass = static_cast<float>(c.palmMass),
                        .color = Eigen::Vector4f(0.55f, 0.57f, 0.62f, 1.0f),
                        .axis = Eigen::Vector3f::UnitZ(),
                        .jointToCenter = Eigen::Vector3f(0.0f, 0.0f, -0.5f * palmHeight),
                        .lower = yaw.first * kDeg,
                        .upper = yaw.second * kDeg,
                        .maxForce = c.maxForce,
                        .maxSpeed = c.maxYawSpeedDeg * kDeg,
                        .collisionMask = touches});

  // Two fingers below the palm, closing towards the middle as q grows.
  const float centreOffset = 0.5f * static_cast<float>(c.fingerGap) + 0.5f * finger.y();
  const float fingerCentreZ = -static_cast<float>(c.fingertipDepth) + 0.5f * finger.z();
  for (int side = 0; side < 2; ++side) {
    const float s = side == 0 ? 1.0f : -1.0f;
    spec.links.push_back({.name = side == 0 ? "left_finger" : "right_finger",
                          .parent = kGripperYaw,
                          .shape = {ShapeKind::Box, finger},
                          .material = surface,
                          .mass = static_cast<float>(c.fingerMass),
                          .color = Eigen::Vector4f(0.25f, 0.27f, 0.3f, 1.0f),
                          .axis = Eigen::Vector3f(0.0f, -s, 0.0f),
                          .parentToJoint = Eigen::Vector3f(0.0f, s * centreOffset, fingerCentreZ + 0.5f * palmHeight),
                          .lower = fingers.first,
                          .upper = fingers.second,
                          .maxForce = c.maxForce,
                          .maxSpeed = c.maxSpeed,
                          .collisionMask = touches,
                          .prismatic = true});
  }
  return spec;
}

void registerWsg50Gripper(RobotBuilderRegistry& registry) {
  registry.add({.id = "wsg50_gripper",
                .displayName = "WSG-50 gripper",
                .description = "A Schunk WSG-50-like parallel gripper without an arm: position servos on x, y, z "
                               "slides, a yaw hinge and two prismatic fingers.",
                .paramSpecs = [] { return core::paramSpecsOf<Wsg50GripperConfig>(); },
                .build =
                    [](const core::ParamSet& params, const Pose& pose, const std::string& name) {
                      return buildWsg50Gripper(core::configFrom<Wsg50GripperConfig>(params), pose, name);
                    }});
}

Wsg50Gripper::Wsg50Gripper(MultiBodyRobot& robot, const Wsg50GripperConfig& config)
    : m_robot(robot), m_openTarget(config.fingerOpen), m_closedTarget(config.fingerClosed) {
  // The joint layout of buildWsg50Gripper.
  const char* names[] = {"slide_x", "slide_y", "slide_z", "palm", "left_finger", "right_finger"};
  if (robot.numJoints() != 6) throw std::invalid_argument("robot '" + robot.spec().name + "' is not a WSG-50 gripper");
  for (int j = 0; j < 6; ++j)
    if (robot.findLink(names[j]) != j)
      throw std::invalid_argument("robot '" + robot.spec().name + "' is not a WSG-50 gripper");
}

void Wsg50Gripper::setTarget(const Eigen::Vector3d& position, double yaw) {
  for (int k = 0; k < 3; ++k) m_robot.setMotorTarget(k, position[k]);
  m_robot.setMotorTarget(kGripperYaw, yaw);
}

void Wsg50Gripper::moveInGripperFrame(const Eigen::Vector3d& delta, double deltaYaw) {
  // Rx(π) flips y and z; Rz(yaw) turns the result into the robot frame.
  const double current = yaw();
  const Eigen::Vector3d flipped(delta.x(), -delta.y(), -delta.z());
  setTarget(position() + Eigen::AngleAxisd(current, Eigen::Vector3d::UnitZ()) * flipped, current - deltaYaw);
}

void Wsg50Gripper::resetPose(const Eigen::Vector3d& position, double yaw, bool open) {
  for (int k = 0; k < 3; ++k) m_robot.resetJoint(k, position[k]);
  m_robot.resetJoint(kGripperYaw, yaw);
  const double q = open ? m_openTarget : m_closedTarget;
  m_robot.resetJoint(kGripperLeftFinger, q);
  m_robot.resetJoint(kGripperRightFinger, q);
  m_closed = !open;
}

void Wsg50Gripper::open() {
  m_robot.setMotorTarget(kGripperLeftFinger, m_openTarget);
  m_robot.setMotorTarget(kGripperRightFinger, m_openTarget);
  m_closed = false;
}

void Wsg50Gripper::close() {
  m_robot.setMotorTarget(kGripperLeftFinger, m_closedTarget);
  m_robot.setMotorTarget(kGripperRightFinger, m_closedTarget);
  m_closed = true;
}

double Wsg50Gripper::width() const {
  return (m_closedTarget - m_robot.jointPosition(kGripperLeftFinger)) +
         (m_closedTarget - m_robot.jointPosition(kGripperRightFinger));
}

Eigen::Vector3d Wsg50Gripper::position() const {
  return {m_robot.jointPosition(kGripperX), m_robot.jointPosition(kGripperY), m_robot.jointPosition(kGripperZ)};
}

double Wsg50Gripper::yaw() const { return m_robot.jointPosition(kGripperYaw); }

Pose Wsg50Gripper::gripperFramePose() const {
  // The palm's orientation turned over (roll π), at the yaw pivot.
  Pose pose;
  pose.position = m_robot.jointPivot(kGripperYaw);
  pose.orientation = (m_robot.linkPose(kGripperYaw).orientation *
                      Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float>, Eigen::Vector3f::UnitX())))
                         .normalized();
  return pose;
}

}  // namespace dojo::sim
