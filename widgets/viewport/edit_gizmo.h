#pragma once
// EditGizmo: the move/rotate handles drawn at the selected edit target, and picking them.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "widgets/viewport/orbit_camera.h"
#include "widgets/viewport/scene_draw_list.h"

namespace dojo::widgets {

/// One grabbable part of the gizmo.
enum class GizmoHandle { None, AxisX, AxisY, AxisZ, YawRing };

/// Where and how the gizmo is drawn this frame.
struct GizmoView {
  /// The target's position, metres.
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  /// Arrow length in metres (chosen so the gizmo keeps a constant size on screen).
  float length = 1.0f;
  /// The handle being dragged or hovered (drawn highlighted), or None.
  GizmoHandle active = GizmoHandle::None;
};

/// World-aligned gizmo: three axis arrows (red x, green y, blue z) and a yaw ring about world z.
/// Plain math, testable without OpenGL; picking is done in pixels so it feels the same at any zoom.
class EditGizmo {
 public:
  /// Arrow length on screen, pixels.
  static constexpr float kArrowPixels = 90.0f;
  /// A press within this many pixels of a handle grabs it.
  static constexpr float kPickPixels = 8.0f;
  /// Yaw ring radius as a fraction of the arrow length.
  static constexpr float kRingRatio = 0.7f;
  /// Arrows are grabbable from this fraction of their length outwards (the centre belongs to the body).
  static constexpr float kArrowPickStart = 0.25f;
  /// Points along the ring used for picking.
  static constexpr int kRingSamples = 72;

  /// The arrow length in metres that shows kArrowPixels on screen at `centre`; nothing when the
  /// centre is behind (or too close to) the camera.
  static std::optional<float> worldLength(const OrbitCamera& camera, const Eigen::Vector3f& centre);
  /// The gizmo for a target at `centre`, or nothing when it cannot be shown.
  static std::optional<GizmoView> viewAt(const OrbitCamera& camera, const Eigen::Vector3f& centre,
                                         GizmoHandle active = GizmoHandle::None);
  /// The handle nearest to `pixel` within kPickPixels, or None.
  static GizmoHandle pick(const OrbitCamera& camera, const GizmoView& view, const Eigen::Vector2f& pixel);
  /// The world axis an arrow moves along (unit x, y or z); zero for the ring and None.
  static Eigen::Vector3f axisOf(GizmoHandle handle);
  /// The axis index 0–2 of an arrow, or −1.
  static int axisIndex(GizmoHandle handle);
  /// The meshes that draw the gizmo (cylinder shafts, cone tips, a torus ring), highlighted handle brighter.
  static std::vector<DrawItem> drawItems(const GizmoView& view);
};

}  // namespace dojo::widgets
