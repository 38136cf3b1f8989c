// World: the Bullet setup every scene shares.
//
// 1. A btMultiBodyDynamicsWorld with a Dbvt broadphase and the multibody constraint solver.
// 2. step() advances exactly one fixed time step (stepSimulation with no substep accumulator), so
//    a world's trajectory depends only on its state, never on wall-clock remainders.
// 3. Dynamic bodies never sleep, so deactivation timers are not hidden state.
// 4. A compound body's rigid body moves in its principal frame (centroid, principal axes; mass
//    split by volume, inertia exact from the pieces); the world converts to and from the body
//    frame of the spec wherever a pose goes in or out. Other bodies' frames are their own.
// 5. saveState() stores transforms as their raw basis and origin, so a restore is bit-exact; it
//    also drops cached contacts, which a restore cannot reproduce (scenes that need exact
//    restores keep contacts out of their snapshots' reach, see the scene READMEs).
#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "core/base/input_error.h"
#include "core/sim/bullet_convert.h"
#include "core/sim/compound_shape.h"
#include "core/sim/convex_hull.h"
#include "core/sim/mass_properties.h"

namespace dojo::sim {

using detail::fromBt;
using detail::toBt;

namespace {
constexpr std::uint32_t kStateVersion = 1;

void writeTransform(core::BinaryWriter& out, const btTransform& t) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.write<float>(t.getBasis()[r][c]);
  for (int k = 0; k < 3; ++k) out.write<float>(t.getOrigin()[k]);
}

btTransform readTransform(core::BinaryReader& in) {
  btMatrix3x3 basis;
  btVector3 origin;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) basis[r][c] = in.read<float>();
  for (int k = 0; k < 3; ++k) origin[k] = in.read<float>();
  for (int r = 0; r < 3; ++r)
    if (!std::isfinite(basis[r].length2()) || !std::isfinite(origin[r])) in.corrupt("body transform");
  return btTransform(basis, origin);
}

void writeVector(core::BinaryWriter& out, const btVector3& v) {
  for (int k = 0; k < 3; ++k) out.write<float>(v[k]);
}

btVector3 readVector(core::BinaryReader& in) {
  btVector3 v;
  for (int k = 0; k < 3; ++k) {
    v[k] = in.read<float>();
    if (!std::isfinite(v[k])) in.corrupt("body velocity");
  }
  return v;
}
}  // namespace

// A body-frame world transform as its rigid body's (the principal frame for compounds), and back.
btTransform World::toRigid(const Body& body, const btTransform& t) {
  return body.hasFrameOffset ? t * toBt(body.rigidFrame) : t;
}
btTransform World::toBody(const Body& body, const btTransform& t) {
  return body.hasFrameOffset ? t * toBt(body.rigidFrame).inverse() : t;
}

std::unique_ptr<btCollisionShape> makeCollisionShape(const ShapeSpec& shape) {
  const Eigen::Vector3f& s = shape.size;
  switch (shape.kind) {
    case ShapeKind::Box:
      return std::make_unique<btBoxShape>(btVector3(s.x() / 2, s.y() / 2, s.z() / 2));
    case ShapeKind::Sphere:
      return std::make_unique<btSphereShape>(s.x());
    case ShapeKind::Cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(s.x(), s.x(), s.y() / 2));
    case ShapeKind::Capsule:
      return std::make_unique<btCapsuleShapeZ>(s.x(), s.y());
    case ShapeKind::Plane:
      return std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0f);
    case ShapeKind::ConvexMesh:
      if (!pointsSpanVolume(shape.vertices))
        throw std::invalid_argument("a convex mesh needs at least 4 points that are not coplanar");
      return makeConvexHullShape(shape.vertices);
    case ShapeKind::Compound:
      return makeCompoundShape(shape);
  }
  throw std::invalid_argument("unknown shape");
}

