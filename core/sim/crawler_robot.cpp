// The ML-Agents Crawler as a Featherstone multibody (crawler spec §1.1–1.2, §3.1–3.2).
//
// 1. The base is the body sphere. Each leg is a chain hip yaw → hip lift (the upper leg) → knee
//    (the lower leg). The yaw link is a small carrier (0.05 kg, inertia ≈ 1e-4) that collides with
//    nothing; Unity's Euler(x, y, 0) applies y outermost, so yaw comes first, then lift.
// 2. Every leg's frames are turned to its azimuth φ: x tangential, y up, z radial, so the capsules
//    lie along their local z and the lift and knee hinges are the local x axis.
// 3. Signs: a negative lift raises the thigh (the spec's "rises ≤ 60°"), a positive knee angle
//    folds the shin down (spider stance), a positive yaw turns the leg counter-clockwise seen from above.
// 4. The drive: Bullet's position motor with erp 1, velocity gain 1 and position gain K·dt/(D + K·dt)
//    solves the same implicit velocity update as PhysX's spring-damper with the joint inertia
//    neglected; the impulse limit maxForce·dt is the force limit (scenes rescale it per decision).
#include "core/sim/crawler_robot.h"

#include <cmath>
#include <numbers>

#include "core/base/input_error.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// The yaw carrier: a tiny sphere whose inertia 0.4·m·r² is about 1e-4 kg·m².
constexpr float kYawMass = 0.05f;
constexpr float kYawRadius = 0.07f;

std::pair<double, double> ordered(const std::vector<double>& degrees, const char* key) {
  if (degrees.size() != 2 || !(degrees[0] <= degrees[1]))
    throw core::InputError({.key = key}, "expected two ordered angles [lower, upper] in degrees");
  return {degrees[0] * kDeg, degrees[1] * kDeg};
}

// The leg frame at azimuth φ: columns tangential, up, radial.
Eigen::Quaternionf legFrame(double azimuthDeg) {
  const auto phi = static_cast<float>(azimuthDeg * kDeg);
  Eigen::Matrix3f axes;
  axes.col(0) = Eigen::Vector3f(-std::sin(phi), std::cos(phi), 0.0f);
  axes.col(1) = Eigen::Vector3f::UnitZ();
  axes.col(2) = Eigen::Vector3f(std::cos(phi), std::sin(phi), 0.0f);
  return Eigen::Quaternionf(axes).normalized();
}
}  // namespace

double crawlerPositionGain(double spring, double damper, double timeStep) {
  return spring * timeStep / (damper + spring * timeStep);
}

