// The humanoid upper body, iCub-like.
//
// 1. Frames: x forward, y to the robot's left, z up; the torso's centre is the robot's pose.
// 2. Each arm is a chain shoulder pitch → shoulder roll → shoulder yaw (the upper arm) → elbow
//    (the forearm) → palm (fixed). At zero angles the arm hangs straight down with the palm's flat
//    side facing the body's midline.
// 3. Axes mirror between the arms so that equal angles give mirror-image postures: pitch about +y
//    (negative raises forward), roll about ±x (positive abducts), yaw about ∓z (positive turns the
//    forearm inwards), elbow about −y (positive flexes forward).
// 4. Links collide with nothing by default; scenes that grasp enable the filters they need.
#include "core/sim/humanoid_upper_body.h"

#include <algorithm>
#include <numbers>

#include "core/base/input_error.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr float kShoulderRadius = 0.035f;
constexpr float kUpperArmRadius = 0.028f;
constexpr float kForearmRadius = 0.024f;
// Small links at the shoulder that carry the pitch and roll joints, kg.
constexpr float kShoulderMass = 0.1f;

// The (lower, upper) pair of a limit list, in rad; the list must hold two ordered values.
std::pair<double, double> limitsOf(const std::vector<double>& degrees, const char* key) {
  if (degrees.size() != 2 || !(degrees[0] <= degrees[1]))
    throw core::InputError({.key = key}, "expected two ordered angles [lower, upper] in degrees");
  return {degrees[0] * kDeg, degrees[1] * kDeg};
}
}  // namespace

RobotSpec buildHumanoidUpperBody(const HumanoidUpperBodyConfig& c, const Pose& pose, const std::string& name) {
  const auto pitch = limitsOf(c.shoulderPitchLimitsDeg, "shoulder_pitch_limits");
  const auto roll = limitsOf(c.shoulderRollLimitsDeg, "shoulder_roll_limits");
  const auto yaw = limitsOf(c.shoulderYawLimitsDeg, "shoulder_yaw_limits");
  const auto elbow = limitsOf(c.elbowLimitsDeg, "elbow_limits");
  const auto L1 = static_cast<float>(c.upperArmLength);
  const auto L2 = static_cast<float>(c.forearmLength);
  const auto palmLength = static_cast<float>(c.palmLength);
  const Eigen::Vector3f torso(static_cast<float>(c.torsoSize[0]), static_cast<float>(c.torsoSize[1]),
                              static_cast<float>(c.torsoSize[2]));

  // The torso is the fixed base.
  RobotSpec spec;
  spec.name = name;
  spec.baseShape = {ShapeKind::Box, torso};
  spec.baseColor = Eigen::Vector4f(0.85f, 0.85f, 0.88f, 1.0f);
  spec.basePose = pose;
  spec.positionGain = c.positionGain;

  const Eigen::Vector4f skin(0.93f, 0.78f, 0.62f, 1.0f);
  const Eigen::Vector4f joint(0.35f, 0.35f, 0.4f, 1.0f);
  const Material armMaterial{.friction = static_cast<float>(c.palmFriction), .restitution = 0.0f};
  for (int side = 0; side < 2; ++side) {
    // Left arm on +y, right arm on −y; axes mirror through the x–z plane.
    const float s = side == 0 ? 1.0f : -1.0f;
    const std::string prefix = side == 0 ? "left_" : "right_";
    const int first = static_cast<int>(spec.links.size());
    auto motorised = [&](LinkSpec link, std::pair<double, double> limits) {
      link.lower = limits.first;
      link.upper = limits.second;
      link.maxForce = c.maxTorque;
      link.maxSpeed = c.maxSpeedDeg * kDeg;
      link.material = armMaterial;
      spec.links.push_back(std::move(link));
    };
    motorised({.name = prefix + "shoulder_pitch",
               .parent = -1,
               .shape = {ShapeKind::Sphere, Eigen::Vector3f(kShoulderRadius, 0, 0)},
               .mass = kShoulderMass,
               .color = joint,
               .axis = Eigen::Vector3f::UnitY(),
               .parentToJoint = Eigen::Vector3f(0.0f, s * 0.5f * static_cast<float>(c.shoulderWidth),
                                                0.5f * torso.z() - kShoulderRadius)},
              pitch);
    motorised({.name = prefix + "shoulder_roll",
               .parent = first,
               .shape = {ShapeKind::Sphere, Eigen::Vector3f(0.8f * kShoulderRadius, 0, 0)},
               .mass = kShoulderMass,
               .color = joint,
               .axis = Eigen::Vector3f(s, 0.0f, 0.0f)},
              roll);
    motorised(
        {.name = prefix + "upper_arm",
         .parent = first + 1,
         .shape = {ShapeKind::Capsule, Eigen::Vector3f(kUpperArmRadius, std::max(0.0f, L1 - 2 * kUpperArmRadius), 0)},
         .mass = static_cast<float>(c.linkMasses[0]),
         .color = skin,
         .axis = Eigen::Vector3f(0.0f, 0.0f, -s),
         .jointToCenter = Eigen::Vector3f(0.0f, 0.0f, -0.5f * L1)},
        yaw);
    motorised(
        {.name = prefix + "forearm",
         .parent = first + 2,
         .shape = {ShapeKind::Capsule, Eigen::Vector3f(kForearmRadius, std::max(0.0f, L2 - 2 * kForearmRadius), 0)},
         .mass = static_cast<float>(c.linkMasses[1]),
         .color = skin,
         .axis = -Eigen::Vector3f::UnitY(),
         .parentToJoint = Eigen::Vector3f(0.0f, 0.0f, -0.5f * L1),
         .jointToCenter = Eigen::Vector3f(0.0f, 0.0f, -0.5f * L2)},
        elbow);
    // The flat palm, rigidly on the forearm: thin along y so its face looks at the midline, and
    // shifted towards the midline so that its face, not the thicker forearm, touches what it grasps.
    const float palmInset = std::max(0.0f, kForearmRadius - 0.5f * static_cast<float>(c.palmThickness) + 0.003f);
    spec.links.push_back({.name = prefix + "palm",
                          .parent = first + 3,
                          .shape = {ShapeKind::Box, Eigen::Vector3f(static_cast<float>(c.palmWidth),
                                                                    static_cast<float>(c.palmThickness), palmLength)},
                          .material = armMaterial,
                          .mass = static_cast<float>(c.linkMasses[2]),
                          .color = Eigen::Vector4f(0.9f, 0.7f, 0.55f, 1.0f),
                          .parentToJoint = Eigen::Vector3f(0.0f, 0.0f, -0.5f * L2),
                          .jointToCenter = Eigen::Vector3f(0.0f, -s * palmInset, -0.5f * palmLength),
                          .fixed = true});
  }
  return spec;
}

void registerHumanoidUpperBody(RobotBuilderRegistry& registry) {
  registry.add({.id = "humanoid_upper_body",
                .displayName = "Humanoid upper body",
                .description = "An iCub-like torso on a fixed base with two arms of four position-controlled joints "
                               "(shoulder pitch, roll, yaw, elbow) and flat palms.",
                .paramSpecs = [] { return core::paramSpecsOf<HumanoidUpperBodyConfig>(); },
                .build =
                    [](const core::ParamSet& params, const Pose& pose, const std::string& name) {
                      return buildHumanoidUpperBody(core::configFrom<HumanoidUpperBodyConfig>(params), pose, name);
                    }});
}

}  // namespace dojo::sim