World::World(const WorldSettings& settings) : m_settings(settings) {
  // The standard multibody setup.
  m_collisionConfig = std::make_unique<btDefaultCollisionConfiguration>();
  m_dispatcher = std::make_unique<btCollisionDispatcher>(m_collisionConfig.get());
  m_broadphase = std::make_unique<btDbvtBroadphase>();
  m_solver = std::make_unique<btMultiBodyConstraintSolver>();
  m_world = std::make_unique<btMultiBodyDynamicsWorld>(m_dispatcher.get(), m_broadphase.get(), m_solver.get(),
                                                       m_collisionConfig.get());
  m_world->setGravity(toBt(m_settings.gravity));
  m_world->getSolverInfo().m_numIterations = m_settings.solverIterations;
  m_world->getSolverInfo().m_timeStep = static_cast<btScalar>(m_settings.timeStep);
}

World::~World() {
  // Robots remove their own parts; bodies leave the world before they are freed.
  m_robots.clear();
  for (Body& body : m_bodies) m_world->removeRigidBody(body.body.get());
}

int World::addBody(const BodySpec& spec) {
  if (!(spec.mass >= 0.0f) || !spec.shape.size.allFinite() || (spec.shape.size.array() < 0.0f).any())
    throw std::invalid_argument("body '" + spec.name + "': bad mass or size");
  if (spec.shape.kind == ShapeKind::Plane && spec.mass > 0.0f)
    throw std::invalid_argument("body '" + spec.name + "': a plane must be static");

  // Shape, inertia and the rigid body at its start pose.
  Body body;
  body.spec = spec;
  body.shape = makeCollisionShape(spec.shape);
  btVector3 inertia(0, 0, 0);
  if (spec.shape.kind == ShapeKind::Compound) {
    // The principal frame: mass split by volume, exact inertia from the pieces.
    const PrincipalFrame frame = principalFrame(spec.shape);
    body.rigidFrame = frame.pose;
    body.hasFrameOffset = true;
    if (spec.mass > 0.0f)
      for (int k = 0; k < 3; ++k) inertia[k] = static_cast<btScalar>(spec.mass / frame.volume * frame.moments[k]);
  } else if (spec.mass > 0.0f) {
    body.shape->calculateLocalInertia(spec.mass, inertia);
  }
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, body.shape.get(), inertia);
  info.m_startWorldTransform = toRigid(body, toBt(spec.pose));
  info.m_friction = spec.material.friction;
  info.m_restitution = spec.material.restitution;
  info.m_rollingFriction = spec.material.rollingFriction;
  body.body = std::make_unique<btRigidBody>(info);
  if (spec.mass > 0.0f) body.body->setActivationState(DISABLE_DEACTIVATION);
  m_world->addRigidBody(body.body.get(), spec.collisionGroup, spec.collisionMask);
  m_bodies.push_back(std::move(body));
  return numBodies() - 1;
}

int World::addRobot(const RobotSpec& spec) {
  m_robots.push_back(std::make_unique<MultiBodyRobot>(spec, *m_world, m_settings.timeStep));
  return numRobots() - 1;
}

int World::findBody(const std::string& name) const {
  for (int i = 0; i < numBodies(); ++i)
    if (m_bodies[static_cast<std::size_t>(i)].spec.name == name) return i;
  return -1;
}

Pose World::bodyPose(int body) const {
  const Body& b = m_bodies[static_cast<std::size_t>(body)];
  return fromBt(toBody(b, b.body->getWorldTransform()));
}

void World::setBodyPose(int body, const Pose& pose) {
  const Body& b = m_bodies[static_cast<std::size_t>(body)];
  btRigidBody& rigid = *b.body;
  rigid.setWorldTransform(toRigid(b, toBt(pose)));
  rigid.setInterpolationWorldTransform(rigid.getWorldTransform());
  rigid.setLinearVelocity(btVector3(0, 0, 0));
  rigid.setAngularVelocity(btVector3(0, 0, 0));
  rigid.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  rigid.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  if (rigid.getBroadphaseHandle()) m_world->updateSingleAabb(&rigid);
}

