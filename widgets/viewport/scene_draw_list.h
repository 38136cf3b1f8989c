#pragma once
// SceneDrawList: what to draw for a RenderDescription at its latest poses, without OpenGL.

#include <vector>

#include <Eigen/Geometry>

#include "core/base/render_description.h"

namespace dojo::widgets {

/// Which shared unit mesh a draw item uses (Custom: the body's own mesh; Cone and Torus only for the edit gizmo).
enum class MeshKind { Box, Sphere, Cylinder, Plane, Custom, Cone, Torus };

/// One mesh to draw with one model matrix; a body makes one item, a capsule three.
struct DrawItem {
  /// The mesh, scaled and placed by `model`.
  MeshKind mesh = MeshKind::Box;
  /// Index of the body in the RenderDescription (and of its custom mesh).
  int body = 0;
  /// Local unit mesh → world, in metres.
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  /// Inverse transpose of the model's 3 × 3 part, for normals.
  Eigen::Matrix3f normalMatrix = Eigen::Matrix3f::Identity();
  /// RGBA in [0, 1].
  Eigen::Vector4f color = Eigen::Vector4f::Ones();
};

/// Turns a RenderDescription plus the latest PoseSnapshot into draw items and world bounds.
/// Capsules are drawn as a cylinder plus two spheres; their length is the distance between the
/// hemisphere centres (the Bullet convention); Mesh vertices are used as given, in metres.
class SceneDrawList {
 public:
  /// Replaces the scene; every body starts at the identity pose.
  void setDescription(const core::RenderDescription& description);
  /// Replaces the scene but keeps the current poses when the body count is unchanged (else as setDescription).
  void replaceDescription(const core::RenderDescription& description);
  /// Updates the poses; a snapshot with fewer poses leaves the rest unchanged, extra poses are ignored.
  void setPoses(const core::PoseSnapshot& snapshot);

  /// The scene as last set.
  const core::RenderDescription& description() const { return m_description; }
  /// Number of bodies.
  int bodyCount() const { return static_cast<int>(m_description.bodies.size()); }
  /// The latest pose of body `index` (0 ≤ index < bodyCount()).
  const core::Pose& pose(int index) const { return m_poses[static_cast<std::size_t>(index)]; }
  /// The latest poses, one per body.
  const std::vector<core::Pose>& poses() const { return m_poses; }
  /// Draw items for all bodies at the latest poses.
  const std::vector<DrawItem>& items() const { return m_items; }

  /// The body's frame → world transform at its latest pose.
  Eigen::Affine3f bodyTransform(int index) const;
  /// The body's bounding box in its own frame, in metres.
  Eigen::AlignedBox3f localBounds(int index) const;

 private:
  void rebuildItems();

  core::RenderDescription m_description;
  std::vector<core::Pose> m_poses;
  std::vector<DrawItem> m_items;
};

}  // namespace dojo::widgets
