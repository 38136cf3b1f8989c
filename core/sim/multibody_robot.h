#pragma once
// MultiBodyRobot: a Featherstone btMultiBody tree of revolute and prismatic joints on a base, with
// joint limits and position-controlled motors of bounded force and speed.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/base/binary_io.h"
#include "core/sim/shapes.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyJointMotor;
class btMultiBodyJointLimitConstraint;
class btMultiBodyLinkCollider;
class btCollisionShape;

namespace dojo::sim {

/// One link: a rigid body on its parent by a revolute joint (the default), a prismatic (sliding)
/// joint or a fixed one. Units follow the joint: rad, N·m and rad/s for revolute joints, m, N and
/// m/s for prismatic ones.
struct LinkSpec {
  /// Unique name within the robot ("left_elbow").
  std::string name;
  /// Index of the parent link in RobotSpec::links, or −1 for the base; parents come first.
  int parent = -1;
  ShapeSpec shape;
  Material material;
  /// Mass in kg, > 0.
  float mass = 0.1f;
  /// RGBA drawing colour in [0, 1].
  Eigen::Vector4f color = Eigen::Vector4f(0.8f, 0.8f, 0.8f, 1.0f);
  /// Unit joint axis, in this link's frame (the parent's frame turned by `frameRotation`; with the
  /// default identity the frames coincide at zero angle): the hinge axis, or the direction a
  /// prismatic link slides in as its position grows.
  Eigen::Vector3f axis = Eigen::Vector3f::UnitY();
  /// The link frame's orientation in the parent's frame at zero joint position (its columns are the
  /// link's x, y, z axes in parent coordinates). Identity keeps the frames aligned; a rotation puts a
  /// link off the parent's axes, as a leg at an azimuth or a URDF joint origin's rpy does.
  Eigen::Quaternionf frameRotation = Eigen::Quaternionf::Identity();
  /// From the parent's centre of mass to the joint, in the parent's frame, m.
  Eigen::Vector3f parentToJoint = Eigen::Vector3f::Zero();
  /// From the joint to this link's centre of mass (its shape's centre), in this link's frame, m.
  Eigen::Vector3f jointToCenter = Eigen::Vector3f::Zero();
  /// Joint limits, rad (prismatic: m), lower ≤ upper; both infinite: no limit (a continuous joint).
  double lower = -3.14159;
  double upper = 3.14159;
  /// Largest motor torque, N·m (prismatic: force, N), ≥ 0 (0: a passive joint).
  double maxForce = 10.0;
  /// Largest joint speed the motor commands, rad/s (prismatic: m/s), > 0.
  double maxSpeed = 3.0;
  /// Collision group and mask of the link's collider (see collision::k...).
  int collisionGroup = 1 << 2;
  int collisionMask = 0;
  /// A fixed joint instead of a revolute one (no motor, no limits; its angle reads 0).
  bool fixed = false;
  /// A prismatic joint instead of a revolute one: the link slides along `axis` (ignored when fixed).
  bool prismatic = false;
  /// Principal moments of inertia about the link frame's axes, kg·m² (all > 0), when the link frame
  /// is a given inertial frame (URDF); unset: computed from the shape. With it set the shape may be
  /// a compound whose pieces are placed directly in the link frame.
  std::optional<Eigen::Vector3f> inertia;
};

/// A whole robot: a base (fixed when its mass is 0) and its links.
struct RobotSpec {
  /// Name, used to prefix link names in drawings.
  std::string name = "robot";
  ShapeSpec baseShape;
  Material baseMaterial;
  /// Base mass in kg; 0 fixes the base in place.
  float baseMass = 0.0f;
  Eigen::Vector4f baseColor = Eigen::Vector4f(0.8f, 0.8f, 0.8f, 1.0f);
  /// Pose of the base's centre.
  Pose basePose;
  /// Principal moments of inertia of the base about its frame's axes, kg·m² (as LinkSpec::inertia).
  std::optional<Eigen::Vector3f> baseInertia;
  /// Collision group and mask of the base's collider.
  int baseCollisionGroup = 1 << 2;
  int baseCollisionMask = 0;
  std::vector<LinkSpec> links;
  /// Motor position gain: the fraction of the angle error the motor tries to remove per step, in (0, 1].
  double positionGain = 0.3;
  /// Velocity damping of a floating base and its links per second, in [0, 1] (Bullet's btMultiBody
  /// linear and angular damping; 0 for none).
  float linearDamping = 0.0f;
  float angularDamping = 0.0f;
};

/// A robot in a World; joints are numbered like RobotSpec::links (fixed links count as joints
/// whose angle is always 0 and whose motor calls are ignored). A joint's position q is an angle
/// in rad for revolute joints and a displacement in m for prismatic ones; every call below takes
/// and returns q in its joint's unit.
class MultiBodyRobot {
 public:
  /// Builds the robot into `world`, whose fixed step is `timeStep` s (it converts motor torque to
  /// impulse); throws std::invalid_argument for an inconsistent spec.
  MultiBodyRobot(const RobotSpec& spec, btMultiBodyDynamicsWorld& world, double timeStep);
  ~MultiBodyRobot();
  MultiBodyRobot(const MultiBodyRobot&) = delete;
  MultiBodyRobot& operator=(const MultiBodyRobot&) = delete;

