#include "widgets/viewport/edit_gizmo.h"

#include <cmath>

#include "widgets/viewport/drag_math.h"

namespace dojo::widgets {
namespace {

constexpr float kPi = 3.14159265358979f;
// Arrow proportions, as fractions of the arrow length: shaft radius, tip length and tip radius.
constexpr float kShaftRadius = 0.018f;
constexpr float kTipLength = 0.22f;
constexpr float kTipRadius = 0.065f;
// Handle colours; the active handle turns yellow.
const Eigen::Vector3f kAxisColors[3] = {{0.92f, 0.22f, 0.2f}, {0.3f, 0.85f, 0.3f}, {0.25f, 0.45f, 1.0f}};
const Eigen::Vector3f kRingColor(0.2f, 0.8f, 0.9f);
const Eigen::Vector3f kActiveColor(1.0f, 0.9f, 0.25f);

constexpr GizmoHandle kArrows[3] = {GizmoHandle::AxisX, GizmoHandle::AxisY, GizmoHandle::AxisZ};

// True when the point lies in front of the camera's near plane.
bool inFront(const OrbitCamera& camera, const Eigen::Vector3f& point) {
  return (point - camera.eye()).dot(camera.forward()) > camera.nearPlane();
}

// A draw item for a unit mesh placed by `model`, in one colour.
DrawItem item(MeshKind mesh, const Eigen::Affine3f& model, const Eigen::Vector3f& color) {
  DrawItem d;
  d.mesh = mesh;
  d.body = -1;
  d.model = model.matrix();
  d.normalMatrix = model.linear().inverse().transpose();
  d.color << color, 1.0f;
  return d;
}

}  // namespace

std::optional<float> EditGizmo::worldLength(const OrbitCamera& camera, const Eigen::Vector3f& centre) {
  // At view depth d one pixel spans 2 d tan(fov / 2) / height metres.
  const float depth = (centre - camera.eye()).dot(camera.forward());
  if (!(depth > camera.nearPlane())) return std::nullopt;
  const float metresPerPixel =
      2.0f * depth * std::tan(camera.fieldOfView() * 0.5f) / static_cast<float>(camera.height());
  return kArrowPixels * metresPerPixel;
}

std::optional<GizmoView> EditGizmo::viewAt(const OrbitCamera& camera, const Eigen::Vector3f& centre,
                                           GizmoHandle active) {
  const std::optional<float> length = worldLength(camera, centre);
  if (!length) return std::nullopt;
  return GizmoView{centre, *length, active};
}

GizmoHandle EditGizmo::pick(const OrbitCamera& camera, const GizmoView& view, const Eigen::Vector2f& pixel) {
  GizmoHandle best = GizmoHandle::None;
  float bestDistance = kPickPixels;
  // Arrows: the pixel's distance to the projected shaft, from kArrowPickStart to the tip.
  for (GizmoHandle arrow : kArrows) {
    const Eigen::Vector3f axis = axisOf(arrow);
    const Eigen::Vector3f a = view.centre + kArrowPickStart * view.length * axis, b = view.centre + view.length * axis;
    if (!inFront(camera, a) || !inFront(camera, b)) continue;
    const float d = DragMath::distanceToSegment(pixel, camera.project(a), camera.project(b));
    if (d < bestDistance) bestDistance = d, best = arrow;
  }
  // Ring: the distance to the projected polygon through kRingSamples points.
  const float radius = kRingRatio * view.length;
  const auto ringPoint = [&](int k) {
    const float phi = 2.0f * kPi * static_cast<float>(k) / static_cast<float>(kRingSamples);
    return Eigen::Vector3f(view.centre + radius * Eigen::Vector3f(std::cos(phi), std::sin(phi), 0.0f));
  };
  for (int k = 0; k < kRingSamples; ++k) {
    const Eigen::Vector3f a = ringPoint(k), b = ringPoint(k + 1);
    if (!inFront(camera, a) || !inFront(camera, b)) continue;
    const float d = DragMath::distanceToSegment(pixel, camera.project(a), camera.project(b));
    if (d < bestDistance) bestDistance = d, best = GizmoHandle::YawRing;
  }
  return best;
}

Eigen::Vector3f EditGizmo::axisOf(GizmoHandle handle) {
  const int index = axisIndex(handle);
  if (index < 0) return Eigen::Vector3f::Zero();
  return Eigen::Vector3f::Unit(index);
}

int EditGizmo::axisIndex(GizmoHandle handle) {
  switch (handle) {
    case GizmoHandle::AxisX:
      return 0;
    case GizmoHandle::AxisY:
      return 1;
    case GizmoHandle::AxisZ:
      return 2;
    default:
      return -1;
  }
}

std::vector<DrawItem> EditGizmo::drawItems(const GizmoView& view) {
  std::vector<DrawItem> items;
  const float l = view.length;
  // Each arrow: a shaft (unit cylinder along z, centred) and a cone tip, turned from z onto its axis.
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3f color = view.active == kArrows[axis] ? kActiveColor : kAxisColors[axis];
    const Eigen::Quaternionf turn =
        Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitZ(), Eigen::Vector3f::Unit(axis));
    const Eigen::Affine3f frame = Eigen::Translation3f(view.centre) * turn;
    const float shaft = (1.0f - kTipLength) * l;
    items.push_back(item(MeshKind::Cylinder,
                         frame * Eigen::Translation3f(0, 0, 0.5f * shaft) *
                             Eigen::Scaling(Eigen::Vector3f(kShaftRadius * l, kShaftRadius * l, shaft)),
                         color));
    items.push_back(item(MeshKind::Cone,
                         frame * Eigen::Translation3f(0, 0, shaft) *
                             Eigen::Scaling(Eigen::Vector3f(kTipRadius * l, kTipRadius * l, kTipLength * l)),
                         color));
  }
  // The yaw ring: the unit torus scaled to the ring radius, in the horizontal plane.
  const Eigen::Vector3f ringColor = view.active == GizmoHandle::YawRing ? kActiveColor : kRingColor;
  items.push_back(item(MeshKind::Torus, Eigen::Translation3f(view.centre) * Eigen::Scaling(kRingRatio * l), ringColor));
  return items;
}

}  // namespace dojo::widgets
