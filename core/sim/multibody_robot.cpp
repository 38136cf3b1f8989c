// MultiBodyRobot: revolute and prismatic trees as Featherstone multibodies.
//
// 1. Links are set up with setupRevolute or setupPrismatic, frames coinciding with the parent's at
//    zero position unless `frameRotation` turns them (URDF joint origins, legs off the parent's
//    axes), so the axis is given in the link's frame, which is the parent's by default.
//    A prismatic link's centre sits at parentToJoint + jointToCenter + q·axis from its parent's.
// 2. Inertia comes from the collision shape; every link gets a collider, whose filter decides
//    whether it touches anything (reach training runs collision-free, grasping does not).
// 3. Each joint has a btMultiBodyJointLimitConstraint and a btMultiBodyJointMotor in position mode:
//    the motor asks for velocity gain·(target − angle)/dt clamped to ±maxSpeed, with an impulse of
//    at most maxForce·dt per step, so force and speed are bounded and gravity cannot make it sag.
//    Bullet's limit and motor constraints read the joint position of either joint type, so
//    prismatic joints get the same pair with metres, newtons and m/s in place of rad, N·m, rad/s.
// 4. The state is joint angles, velocities and motor targets; after restoring it the cached link
//    transforms are recomputed, so the next step is identical to the original's.
#include "core/sim/multibody_robot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "core/base/input_error.h"
#include "core/sim/bullet_convert.h"
#include "core/sim/compound_shape.h"
#include "core/sim/world.h"

