// The `urdf` robot builder.
//
// References: crawler-spec §4 (the mapping after Bullet's URDF2Bullet.cpp).
//
// 1. Every link moves in its principal frame P (inertial origin, principal axes; urdf_model.h).
//    For a joint with origin O from link A to link B: the link frame of B sits at P_A⁻¹·O·P_B in
//    A's frame, so frameRotation = rot(P_A)⁻¹·rot(O)·rot(P_B) (Bullet's rotParentToThis is its
//    inverse), parentToJoint = rot(P_A)⁻¹·(O.p − P_A.p), jointToCenter = rot(P_B)⁻¹·P_B.p and the
//    axis in B's frame rot(P_B)⁻¹·axis.
// 2. The base is the root link at pose·P_root; massless (or `fixed_base`) roots are fixed.
// 3. Collisions are placed at P⁻¹·C in the link frame: one primitive at the identity stays a
//    primitive, anything else is a compound (pieces where they are: LinkSpec::inertia is set).
//    A link without collisions gets a small sphere that collides with nothing, so it can be drawn.
// 4. Limits: revolute and prismatic limits as they are, continuous ±∞ (no limit constraint);
//    effort → maxForce (0: passive), velocity → maxSpeed (0: `default_velocity`).
#include "core/sim/urdf_robot.h"

#include <array>
#include <cmath>

#include "core/base/input_error.h"
#include "core/params/param_binding.h"
#include "core/sim/world.h"