RobotSpec buildCrawler(const CrawlerConfig& c, const Pose& pose, const std::string& name) {
  const auto lift = ordered(c.hipLiftLimitsDeg, "hip_lift_limits");
  const auto knee = ordered(c.kneeLimitsDeg, "knee_limits");
  const double yaw = c.hipYawLimitDeg * kDeg;
  const auto radius = static_cast<float>(c.legRadius);
  if (c.upperLegLength < 2.0 * c.legRadius || c.lowerLegLength < 2.0 * c.legRadius)
    throw core::InputError({.key = "leg_radius"}, "legs must be at least two radii long (the caps)");

  // The body sphere is the floating base.
  RobotSpec spec;
  spec.name = name;
  spec.baseShape = {ShapeKind::Sphere, Eigen::Vector3f(static_cast<float>(c.bodyRadius), 0, 0)};
  spec.baseMaterial = {.friction = static_cast<float>(c.friction), .restitution = 0.0f};
  spec.baseMass = static_cast<float>(c.bodyMass);
  spec.baseColor = Eigen::Vector4f(0.92f, 0.55f, 0.15f, 1.0f);
  spec.basePose = pose;
  spec.baseCollisionGroup = collision::kRobot;
  spec.baseCollisionMask = collision::kStatic | collision::kObject;
  spec.positionGain = crawlerPositionGain(c.driveSpring, c.driveDamper, c.driveTimeStep);
  spec.linearDamping = static_cast<float>(c.damping);
  spec.angularDamping = static_cast<float>(c.damping);

  const Material material{.friction = static_cast<float>(c.friction), .restitution = 0.0f};
  const Eigen::Vector4f thighColor(0.25f, 0.45f, 0.85f, 1.0f);
  const Eigen::Vector4f shinColor(0.2f, 0.7f, 0.4f, 1.0f);
  const float thighCentre = 0.5f * static_cast<float>(c.kneeOffset);
  for (int leg = 0; leg < kCrawlerLegs; ++leg) {
    const double azimuth = kCrawlerLegAzimuthDeg[static_cast<std::size_t>(leg)];
    const auto phi = static_cast<float>(azimuth * kDeg);
    const std::string prefix = "leg" + std::to_string(leg) + "_";
    const int yawLink = static_cast<int>(spec.links.size());
    auto driven = [&](LinkSpec link, std::pair<double, double> limits) {
      link.lower = limits.first;
      link.upper = limits.second;
      link.maxForce = c.maxForce;
      link.maxSpeed = c.maxSpeed;
      link.material = material;
      spec.links.push_back(std::move(link));
    };
    // Hip yaw about the vertical (the leg frame's y), on a carrier that collides with nothing.
    driven({.name = prefix + "yaw",
            .parent = -1,
            .shape = {ShapeKind::Sphere, Eigen::Vector3f(kYawRadius, 0, 0)},
            .mass = kYawMass,
            .color = Eigen::Vector4f(0.3f, 0.3f, 0.3f, 1.0f),
            .axis = Eigen::Vector3f::UnitY(),
            .frameRotation = legFrame(azimuth),
            .parentToJoint =
                Eigen::Vector3f(static_cast<float>(c.hipOffset) * std::cos(phi),
                                static_cast<float>(c.hipOffset) * std::sin(phi), -static_cast<float>(c.hipDrop)),
            .collisionGroup = 0,
            .collisionMask = 0},
           {-yaw, yaw});
    // Hip lift about the tangential axis; the thigh's centre lies half-way to the knee.
    driven({.name = prefix + "upper",
            .parent = yawLink,
            .shape = {ShapeKind::Capsule,
                      Eigen::Vector3f(radius, static_cast<float>(c.upperLegLength) - 2.0f * radius, 0)},
            .mass = static_cast<float>(c.upperLegMass),
            .color = thighColor,
            .axis = Eigen::Vector3f::UnitX(),
            .jointToCenter = Eigen::Vector3f(0, 0, thighCentre),
            .collisionGroup = collision::kRobot,
            .collisionMask = collision::kStatic | collision::kObject},
           lift);
    // The knee; the shin starts at the knee.
    driven({.name = prefix + "lower",
            .parent = yawLink + 1,
            .shape = {ShapeKind::Capsule,
                      Eigen::Vector3f(radius, static_cast<float>(c.lowerLegLength) - 2.0f * radius, 0)},
            .mass = static_cast<float>(c.lowerLegMass),
            .color = shinColor,
            .axis = Eigen::Vector3f::UnitX(),
            .parentToJoint = Eigen::Vector3f(0, 0, static_cast<float>(c.kneeOffset) - thighCentre),
            .jointToCenter = Eigen::Vector3f(0, 0, 0.5f * static_cast<float>(c.lowerLegLength)),
            .collisionGroup = collision::kRobot,
            .collisionMask = collision::kStatic | collision::kObject},
           knee);
  }
  return spec;
}

void registerCrawler(RobotBuilderRegistry& registry) {
  registry.add({.id = "crawler",
                .displayName = "Crawler quadruped",
                .description = "The ML-Agents Crawler: a 20 kg sphere body on four legs of hip yaw, hip lift and knee "
                               "(12 joints) with a PhysX-like position drive of per-decision strength.",
                .paramSpecs = [] { return core::paramSpecsOf<CrawlerConfig>(); },
                .build =
                    [](const core::ParamSet& params, const Pose& pose, const std::string& name) {
                      return buildCrawler(core::configFrom<CrawlerConfig>(params), pose, name);
                    }});
}

}  // namespace dojo::sim