Eigen::Vector3f World::bodyLinearVelocity(int body) const {
  return fromBt(m_bodies[static_cast<std::size_t>(body)].body->getLinearVelocity());
}

void World::step() {
  // One fixed step: maxSubSteps = 0 makes Bullet take the given step as is.
  m_world->stepSimulation(static_cast<btScalar>(m_settings.timeStep), 0, static_cast<btScalar>(m_settings.timeStep));
  m_time += m_settings.timeStep;
}

std::vector<core::BodyVisual> World::visuals() const {
  std::vector<core::BodyVisual> out;
  for (const Body& body : m_bodies) out.push_back(shapeVisual(body.spec.shape, body.spec.name, body.spec.color));
  for (const auto& robot : m_robots)
    for (auto& visual : robot->visuals()) out.push_back(std::move(visual));
  return out;
}

void World::poses(std::vector<Pose>& out) const {
  out.clear();
  for (const Body& body : m_bodies) out.push_back(fromBt(toBody(body, body.body->getWorldTransform())));
  for (const auto& robot : m_robots) robot->appendPoses(out);
}

bool World::applyExternalForce(int drawable, const Eigen::Vector3f& point, const Eigen::Vector3f& force) {
  // Rigid bodies: a force at a point relative to the centre of mass (cleared after each step).
  if (drawable < 0) return false;
  if (drawable < numBodies()) {
    btRigidBody& body = *m_bodies[static_cast<std::size_t>(drawable)].body;
    if (body.getInvMass() <= 0.0f) return false;
    body.activate(true);
    body.applyForce(toBt(force), toBt(point) - body.getCenterOfMassPosition());
    return true;
  }
  // Robots: the drawable is a base or a link; Bullet clears these forces after each step too.
  int index = drawable - numBodies();
  for (auto& robot : m_robots) {
    const int count = robot->numJoints() + 1;
    if (index < count) return robot->addExternalForce(index - 1, point, force);
    index -= count;
  }
  return false;
}

void World::saveState(core::BinaryWriter& out) const {
  // Layout: version, clock, every body (transform, velocities), every robot.
  out.write<std::uint32_t>(kStateVersion);
  out.write<double>(m_time);
  out.write<std::int32_t>(numBodies());
  for (const Body& body : m_bodies) {
    writeTransform(out, body.body->getWorldTransform());
    writeVector(out, body.body->getLinearVelocity());
    writeVector(out, body.body->getAngularVelocity());
  }
  out.write<std::int32_t>(numRobots());
  for (const auto& robot : m_robots) robot->saveState(out);
}

void World::loadState(core::BinaryReader& in) {
  if (in.read<std::uint32_t>() != kStateVersion) in.corrupt("world state version");
  const double time = in.read<double>();
  if (!std::isfinite(time)) in.corrupt("world clock");
  if (in.read<std::int32_t>() != numBodies()) in.corrupt("world body count");
  for (Body& body : m_bodies) {
    const btTransform transform = readTransform(in);
    const btVector3 linear = readVector(in);
    const btVector3 angular = readVector(in);
    btRigidBody& rigid = *body.body;
    rigid.setWorldTransform(transform);
    rigid.setInterpolationWorldTransform(transform);
    rigid.setLinearVelocity(linear);
    rigid.setAngularVelocity(angular);
    rigid.setInterpolationLinearVelocity(linear);
    rigid.setInterpolationAngularVelocity(angular);
    rigid.clearForces();
    if (rigid.getBroadphaseHandle()) m_world->updateSingleAabb(&rigid);
  }
  if (in.read<std::int32_t>() != numRobots()) in.corrupt("world robot count");
  for (auto& robot : m_robots) robot->loadState(in);
  m_time = time;
  clearContactCache();
}

namespace {
// Keeps the deepest point of one pair's closest-point query.
struct DeepestPoint : btCollisionWorld::ContactResultCallback {
  float distance = std::numeric_limits<float>::infinity();
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    distance = std::min(distance, static_cast<float>(point.getDistance()));
    return 0;
  }
};
}  // namespace

