#pragma once
// The triangles a camera sees of one drawable: boxes, cylinders, spheres and capsules tessellated,
// hulls as their faces, planes as one large quad; counter-clockwise seen from outside.

#include <Eigen/Core>

#include "core/base/render_description.h"

namespace dojo::sim {

/// Segments around the axis of tessellated cylinders, spheres and capsules.
inline constexpr int kCameraRoundSegments = 16;
/// Half the side of the square a plane is drawn as, m: planes collide as infinite half-spaces, so
/// the camera sees them out to any far plane (at most 100 m) rather than to their drawn extents.
inline constexpr float kCameraPlaneHalfExtent = 1000.0f;

/// A triangle mesh in a drawable's own frame.
struct CameraMesh {
  /// Vertices, m (3 × V).
  Eigen::Matrix3Xf vertices;
  /// Triangles as vertex indices, counter-clockwise seen from outside (3 × T).
  Eigen::Matrix3Xi triangles;
};

/// The camera's mesh of a drawable (its shape and size as core::BodyVisual describes them):
/// box 12 triangles; cylinder (radius size.x, length size.y along z) and capsule as
/// kCameraRoundSegments-sided prisms (capsule with 4-ring hemispherical caps); sphere 8 rings;
/// mesh its own triangles; plane a square of kCameraPlaneHalfExtent at z = 0 facing +z.
/// Round shapes are inscribed: their vertices lie on the true surface.
CameraMesh cameraMeshOf(const core::BodyVisual& visual);

}  // namespace dojo::sim