namespace dojo::sim {

namespace {

// Drawing colours, one per link in turn.
const std::array<Eigen::Vector4f, 4> kPalette = {
    Eigen::Vector4f(0.85f, 0.55f, 0.25f, 1.0f), Eigen::Vector4f(0.35f, 0.55f, 0.85f, 1.0f),
    Eigen::Vector4f(0.45f, 0.75f, 0.40f, 1.0f), Eigen::Vector4f(0.75f, 0.75f, 0.78f, 1.0f)};

// Radius of the marker sphere of a link without collisions, m.
constexpr float kNoCollisionMarker = 0.02f;

Pose inverse(const Pose& p) {
  Pose out;
  out.orientation = p.orientation.conjugate();
  out.position = -(out.orientation * p.position);
  return out;
}

Pose compose(const Pose& a, const Pose& b) {
  Pose out;
  out.orientation = (a.orientation * b.orientation).normalized();
  out.position = a.position + a.orientation * b.position;
  return out;
}

bool isIdentity(const Pose& p) {
  return p.position.norm() < 1e-7f && p.orientation.angularDistance(Eigen::Quaternionf::Identity()) < 1e-6f;
}

// The link's collisions as one shape in its principal frame; false when it has none.
bool linkShape(const UrdfLink& link, ShapeSpec& shape) {
  if (link.collisions.empty()) {
    shape.kind = ShapeKind::Sphere;
    shape.size = Eigen::Vector3f(kNoCollisionMarker, 0.0f, 0.0f);
    return false;
  }
  const Pose toPrincipal = inverse(link.principalFrame);
  if (link.collisions.size() == 1 && isIdentity(compose(toPrincipal, link.collisions.front().origin))) {
    shape = link.collisions.front().shape;
    return true;
  }
  shape = ShapeSpec{};
  shape.kind = ShapeKind::Compound;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  for (const UrdfCollision& c : link.collisions) {
    const Pose pose = compose(toPrincipal, c.origin);
    shape.pieces.push_back({.shape = c.shape, .pose = pose});
    const Eigen::Vector3f half = c.shape.kind == ShapeKind::Box ? Eigen::Vector3f(c.shape.size / 2.0f)
                                 : c.shape.kind == ShapeKind::ConvexMesh
                                     ? Eigen::Vector3f(c.shape.size / 2.0f)
                                     : Eigen::Vector3f::Constant(c.shape.size.x() + c.shape.size.y() / 2.0f);
    lo = lo.cwiseMin(pose.position - half);
    hi = hi.cwiseMax(pose.position + half);
  }
  shape.size = hi - lo;
  return true;
}

}  // namespace

RobotSpec urdfRobotSpec(const UrdfModel& model, const UrdfRobotConfig& config, const Pose& pose,
                        const std::string& name) {
  RobotSpec spec;
  spec.name = name;
  spec.positionGain = config.positionGain;
  const Material material{.friction = static_cast<float>(config.friction), .restitution = 0.0f};
  const int collideWith = collision::kStatic | collision::kObject | collision::kRobot;

  // The base: the root link in its principal frame.
  const UrdfLink& root = model.links.front();
  const bool fixed = config.fixedBase || root.mass <= 0.0;
  spec.basePose = compose(pose, root.principalFrame);
  spec.baseMass = fixed ? 0.0f : static_cast<float>(root.mass);
  if (!fixed) spec.baseInertia = root.principalMoments.cast<float>();
  const bool baseCollides = linkShape(root, spec.baseShape);
  if (fixed && spec.baseShape.kind == ShapeKind::Compound) spec.baseInertia = Eigen::Vector3f::Ones();
  spec.baseMaterial = material;
  spec.baseColor = kPalette[0];
  spec.baseCollisionGroup = baseCollides ? collision::kRobot : 0;
  spec.baseCollisionMask = baseCollides ? collideWith : 0;

  // One multibody link per joint, in the model's depth-first order.
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const UrdfJoint& joint = model.joints[j];
    const UrdfLink& parent = model.links[static_cast<std::size_t>(model.findLink(joint.parent))];
    const UrdfLink& child = model.links[j + 1];
    const Pose& pa = parent.principalFrame;
    const Pose& pb = child.principalFrame;
    LinkSpec link;
    link.name = child.name;
    link.parent = model.findLink(joint.parent) - 1;
    link.mass = static_cast<float>(child.mass);
    link.inertia = child.principalMoments.cast<float>();
    link.frameRotation = (pa.orientation.conjugate() * joint.origin.orientation * pb.orientation).normalized();
    link.parentToJoint = pa.orientation.conjugate() * (joint.origin.position - pa.position);
    link.jointToCenter = pb.orientation.conjugate() * pb.position;
    link.axis = (pb.orientation.conjugate() * joint.axis.cast<float>()).normalized();
    link.fixed = joint.type == UrdfJointType::Fixed;
    link.prismatic = joint.type == UrdfJointType::Prismatic;
    if (!link.fixed) {
      link.lower = joint.lower;
      link.upper = joint.upper;
      link.maxForce = joint.effort;
      link.maxSpeed = joint.velocity > 0.0 ? joint.velocity : config.defaultVelocity;
    }
    const bool collides = linkShape(child, link.shape);
    link.material = material;
    link.color = kPalette[(j + 1) % kPalette.size()];
    link.collisionGroup = collides ? collision::kRobot : 0;
    link.collisionMask = collides ? collideWith : 0;
    spec.links.push_back(std::move(link));
  }
  return spec;
}

void registerUrdfRobot(RobotBuilderRegistry& registry) {
  // Reads the file on every build: scene files are loaded once per world.
  auto build = [](const core::ParamSet& params, const Pose& pose, const std::string& name,
                  const std::filesystem::path& folder) {
    const auto config = core::configFrom<UrdfRobotConfig>(params);
    if (config.file.empty()) throw core::InputError({.key = "file"}, "name the robot's .urdf file");
    const std::filesystem::path path(config.file);
    return urdfRobotSpec(loadUrdfModel(path.is_absolute() || folder.empty() ? path : folder / path), config, pose,
                         name);
  };
  registry.add({.id = "urdf",
                .displayName = "URDF robot",
                .description = "A robot read from a URDF file (revolute, continuous, prismatic and fixed joints; "
                               "box, sphere, cylinder and mesh collisions).",
                .paramSpecs = [] { return core::paramSpecsOf<UrdfRobotConfig>(); },
                .build = [build](const core::ParamSet& params, const Pose& pose,
                                 const std::string& name) { return build(params, pose, name, {}); },
                .buildInFolder = build});
}

}  // namespace dojo::sim
