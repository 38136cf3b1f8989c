#pragma once
// The shapes, materials and poses that bodies and robot links are made of.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/base/render_description.h"

namespace dojo::sim {

/// Collision and drawing shape of a body or link.
enum class ShapeKind { Box, Sphere, Cylinder, Capsule, Plane, ConvexMesh, Compound };

struct CompoundPiece;

/// Shape and size. Box: full extents x, y, z; Sphere: radius in x; Cylinder and Capsule: radius in
/// x and length along local z in y (for the capsule without its caps); Plane: drawn extents x, y
/// (the collision plane is infinite, normal +z in the body frame); ConvexMesh: the convex hull of
/// `vertices` (size: their bounding-box extents, for display; physics ignores it); Compound: the
/// union of `pieces`, each placed by its own pose in the body frame (size: the bounding box of the
/// pieces, for display). Metres, all ≥ 0.
struct ShapeSpec {
  ShapeKind kind = ShapeKind::Box;
  Eigen::Vector3f size = Eigen::Vector3f::Constant(0.1f);
  /// ConvexMesh only: the points whose hull is the shape, in the body frame, m (3 × N, 4 ≤ N ≤ 1000).
  Eigen::Matrix3Xf vertices;
  /// Compound only: the convex pieces (1 to kMaxCompoundPieces), none of them a plane or a compound.
  std::vector<CompoundPiece> pieces;
};

/// One convex piece of a compound shape: a box, sphere, cylinder, capsule or convex mesh, with its
/// pose in the compound's (the body's) frame.
struct CompoundPiece {
  ShapeSpec shape;
  core::Pose pose;
};

/// The most pieces a compound shape may have.
inline constexpr std::size_t kMaxCompoundPieces = 256;

/// Surface properties used by contacts.
struct Material {
  /// Coulomb friction coefficient, in [0, 10].
  float friction = 0.5f;
  /// Coefficient of restitution, in [0, 1].
  float restitution = 0.0f;
  /// Rolling friction coefficient (resists rolling of round bodies), in [0, 1]; not a scene-file key.
  float rollingFriction = 0.0f;
};

/// A rigid pose in metres with a unit quaternion (the core::Pose the viewport draws).
using Pose = core::Pose;

/// The viewport's shape enum for a shape kind.
core::BodyVisual::Shape visualShape(ShapeKind kind);
/// "box", "sphere", "cylinder", "capsule", "plane", "convex_mesh", "compound".
const char* shapeName(ShapeKind kind);
/// The drawable for a shape: kind and size, plus the hull's triangles for a ConvexMesh, and for a
/// Compound one mesh of every piece's triangles in the body frame (primitives tessellated).
core::BodyVisual shapeVisual(const ShapeSpec& shape, const std::string& name, const Eigen::Vector4f& color);

}  // namespace dojo::sim
