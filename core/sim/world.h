#pragma once
// World: a Bullet multibody dynamics world stepped at a fixed time step, with named rigid bodies
// and Featherstone robots, pose snapshots for the viewport and exact state save/restore.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/binary_io.h"
#include "core/sim/multibody_robot.h"
#include "core/sim/shapes.h"
#include "core/sim/stability_bounds.h"

class btCollisionShape;
class btRigidBody;
class btTransform;
class btDefaultCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btMultiBodyConstraintSolver;
class btMultiBodyDynamicsWorld;

namespace dojo::sim {

/// Collision filter groups; a body collides with another when each one's group is in the other's mask.
namespace collision {
/// Static scenery (tables, floors).
inline constexpr int kStatic = 1 << 0;
/// Movable objects (boxes to grasp).
inline constexpr int kObject = 1 << 1;
/// Robot links.
inline constexpr int kRobot = 1 << 2;
/// Every group.
inline constexpr int kAll = -1;
}  // namespace collision

/// The physics settings of a world.
struct WorldSettings {
  /// Gravitational acceleration, m/s², any finite vector.
  Eigen::Vector3f gravity = Eigen::Vector3f(0.0f, 0.0f, -9.81f);
  /// Fixed physics time step, s, in [1e-4, 0.1] (1/240 is 240 Hz).
  double timeStep = 1.0 / 240.0;
  /// Constraint solver iterations per step, in [1, 1000].
  int solverIterations = 50;
};

/// What a rigid body is made of and where it starts.
struct BodySpec {
  /// Unique name within the world.
  std::string name;
  ShapeSpec shape;
  Material material;
  /// Mass in kg (> 0), or 0 for a static body.
  float mass = 0.0f;
  /// RGBA drawing colour in [0, 1].
  Eigen::Vector4f color = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.0f);
  /// Initial pose.
  Pose pose;
  /// Collision group (one of collision::k...) and the mask of groups it collides with.
  int collisionGroup = collision::kObject;
  int collisionMask = collision::kAll;
};

/// One collider of a world: a rigid body, or a robot's link.
struct ColliderRef {
  /// Body index, or −1 for a robot part.
  int body = -1;
  /// Robot index, or −1 for a body.
  int robot = -1;
  /// Link index within the robot, −1 for its base (unused for bodies).
  int link = -1;
};

/// Two colliders that touch, overlap or are closer than a margin.
struct ContactPair {
  ColliderRef a;
  ColliderRef b;
  /// Deepest penetration between the two, m: positive when they overlap, ≤ 0 for a gap of that size.
  float penetration = 0.0f;
};

/// A Bullet world. Not copyable; one owner (one env copy) steps it.
class World {
 public:
  /// Creates an empty world with the given settings.
  explicit World(const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The settings in use.
  const WorldSettings& settings() const { return m_settings; }

  /// Adds a rigid body and returns its index; throws std::invalid_argument for a bad spec.
  int addBody(const BodySpec& spec);
  /// Builds a robot from its spec, adds it and returns its index.
  int addRobot(const RobotSpec& spec);

  /// Number of rigid bodies.
  int numBodies() const { return static_cast<int>(m_bodies.size()); }
  /// The spec a body was made from.
  const BodySpec& bodySpec(int body) const { return m_bodies[static_cast<std::size_t>(body)].spec; }
  /// Index of the body with this name, or −1.
  int findBody(const std::string& name) const;
  /// The body's current pose.
  Pose bodyPose(int body) const;
  /// Moves a body (static or dynamic) to a pose and, for dynamic bodies, zeroes its velocity.
  void setBodyPose(int body, const Pose& pose);
  /// Linear velocity of a dynamic body's centre of mass, m/s (zero for static bodies).
  Eigen::Vector3f bodyLinearVelocity(int body) const;

  /// Number of robots.
  int numRobots() const { return static_cast<int>(m_robots.size()); }
  /// Robot r.
  MultiBodyRobot& robot(int r) { return *m_robots[static_cast<std::size_t>(r)]; }
  const MultiBodyRobot& robot(int r) const { return *m_robots[static_cast<std::size_t>(r)]; }

  /// After a step: true when any body, robot base or link is beyond `bounds` (speed, angular or
  /// joint speed, distance from the origin) or not finite, with `reason` naming the first one found
  /// and the value ("body 'cube' speed 3.1e+04 m/s > 1000"); false leaves `reason` untouched.
  /// Reads Bullet's state only (world_stability.cpp); allocates nothing unless it finds something.
  bool findInstability(const StabilityBounds& bounds, std::string& reason) const;

  /// Advances one fixed time step (no interpolation, no accumulated remainder).
  void step();
  /// Simulated time since construction, s.
  double time() const { return m_time; }

  /// One visual per body, then one per link of every robot (base first), in that order.
  std::vector<core::BodyVisual> visuals() const;
  /// Poses in the order of visuals(); resizes `out` only when the count changes.
  void poses(std::vector<Pose>& out) const;
  /// Applies `force` (N, world) at `point` (m, world) to drawable `drawable` (visuals() order: bodies,
  /// then each robot's base and links) during the next step only; false for an index out of range,
  /// a static body or a fixed robot base.
  bool applyExternalForce(int drawable, const Eigen::Vector3f& point, const Eigen::Vector3f& force);

  /// Writes every dynamic quantity (body poses and velocities, joint angles, velocities and
  /// motor targets, the clock) so that loadState() continues the same trajectory.
  void saveState(core::BinaryWriter& out) const;
  /// Reads saveState() of a world built the same way; throws InputError on a mismatch.
  void loadState(core::BinaryReader& in);
  /// Every pair of colliders whose surfaces are closer than `margin` m (≥ 0) at the current poses,
  /// ignoring collision filters, except a robot's parts against each other; `a` comes before `b`
  /// in collider order (bodies, then each robot's base and links), pairs in that order.
  std::vector<ContactPair> contactPairs(float margin) const;
  /// After a step: for every robot, which of its parts (base first, then the links) touch body
  /// `body` — a contact point of the last step's collision detection within `margin` m (≥ 0).
  /// Reads the dispatcher's manifolds, so it costs one pass over the touching pairs; `touching`
  /// is resized to numRobots() lists of numJoints() + 1 flags.
  void touchingParts(int body, float margin, std::vector<std::vector<std::uint8_t>>& touching) const;
  /// Finds the broadphase pairs of the current poses now (as the next step would), so that pairs
  /// that always overlap (everything against an infinite plane) exist in construction order.
  void updatePairs();
  /// Drops cached contact points so that the next step starts without warm-start data.
  void clearContactCache();

 private:
  struct Body {
    BodySpec spec;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btRigidBody> body;
    /// Compound bodies: the rigid body's (principal) frame in the body frame.
    bool hasFrameOffset = false;
    Pose rigidFrame;
  };
  static btTransform toRigid(const Body& body, const btTransform& t);
  static btTransform toBody(const Body& body, const btTransform& t);

  WorldSettings m_settings;
  std::unique_ptr<btDefaultCollisionConfiguration> m_collisionConfig;
  std::unique_ptr<btCollisionDispatcher> m_dispatcher;
  std::unique_ptr<btBroadphaseInterface> m_broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> m_solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> m_world;
  std::vector<Body> m_bodies;
  std::vector<std::unique_ptr<MultiBodyRobot>> m_robots;
  double m_time = 0.0;
};

/// A Bullet collision shape for a shape spec (the caller owns it).
std::unique_ptr<btCollisionShape> makeCollisionShape(const ShapeSpec& shape);

}  // namespace dojo::sim