  /// The spec it was built from.
  const RobotSpec& spec() const { return m_spec; }
  /// Number of joints (= links).
  int numJoints() const { return static_cast<int>(m_spec.links.size()); }
  /// Index of the link with this name, or −1.
  int findLink(const std::string& name) const;

  /// Current joint position q: angle in rad, or displacement in m for a prismatic joint.
  double jointAngle(int joint) const;
  /// Current joint position q (the same as jointAngle; the name for prismatic joints), rad or m.
  double jointPosition(int joint) const { return jointAngle(joint); }
  /// Current joint speed, rad/s or m/s.
  double jointVelocity(int joint) const;
  /// True for a prismatic joint.
  bool isPrismatic(int joint) const;
  /// The motor's target position, rad or m.
  double motorTarget(int joint) const { return m_targets[static_cast<std::size_t>(joint)]; }
  /// Sets the motor's target position, clamped to the joint limits; rad or m.
  void setMotorTarget(int joint, double angle);
  /// Sets the largest motor torque or force, N·m or N (> 0).
  void setMaxForce(int joint, double force);
  /// Adds a generalised force (N·m for revolute, N along the axis for prismatic joints) on the
  /// joint for the next step only (Bullet clears applied forces after each step).
  void addJointForce(int joint, double force);
  /// Adds a force (N, world) at a world point (m) on link `link` (−1: the base) for the next step
  /// only, as a force at the centre of mass plus its torque; false for a fixed base.
  bool addExternalForce(int link, const Eigen::Vector3f& point, const Eigen::Vector3f& force);
  /// Teleports a joint to a position (clamped to its limits) at rest, and makes it the motor target.
  void resetJoint(int joint, double angle);

  /// Teleports a floating base to a pose at rest (a fixed base only moves); joints keep their angles.
  void resetBase(const Pose& pose);
  /// World linear and angular velocities of the base's and every link's centre of mass, m/s and
  /// rad/s: index 0 is the base, 1 + i link i (resized to numJoints() + 1).
  void linkVelocities(std::vector<Eigen::Vector3f>& linear, std::vector<Eigen::Vector3f>& angular) const;
  /// The Bullet multibody (contact queries match colliders against it).
  const btMultiBody& multiBody() const { return *m_body; }

  /// Changes the collision mask of a link's collider (−1: the base) while the robot is in the world.
  void setCollisionMask(int link, int mask);
  /// World position of a joint's pivot, m.
  Eigen::Vector3f jointPivot(int joint) const;
  /// World direction of a joint's axis (unit).
  Eigen::Vector3f jointAxis(int joint) const;

  /// World pose of link `link` (−1: the base).
  Pose linkPose(int link) const;
  /// A point given in a link's frame, in world coordinates (m).
  Eigen::Vector3f linkPointToWorld(int link, const Eigen::Vector3f& local) const;

  /// The collider of link `link` (−1: the base), for collision queries.
  const btMultiBodyLinkCollider& collider(int link) const { return *m_colliders[static_cast<std::size_t>(link + 1)]; }

  /// Shapes in drawing order: base, then the links.
  std::vector<core::BodyVisual> visuals() const;
  /// Appends the poses in the order of visuals().
  void appendPoses(std::vector<Pose>& out) const;

  /// Writes joint angles, velocities and motor targets (and a floating base's pose and velocity).
  void saveState(core::BinaryWriter& out) const;
  /// Reads saveState(); throws InputError on a joint-count mismatch.
  void loadState(core::BinaryReader& in);

 private:
  void refreshKinematics();

  RobotSpec m_spec;
  btMultiBodyDynamicsWorld& m_world;
  std::unique_ptr<btMultiBody> m_body;
  std::vector<std::unique_ptr<btCollisionShape>> m_shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> m_colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> m_motors;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> m_limits;
  std::vector<double> m_targets;
  double m_timeStep;
};

}  // namespace dojo::sim