namespace dojo::sim {

using detail::fromBt;
using detail::toBt;

namespace {

// A link's collision shape; a compound in a given inertial frame keeps its pieces where they are.
std::unique_ptr<btCollisionShape> makeRobotShape(const ShapeSpec& shape, bool inertialFrameGiven) {
  if (shape.kind == ShapeKind::Compound && inertialFrameGiven) return makeCompoundShapeInBodyFrame(shape);
  return makeCollisionShape(shape);
}

}  // namespace

MultiBodyRobot::MultiBodyRobot(const RobotSpec& spec, btMultiBodyDynamicsWorld& world, double timeStep)
    : m_spec(spec), m_world(world), m_timeStep(timeStep) {
  // Check the tree: parents precede children, limits are ordered, motors can push.
  const int n = numJoints();
  for (int i = 0; i < n; ++i) {
    const LinkSpec& link = m_spec.links[static_cast<std::size_t>(i)];
    if (link.parent < -1 || link.parent >= i)
      throw std::invalid_argument("link '" + link.name + "': parent must come first");
    if (!(link.lower <= link.upper)) throw std::invalid_argument("link '" + link.name + "': lower limit above upper");
    if (!(link.mass > 0.0f) || !(link.maxForce >= 0.0) || !(link.maxSpeed > 0.0))
      throw std::invalid_argument("link '" + link.name + "': mass and speed must be positive, force not negative");
    // A link's frame is its centre of mass, which a compound's body frame need not be, unless the
    // frame is a given inertial frame.
    if (link.shape.kind == ShapeKind::Compound && !link.inertia)
      throw std::invalid_argument("link '" + link.name + "': robot links cannot be compound shapes");
    if (link.inertia && !(link.inertia->array() > 0.0f).all())
      throw std::invalid_argument("link '" + link.name + "': inertia must be positive");
  }
  if (m_spec.baseShape.kind == ShapeKind::Compound && !m_spec.baseInertia)
    throw std::invalid_argument("robot '" + m_spec.name + "': the base cannot be a compound shape");

  // The base: fixed when massless, with inertia from its shape otherwise.
  auto baseShape = makeRobotShape(m_spec.baseShape, m_spec.baseInertia.has_value());
  btVector3 baseInertia(0, 0, 0);
  if (m_spec.baseMass > 0.0f && m_spec.baseInertia)
    baseInertia = toBt(*m_spec.baseInertia);
  else if (m_spec.baseMass > 0.0f)
    baseShape->calculateLocalInertia(m_spec.baseMass, baseInertia);
  m_body = std::make_unique<btMultiBody>(n, m_spec.baseMass, baseInertia, m_spec.baseMass <= 0.0f, false);
  m_body->setBaseWorldTransform(toBt(m_spec.basePose));

  // Every link: a fixed, prismatic or revolute joint on its parent.
  std::vector<std::unique_ptr<btCollisionShape>> linkShapes;
  for (int i = 0; i < n; ++i) {
    const LinkSpec& link = m_spec.links[static_cast<std::size_t>(i)];
    auto shape = makeRobotShape(link.shape, link.inertia.has_value());
    btVector3 inertia(0, 0, 0);
    if (link.inertia)
      inertia = toBt(*link.inertia);
    else
      shape->calculateLocalInertia(link.mass, inertia);
    // Bullet's rotParentToThis turns parent-frame vectors into this frame: the inverse of ours.
    const btQuaternion parentToThis = toBt(link.frameRotation.normalized().conjugate());
    if (link.fixed)
      m_body->setupFixed(i, link.mass, inertia, link.parent, parentToThis, toBt(link.parentToJoint),
                         toBt(link.jointToCenter), true);
    else if (link.prismatic)
      m_body->setupPrismatic(i, link.mass, inertia, link.parent, parentToThis, toBt(link.axis.normalized()),
                             toBt(link.parentToJoint), toBt(link.jointToCenter), true);
    else
      m_body->setupRevolute(i, link.mass, inertia, link.parent, parentToThis, toBt(link.axis.normalized()),
                            toBt(link.parentToJoint), toBt(link.jointToCenter), true);
    linkShapes.push_back(std::move(shape));
  }
  m_body->finalizeMultiDof();
  m_body->setCanSleep(false);
  m_body->setHasSelfCollision(false);
  m_body->setLinearDamping(m_spec.linearDamping);
  m_body->setAngularDamping(m_spec.angularDamping);
  m_body->setUseGyroTerm(true);
  m_body->setMaxCoordinateVelocity(std::max(
      1.0, 4.0 * [&] {
        double fastest = 0.0;
        for (const auto& link : m_spec.links) fastest = std::max(fastest, link.maxSpeed);
        return fastest;
      }()));
  m_world.addMultiBody(m_body.get());

  // Colliders: the base first, then one per link, each with its own filter.
  {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m_body.get(), -1);
    collider->setCollisionShape(baseShape.get());
    collider->setWorldTransform(toBt(m_spec.basePose));
    collider->setFriction(m_spec.baseMaterial.friction);
    collider->setRestitution(m_spec.baseMaterial.restitution);
    m_world.addCollisionObject(collider.get(), m_spec.baseCollisionGroup, m_spec.baseCollisionMask);
    m_body->setBaseCollider(collider.get());
    m_colliders.push_back(std::move(collider));
    m_shapes.push_back(std::move(baseShape));
  }
  for (int i = 0; i < n; ++i) {
    const LinkSpec& link = m_spec.links[static_cast<std::size_t>(i)];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m_body.get(), i);
    collider->setCollisionShape(linkShapes[static_cast<std::size_t>(i)].get());
    collider->setFriction(link.material.friction);
    collider->setRestitution(link.material.restitution);
    m_world.addCollisionObject(collider.get(), link.collisionGroup, link.collisionMask);
    m_body->getLink(i).m_collider = collider.get();
    m_colliders.push_back(std::move(collider));
    m_shapes.push_back(std::move(linkShapes[static_cast<std::size_t>(i)]));
  }

  // Limits and position motors.
  m_targets.assign(static_cast<std::size_t>(n), 0.0);
  m_limits.resize(static_cast<std::size_t>(n));
  m_motors.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const LinkSpec& link = m_spec.links[static_cast<std::size_t>(i)];
    if (link.fixed) continue;
    // A continuous joint (infinite limits) has no limit constraint.
    if (std::isfinite(link.lower) && std::isfinite(link.upper)) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(m_body.get(), i, static_cast<btScalar>(link.lower),
                                                                     static_cast<btScalar>(link.upper));
      m_world.addMultiBodyConstraint(limit.get());
      m_limits[static_cast<std::size_t>(i)] = std::move(limit);
    }
    auto motor = std::make_unique<btMultiBodyJointMotor>(m_body.get(), i, 0, 0.0f,
                                                         static_cast<btScalar>(link.maxForce * m_timeStep));
    m_world.addMultiBodyConstraint(motor.get());
    m_motors[static_cast<std::size_t>(i)] = std::move(motor);
    resetJoint(i, std::clamp(0.0, link.lower, link.upper));
  }
  refreshKinematics();
}

MultiBodyRobot::~MultiBodyRobot() {
  for (auto& motor : m_motors)
    if (motor) m_world.removeMultiBodyConstraint(motor.get());
  for (auto& limit : m_limits)
    if (limit) m_world.removeMultiBodyConstraint(limit.get());
  for (auto& collider : m_colliders) m_world.removeCollisionObject(collider.get());
  m_world.removeMultiBody(m_body.get());
}

