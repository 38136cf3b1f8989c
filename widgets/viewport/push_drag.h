#pragma once
// PushDrag: the geometry of a Ctrl+drag push in the viewport — the grabbed body and point, and
// the spring's target on the plane through that point facing the camera. Plain math, no OpenGL.

#include <Eigen/Core>

#include "core/base/render_description.h"
#include "widgets/viewport/orbit_camera.h"

namespace dojo::widgets {

class SceneDrawList;

/// One push gesture: begin() picks, move() drags the target, end() lets go.
class PushDrag {
 public:
  /// Picks the body under `pixel` (a pixel centre, widget pixels) and grabs the hit point; false when
  /// no body is hit.
  bool begin(const SceneDrawList& scene, const OrbitCamera& camera, const Eigen::Vector2f& pixel);
  /// Moves the target to where the pixel's ray meets the grab plane (the plane through the grabbed
  /// point, normal to the view direction at the start); returns false when not dragging.
  bool move(const OrbitCamera& camera, const Eigen::Vector2f& pixel);
  /// Ends the gesture.
  void end() { m_active = false; }

  bool active() const { return m_active; }
  /// The grabbed drawable (RenderDescription index).
  int body() const { return m_body; }
  /// The grabbed point in the body's frame, m.
  const Eigen::Vector3f& localAnchor() const { return m_localAnchor; }
  /// Where the spring pulls the point to, world, m.
  const Eigen::Vector3f& target() const { return m_target; }
  /// The grabbed point in the world for the body's pose now.
  Eigen::Vector3f anchorWorld(const core::Pose& pose) const { return pose.position + pose.orientation * m_localAnchor; }

 private:
  bool m_active = false;
  int m_body = -1;
  Eigen::Vector3f m_localAnchor = Eigen::Vector3f::Zero();
  Eigen::Vector3f m_target = Eigen::Vector3f::Zero();
  Eigen::Vector3f m_planePoint = Eigen::Vector3f::Zero();
  Eigen::Vector3f m_planeNormal = Eigen::Vector3f::UnitZ();
};

}  // namespace dojo::widgets