std::vector<ContactPair> World::contactPairs(float margin) const {
  // Every collider in order: bodies, then each robot's base and links.
  std::vector<std::pair<ColliderRef, btCollisionObject*>> colliders;
  std::size_t count = static_cast<std::size_t>(numBodies());
  for (int r = 0; r < numRobots(); ++r) count += static_cast<std::size_t>(robot(r).numJoints() + 1);
  colliders.reserve(count);
  for (int b = 0; b < numBodies(); ++b)
    colliders.push_back({{.body = b}, m_bodies[static_cast<std::size_t>(b)].body.get()});
  for (int r = 0; r < numRobots(); ++r)
    for (int link = -1; link < robot(r).numJoints(); ++link)
      colliders.push_back({{.robot = r, .link = link}, const_cast<btMultiBodyLinkCollider*>(&robot(r).collider(link))});

  // A closest-point query per pair whose bounding boxes, grown by the margin, meet.
  std::vector<ContactPair> out;
  for (std::size_t i = 0; i < colliders.size(); ++i) {
    btVector3 minA, maxA;
    colliders[i].second->getCollisionShape()->getAabb(colliders[i].second->getWorldTransform(), minA, maxA);
    for (std::size_t j = i + 1; j < colliders.size(); ++j) {
      const ColliderRef& a = colliders[i].first;
      const ColliderRef& b = colliders[j].first;
      if (a.robot >= 0 && a.robot == b.robot) continue;
      btVector3 minB, maxB;
      colliders[j].second->getCollisionShape()->getAabb(colliders[j].second->getWorldTransform(), minB, maxB);
      const btVector3 grow(margin, margin, margin);
      if (!TestAabbAgainstAabb2(minA - grow, maxA + grow, minB, maxB)) continue;
      DeepestPoint deepest;
      deepest.m_closestDistanceThreshold = margin;
      m_world->contactPairTest(colliders[i].second, colliders[j].second, deepest);
      if (deepest.distance <= margin) out.push_back({.a = a, .b = b, .penetration = -deepest.distance});
    }
  }
  return out;
}

void World::touchingParts(int body, float margin, std::vector<std::vector<std::uint8_t>>& touching) const {
  // Reset the flags, then mark each robot part that shares a manifold point with the body.
  touching.resize(static_cast<std::size_t>(numRobots()));
  for (int r = 0; r < numRobots(); ++r)
    touching[static_cast<std::size_t>(r)].assign(static_cast<std::size_t>(robot(r).numJoints() + 1), 0);
  const btCollisionObject* target = m_bodies[static_cast<std::size_t>(body)].body.get();
  for (int m = 0; m < m_dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = m_dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (manifold->getBody0() == target)
      other = manifold->getBody1();
    else if (manifold->getBody1() == target)
      other = manifold->getBody0();
    if (!other) continue;
    const auto* collider = btMultiBodyLinkCollider::upcast(other);
    if (!collider) continue;
    bool close = false;
    for (int p = 0; p < manifold->getNumContacts() && !close; ++p)
      close = manifold->getContactPoint(p).getDistance() <= margin;
    if (!close) continue;
    for (int r = 0; r < numRobots(); ++r)
      if (&robot(r).multiBody() == collider->m_multiBody) {
        touching[static_cast<std::size_t>(r)][static_cast<std::size_t>(collider->m_link + 1)] = 1;
        break;
      }
  }
}

void World::updatePairs() {
  m_world->updateAabbs();
  m_world->computeOverlappingPairs();
}

void World::clearContactCache() {
  // Forget every persistent manifold (their warm-start impulses cannot be restored).
  btOverlappingPairCache* pairs = m_world->getBroadphase()->getOverlappingPairCache();
  btBroadphasePairArray& array = pairs->getOverlappingPairArray();
  for (int i = 0; i < array.size(); ++i) pairs->cleanOverlappingPair(array[i], m_dispatcher.get());
}

}  // namespace dojo::sim
