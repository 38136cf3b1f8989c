#include "widgets/viewport/scene_draw_list.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {
namespace {

using Shape = core::BodyVisual::Shape;

// Scales below this are clamped so that normal matrices stay invertible.
constexpr float kMinScale = 1e-5f;

// Adds an item for `mesh` placed by `body · offset · scale`.
void addItem(std::vector<DrawItem>& items, MeshKind mesh, int index, const Eigen::Affine3f& body,
             const Eigen::Vector3f& offset, Eigen::Vector3f scale, const Eigen::Vector4f& color) {
  scale = scale.cwiseAbs().cwiseMax(kMinScale);
  const Eigen::Affine3f model = body * Eigen::Translation3f(offset) * Eigen::Scaling(scale);
  DrawItem item;
  item.mesh = mesh;
  item.body = index;
  item.model = model.matrix();
  item.normalMatrix = model.linear().inverse().transpose();
  item.color = color;
  items.push_back(item);
}

}  // namespace

void SceneDrawList::setDescription(const core::RenderDescription& description) {
  m_description = description;
  m_poses.assign(m_description.bodies.size(), core::Pose{});
  rebuildItems();
}

void SceneDrawList::replaceDescription(const core::RenderDescription& description) {
  if (description.bodies.size() != m_description.bodies.size()) return setDescription(description);
  m_description = description;
  rebuildItems();
}

void SceneDrawList::setPoses(const core::PoseSnapshot& snapshot) {
  const std::size_t n = std::min(snapshot.poses.size(), m_poses.size());
  for (std::size_t i = 0; i < n; ++i) {
    m_poses[i] = snapshot.poses[i];
    // A zero or non-finite quaternion from a broken snapshot would poison the matrices.
    const float norm = m_poses[i].orientation.norm();
    if (norm > 1e-6f && std::isfinite(norm))
      m_poses[i].orientation.normalize();
    else
      m_poses[i].orientation = Eigen::Quaternionf::Identity();
  }
  rebuildItems();
}

Eigen::Affine3f SceneDrawList::bodyTransform(int index) const {
  const core::Pose& p = pose(index);
  return Eigen::Translation3f(p.position) * p.orientation;
}

Eigen::AlignedBox3f SceneDrawList::localBounds(int index) const {
  const core::BodyVisual& body = m_description.bodies[static_cast<std::size_t>(index)];
  const Eigen::Vector3f s = body.size.cwiseAbs();
  Eigen::Vector3f half;
  switch (body.shape) {
    case Shape::Box:
      half = 0.5f * s;
      break;
    case Shape::Sphere:
      half = Eigen::Vector3f::Constant(s.x());
      break;
    case Shape::Cylinder:
      half = Eigen::Vector3f(s.x(), s.x(), 0.5f * s.y());
      break;
    case Shape::Capsule:
      half = Eigen::Vector3f(s.x(), s.x(), 0.5f * s.y() + s.x());
      break;
    case Shape::Plane:
      half = Eigen::Vector3f(0.5f * s.x(), 0.5f * s.y(), 0.0f);
      break;
    case Shape::Mesh: {
      // The box around the vertices (empty meshes get a point at the origin).
      if (body.meshVertices.cols() == 0) return Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero());
      return Eigen::AlignedBox3f(body.meshVertices.rowwise().minCoeff(), body.meshVertices.rowwise().maxCoeff());
    }
  }
  return Eigen::AlignedBox3f(-half, half);
}

void SceneDrawList::rebuildItems() {
  m_items.clear();
  const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
  for (int i = 0; i < bodyCount(); ++i) {
    const core::BodyVisual& body = m_description.bodies[static_cast<std::size_t>(i)];
    const Eigen::Affine3f frame = bodyTransform(i);
    const Eigen::Vector3f s = body.size;
    // Each shape maps its size convention onto a unit mesh's scale.
    switch (body.shape) {
      case Shape::Box:
        addItem(m_items, MeshKind::Box, i, frame, zero, s, body.color);
        break;
      case Shape::Sphere:
        addItem(m_items, MeshKind::Sphere, i, frame, zero, Eigen::Vector3f::Constant(s.x()), body.color);
        break;
      case Shape::Cylinder:
        addItem(m_items, MeshKind::Cylinder, i, frame, zero, {s.x(), s.x(), s.y()}, body.color);
        break;
      case Shape::Capsule: {
        const Eigen::Vector3f tip(0, 0, 0.5f * s.y());
        addItem(m_items, MeshKind::Cylinder, i, frame, zero, {s.x(), s.x(), s.y()}, body.color);
        addItem(m_items, MeshKind::Sphere, i, frame, tip, Eigen::Vector3f::Constant(s.x()), body.color);
        addItem(m_items, MeshKind::Sphere, i, frame, -tip, Eigen::Vector3f::Constant(s.x()), body.color);
        break;
      }
      case Shape::Plane:
        addItem(m_items, MeshKind::Plane, i, frame, zero, {s.x(), s.y(), 1.0f}, body.color);
        break;
      case Shape::Mesh:
        addItem(m_items, MeshKind::Custom, i, frame, zero, Eigen::Vector3f::Ones(), body.color);
        break;
    }
  }
}

}  // namespace dojo::widgets
