#pragma once
// URDF robots: the model as read from a .urdf file (liburdfdom, meshes through assimp), checked
// with the file's line numbers, in the frames the multibody will be built in.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/sim/shapes.h"

namespace dojo::sim {

/// One `<collision>` of a link, as it will collide.
struct UrdfCollision {
  /// A box, sphere or cylinder (z axis) primitive, or the convex hull of a mesh's vertices.
  ShapeSpec shape;
  /// Pose of the shape in the URDF link frame.
  Pose origin;
  /// The mesh file as resolved (empty for primitives).
  std::string meshFile;
  /// Vertices read from the mesh file (after scale), and how many of them are on the hull.
  int meshVertices = 0;
  int hullVertices = 0;
  /// Line of the `<collision>` element.
  int line = 0;
};

/// One `<link>`: its inertia in a principal frame and its collisions.
struct UrdfLink {
  std::string name;
  /// Mass, kg (0: no `<inertial>`; allowed only for a fixed root or links welded by fixed joints).
  double mass = 0.0;
  /// The `<inertial>` origin in the link frame and the inertia tensor in that frame, kg·m².
  Pose inertialOrigin;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  /// The principal frame the multibody moves the link in: the inertial origin with the tensor's
  /// eigenvectors as axes (the URDF inertial frame when the tensor is diagonal), in the link frame.
  Pose principalFrame;
  /// Principal moments about principalFrame's axes, kg·m².
  Eigen::Vector3d principalMoments = Eigen::Vector3d::Zero();
  std::vector<UrdfCollision> collisions;
  /// Line of the `<link>` element.
  int line = 0;
};

/// The joint types this loader builds; floating, planar and mimic joints are refused.
enum class UrdfJointType { Revolute, Continuous, Prismatic, Fixed };

/// One `<joint>`.
struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::Fixed;
  std::string parent;
  std::string child;
  /// `<origin>`: the child link frame in the parent link frame at zero position.
  Pose origin;
  /// Unit axis in the child link frame (URDF's default 1 0 0).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  /// `<limit>` lower and upper (rad or m; ±infinity for a continuous joint), effort (N·m or N) and
  /// velocity (rad/s or m/s); effort and velocity 0 when the joint has no `<limit>`.
  double lower = 0.0;
  double upper = 0.0;
  double effort = 0.0;
  double velocity = 0.0;
  /// `<dynamics damping>`, N·m·s/rad or N·s/m (read and reported; see core/sim/README.md).
  double damping = 0.0;
  /// Line of the `<joint>` element.
  int line = 0;
};

/// A whole URDF robot: the root link first, then links in depth-first tree order, each joint
/// listed at the index of its child link minus one.
struct UrdfModel {
  /// The file as given, for messages.
  std::string file;
  /// `<robot name>`.
  std::string name;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  /// Index of the link with this name, or −1.
  int findLink(const std::string& name) const;
};

/// Reads, checks and converts a URDF file. Throws core::InputError naming the file, the line and
/// the element for malformed XML, a joint naming a missing link, a link with two parents, a cycle
/// or several roots, a moving link without mass, a non-positive-definite inertia, an unsupported
/// joint type (floating, planar, mimic) or geometry, a missing or unreadable mesh, and anything
/// liburdfdom refuses. `package://name/...` resolves to the folder `name` next to or above the file.
UrdfModel loadUrdfModel(const std::filesystem::path& path);

/// "revolute", "continuous", "prismatic", "fixed".
const char* urdfJointTypeName(UrdfJointType type);

}  // namespace dojo::sim