int MultiBodyRobot::findLink(const std::string& name) const {
  for (int i = 0; i < numJoints(); ++i)
    if (m_spec.links[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

double MultiBodyRobot::jointAngle(int joint) const {
  return m_spec.links[static_cast<std::size_t>(joint)].fixed ? 0.0 : m_body->getJointPos(joint);
}

double MultiBodyRobot::jointVelocity(int joint) const {
  return m_spec.links[static_cast<std::size_t>(joint)].fixed ? 0.0 : m_body->getJointVel(joint);
}

bool MultiBodyRobot::isPrismatic(int joint) const {
  const LinkSpec& link = m_spec.links[static_cast<std::size_t>(joint)];
  return link.prismatic && !link.fixed;
}

void MultiBodyRobot::addJointForce(int joint, double force) {
  if (m_spec.links[static_cast<std::size_t>(joint)].fixed) return;
  m_body->addJointTorque(joint, static_cast<btScalar>(force));
}

bool MultiBodyRobot::addExternalForce(int link, const Eigen::Vector3f& point, const Eigen::Vector3f& force) {
  // The frame's origin is the centre of mass, so the torque is (point − origin) × force.
  if (link < 0 && m_spec.baseMass <= 0.0f) return false;
  const Eigen::Vector3f torque = (point - linkPose(link).position).cross(force);
  if (link < 0) {
    m_body->addBaseForce(toBt(force));
    m_body->addBaseTorque(toBt(torque));
  } else {
    m_body->addLinkForce(link, toBt(force));
    m_body->addLinkTorque(link, toBt(torque));
  }
  return true;
}

void MultiBodyRobot::setMotorTarget(int joint, double angle) {
  // The motor chases the clamped target at bounded speed: velocity gain·error/dt, at most maxSpeed.
  const LinkSpec& link = m_spec.links[static_cast<std::size_t>(joint)];
  if (link.fixed) return;
  const double target = std::clamp(angle, link.lower, link.upper);
  m_targets[static_cast<std::size_t>(joint)] = target;
  btMultiBodyJointMotor& motor = *m_motors[static_cast<std::size_t>(joint)];
  motor.setPositionTarget(static_cast<btScalar>(target), static_cast<btScalar>(m_spec.positionGain));
  motor.setVelocityTarget(0.0f, 1.0f);
  motor.setErp(1.0f);
  motor.setRhsClamp(static_cast<btScalar>(link.maxSpeed));
  motor.setMaxAppliedImpulse(static_cast<btScalar>(link.maxForce * m_timeStep));
}

void MultiBodyRobot::setMaxForce(int joint, double force) {
  m_spec.links[static_cast<std::size_t>(joint)].maxForce = force;
  setMotorTarget(joint, m_targets[static_cast<std::size_t>(joint)]);
}

void MultiBodyRobot::resetJoint(int joint, double angle) {
  const LinkSpec& link = m_spec.links[static_cast<std::size_t>(joint)];
  if (link.fixed) return;
  const double clamped = std::clamp(angle, link.lower, link.upper);
  m_body->setJointPos(joint, static_cast<btScalar>(clamped));
  m_body->setJointVel(joint, 0.0f);
  setMotorTarget(joint, clamped);
  refreshKinematics();
}

void MultiBodyRobot::resetBase(const Pose& pose) {
  m_body->setBaseWorldTransform(toBt(pose));
  m_body->setBaseVel(btVector3(0, 0, 0));
  m_body->setBaseOmega(btVector3(0, 0, 0));
  refreshKinematics();
}

void MultiBodyRobot::linkVelocities(std::vector<Eigen::Vector3f>& linear, std::vector<Eigen::Vector3f>& angular) const {
  // Featherstone's tree velocities are in each link's frame (the base's in the world); the
  // colliders' bases turn the links' into world coordinates.
  const int n = numJoints();
  btAlignedObjectArray<btVector3> omega, velocity;
  omega.resize(n + 1);
  velocity.resize(n + 1);
  m_body->compTreeLinkVelocities(&omega[0], &velocity[0]);
  linear.resize(static_cast<std::size_t>(n + 1));
  angular.resize(static_cast<std::size_t>(n + 1));
  linear[0] = fromBt(m_body->getBaseVel());
  angular[0] = fromBt(m_body->getBaseOmega());
  for (int i = 0; i < n; ++i) {
    const btMatrix3x3& basis = m_colliders[static_cast<std::size_t>(i + 1)]->getWorldTransform().getBasis();
    linear[static_cast<std::size_t>(i + 1)] = fromBt(basis * velocity[i + 1]);
    angular[static_cast<std::size_t>(i + 1)] = fromBt(basis * omega[i + 1]);
  }
}

void MultiBodyRobot::refreshKinematics() {
  // Recompute every cached link transform and collider pose from the joint angles.
  btAlignedObjectArray<btQuaternion> worldToLocal;
  btAlignedObjectArray<btVector3> localOrigin;
  worldToLocal.resize(numJoints() + 1);
  localOrigin.resize(numJoints() + 1);
  m_body->forwardKinematics(worldToLocal, localOrigin);
  m_body->updateCollisionObjectWorldTransforms(worldToLocal, localOrigin);
}

void MultiBodyRobot::setCollisionMask(int link, int mask) {
  // Re-adding the collider makes the broadphase re-test pairs that already overlap.
  btMultiBodyLinkCollider& collider = *m_colliders[static_cast<std::size_t>(link + 1)];
  const int group = link >= 0 ? m_spec.links[static_cast<std::size_t>(link)].collisionGroup : m_spec.baseCollisionGroup;
  m_world.removeCollisionObject(&collider);
  m_world.addCollisionObject(&collider, group, mask);
  if (link >= 0)
    m_spec.links[static_cast<std::size_t>(link)].collisionMask = mask;
  else
    m_spec.baseCollisionMask = mask;
}

Eigen::Vector3f MultiBodyRobot::jointPivot(int joint) const {
  // The link's centre minus its joint-to-centre offset, turned into the world.
  const Pose pose = linkPose(joint);
  return pose.position - pose.orientation * m_spec.links[static_cast<std::size_t>(joint)].jointToCenter;
}

Eigen::Vector3f MultiBodyRobot::jointAxis(int joint) const {
  return linkPose(joint).orientation * m_spec.links[static_cast<std::size_t>(joint)].axis.normalized();
}

Pose MultiBodyRobot::linkPose(int link) const {
  if (link < 0) return fromBt(m_body->getBaseWorldTransform());
  return fromBt(m_colliders[static_cast<std::size_t>(link + 1)]->getWorldTransform());
}

Eigen::Vector3f MultiBodyRobot::linkPointToWorld(int link, const Eigen::Vector3f& local) const {
  const Pose pose = linkPose(link);
  return pose.position + pose.orientation * local;
}

std::vector<core::BodyVisual> MultiBodyRobot::visuals() const {
  std::vector<core::BodyVisual> out;
  out.push_back(shapeVisual(m_spec.baseShape, m_spec.name + "/base", m_spec.baseColor));
  for (const LinkSpec& link : m_spec.links)
    out.push_back(shapeVisual(link.shape, m_spec.name + "/" + link.name, link.color));
  return out;
}

void MultiBodyRobot::appendPoses(std::vector<Pose>& out) const {
  for (int link = -1; link < numJoints(); ++link) out.push_back(linkPose(link));
}

void MultiBodyRobot::saveState(core::BinaryWriter& out) const {
  // A floating base first: its raw rotation, position and velocities (fixed bases write nothing).
  if (m_spec.baseMass > 0.0f) {
    const btQuaternion& q = m_body->getWorldToBaseRot();
    for (int k = 0; k < 4; ++k) out.write<float>(q[k]);
    for (const btVector3& v : {m_body->getBasePos(), m_body->getBaseVel(), m_body->getBaseOmega()})
      for (int k = 0; k < 3; ++k) out.write<float>(v[k]);
  }
  out.write<std::int32_t>(numJoints());
  for (int i = 0; i < numJoints(); ++i) {
    const bool fixed = m_spec.links[static_cast<std::size_t>(i)].fixed;
    out.write<float>(fixed ? 0.0f : m_body->getJointPos(i));
    out.write<float>(fixed ? 0.0f : m_body->getJointVel(i));
    out.write<double>(m_targets[static_cast<std::size_t>(i)]);
  }
}

void MultiBodyRobot::loadState(core::BinaryReader& in) {
  // Read everything first, then apply: base, angles, velocities, motor targets, cached kinematics.
  std::array<float, 13> base{};
  if (m_spec.baseMass > 0.0f)
    for (float& value : base) {
      value = in.read<float>();
      if (!std::isfinite(value)) in.corrupt("robot base state");
    }
  if (in.read<std::int32_t>() != numJoints()) in.corrupt("robot joint count");
  std::vector<float> angles, speeds;
  std::vector<double> targets;
  for (int i = 0; i < numJoints(); ++i) {
    angles.push_back(in.read<float>());
    speeds.push_back(in.read<float>());
    targets.push_back(in.read<double>());
    if (!std::isfinite(angles.back()) || !std::isfinite(speeds.back()) || !std::isfinite(targets.back()))
      in.corrupt("robot joint state");
  }
  if (m_spec.baseMass > 0.0f) {
    m_body->setWorldToBaseRot(btQuaternion(base[0], base[1], base[2], base[3]));
    m_body->setBasePos(btVector3(base[4], base[5], base[6]));
    m_body->setBaseVel(btVector3(base[7], base[8], base[9]));
    m_body->setBaseOmega(btVector3(base[10], base[11], base[12]));
  }
  for (int i = 0; i < numJoints(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (m_spec.links[k].fixed) continue;
    m_body->setJointPos(i, angles[k]);
    m_body->setJointVel(i, speeds[k]);
    setMotorTarget(i, targets[k]);
  }
  refreshKinematics();
}

}  // namespace dojo::sim
