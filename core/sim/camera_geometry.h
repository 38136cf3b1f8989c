#pragma once
// CameraGeometry: the triangle source of camera sensors — every drawable of a world (bodies, then
// each robot's base and links, in World::visuals() order) as triangles in its own frame, and the
// drawables' current poses, refreshed from the world without allocating.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/render_description.h"
#include "core/sim/shapes.h"

namespace dojo::sim {

class World;

/// The triangles of a set of drawables and their poses. Part i is drawable i of the visuals it was
/// built from; the mask of a camera image holds these indices.
class CameraGeometry {
 public:
  /// One drawable's slice of the shared vertex and triangle arrays, and its colour.
  struct Part {
    /// The drawable's name (a body's name, or "<robot>/<link>").
    std::string name;
    /// First vertex and first triangle in vertices() and triangles(), and their counts.
    int firstVertex = 0;
    int numVertices = 0;
    int firstTriangle = 0;
    int numTriangles = 0;
    /// RGB in [0, 1].
    Eigen::Vector3f color = Eigen::Vector3f::Constant(0.7f);
  };

  CameraGeometry() = default;
  /// Tessellates drawables (cameraMeshOf); poses start at the identity.
  explicit CameraGeometry(const std::vector<core::BodyVisual>& visuals);
  /// Tessellates every drawable of a world and takes its current poses.
  explicit CameraGeometry(const World& world);

  /// The parts, in drawable order.
  const std::vector<Part>& parts() const { return m_parts; }
  /// Index of the part with this name, or −1.
  int findPart(const std::string& name) const;
  /// All parts' vertices in their own frames, m (3 × V).
  const Eigen::Matrix3Xf& vertices() const { return m_vertices; }
  /// All parts' triangles, indices into vertices(), counter-clockwise from outside (3 × T).
  const Eigen::Matrix3Xi& triangles() const { return m_triangles; }
  /// Total number of triangles.
  int numTriangles() const { return static_cast<int>(m_triangles.cols()); }

  /// The current pose of each part.
  const std::vector<Pose>& poses() const { return m_poses; }
  /// Sets the poses (one per part, in part order; throws std::invalid_argument on a count mismatch).
  void setPoses(const std::vector<Pose>& poses);
  /// Takes the current poses from the world the geometry was built from (no allocation).
  void update(const World& world);

 private:
  std::vector<Part> m_parts;
  Eigen::Matrix3Xf m_vertices;
  Eigen::Matrix3Xi m_triangles;
  std::vector<Pose> m_poses;
};

}  // namespace dojo::sim
