#pragma once
// The shapes, materials and poses that bodies and robot links are made of.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/base/render_description.h"

namespace dojo::sim {

/// Collision and drawing shape of a body or link.
enum class ShapeKind { Box, Sphere, Cylinder, Capsule, Plane, ConvexMesh };

/// Shape and size. Box: full extents x, y, z; Sphere: radius in x; Cylinder and Capsule: radius in
/// x and length along local z in y (for the capsule without its caps); Plane: drawn extents x, y
/// (the collision plane is infinite, normal +z in the body frame); ConvexMesh: the convex hull of
/// `vertices` (size: their bounding-box extents, for display; physics ignores it). Metres, all ≥ 0.
struct ShapeSpec {
  ShapeKind kind = ShapeKind::Box;
  Eigen::Vector3f size = Eigen::Vector3f::Constant(0.1f);
  /// ConvexMesh only: the points whose hull is the shape, in the body frame, m (3 × N, 4 ≤ N ≤ 1000).
  Eigen::Matrix3Xf vertices;
};

/// Surface properties used by contacts.
struct Material {
  /// Coulomb friction coefficient, in [0, 10].
  float friction = 0.5f;
  /// Coefficient of restitution, in [0, 1].
  float restitution = 0.0f;
};

/// A rigid pose in metres with a unit quaternion (the core::Pose the viewport draws).
using Pose = core::Pose;

/// The viewport's shape enum for a shape kind.
core::BodyVisual::Shape visualShape(ShapeKind kind);
/// "box", "sphere", "cylinder", "capsule", "plane", "convex_mesh".
const char* shapeName(ShapeKind kind);
/// The drawable for a shape: kind and size, plus the hull's triangles for a ConvexMesh.
core::BodyVisual shapeVisual(const ShapeSpec& shape, const std::string& name, const Eigen::Vector4f& color);

}  // namespace dojo::sim
