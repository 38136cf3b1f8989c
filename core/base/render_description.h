#pragma once
// What the viewport and replays need to draw a scene: shapes once, poses every step.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dojo::core {

/// One drawable body. Sizes are in metres: Box full extents (x, y, z); Sphere radius in x;
/// Cylinder and Capsule radius in x and length along local z in y; Plane extents x, y.
struct BodyVisual {
  enum class Shape { Box, Sphere, Cylinder, Capsule, Plane, Mesh };
  std::string name;
  Shape shape = Shape::Box;
  Eigen::Vector3f size = Eigen::Vector3f::Ones();
  /// RGBA in [0, 1].
  Eigen::Vector4f color = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.0f);
  /// Mesh: vertices (3 × V) and triangles (3 × T); empty otherwise.
  Eigen::Matrix3Xf meshVertices;
  Eigen::Matrix3Xi meshTriangles;
};

/// The static part of a scene's look; bodies are indexed in the same order as in PoseSnapshot.
struct RenderDescription {
  std::vector<BodyVisual> bodies;
  /// Suggested camera target and distance for "reset view".
  Eigen::Vector3f cameraTarget = Eigen::Vector3f::Zero();
  float cameraDistance = 3.0f;
};

/// A rigid pose: position in metres, orientation as a unit quaternion.
struct Pose {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
};

/// The poses of every body of a RenderDescription at one instant.
struct PoseSnapshot {
  std::vector<Pose> poses;
};

}  // namespace dojo::core
