#pragma once
// Convex hulls of point sets: the triangle mesh for drawing and the Bullet collision shape.

#include <memory>

#include <Eigen/Core>

class btCollisionShape;

namespace dojo::sim {

/// The hull of a point set as a triangle mesh.
struct HullMesh {
  /// Hull vertices, m (3 × V).
  Eigen::Matrix3Xf vertices;
  /// Triangles as vertex indices, counter-clockwise seen from outside (3 × T).
  Eigen::Matrix3Xi triangles;
};

/// The convex hull of `points` (3 × N) triangulated; empty when the points span no volume.
HullMesh convexHullMesh(const Eigen::Matrix3Xf& points);

/// True when there are at least 4 points and they are not all within `relativeTolerance` × their
/// largest extent of one plane.
bool pointsSpanVolume(const Eigen::Matrix3Xf& points, float relativeTolerance = 1e-5f);

/// A btConvexHullShape whose surface, margin included, is the hull of `points` (the hull is
/// shrunk by the collision margin so that the rounded margin does not grow the shape).
std::unique_ptr<btCollisionShape> makeConvexHullShape(const Eigen::Matrix3Xf& points);

}  // namespace dojo::sim
