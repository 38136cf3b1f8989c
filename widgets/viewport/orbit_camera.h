#pragma once
// OrbitCamera: a z-up camera circling a target point, with the matrices and rays the viewport needs.

#include <Eigen/Geometry>

#include "widgets/viewport/ray.h"

namespace dojo::widgets {

/// A perspective camera looking at a target from a distance, placed by yaw (around world z) and
/// pitch (elevation). Plain math, testable without OpenGL; pixel coordinates have x right, y down.
class OrbitCamera {
 public:
  /// Radians of yaw/pitch per pixel of mouse drag.
  static constexpr float kRadiansPerPixel = 0.008f;
  /// Distance factor per wheel step (one notch = 120 eighths of a degree).
  static constexpr float kZoomPerStep = 0.88f;
  /// Pitch limit in radians, just short of straight up/down so the view never flips.
  static constexpr float kMaxPitch = 1.55f;
  /// Closest allowed distance to the target, in metres.
  static constexpr float kMinDistance = 0.05f;
  /// Farthest allowed distance to the target, in metres.
  static constexpr float kMaxDistance = 2000.0f;

  /// A camera at the default angles, 3 m from the origin, with a 1 × 1 pixel viewport.
  OrbitCamera();

  /// Places the camera at its default angles looking at `target` from `distance` metres.
  void reset(const Eigen::Vector3f& target, float distance);
  /// Sets the viewport size in pixels (for the aspect ratio, pan scale and rays); sizes < 1 count as 1.
  void setViewportSize(int width, int height);
  /// Viewport width in pixels.
  int width() const { return m_width; }
  /// Viewport height in pixels.
  int height() const { return m_height; }

  /// Rotates around the target by a mouse drag in pixels (drag right turns the scene right).
  void orbit(float dxPixels, float dyPixels);
  /// Moves the target in the view plane so that the scene follows a drag of (dx, dy) pixels.
  void pan(float dxPixels, float dyPixels);
  /// Moves towards the target by `steps` wheel notches (negative steps move away).
  void zoom(float steps);

  /// Sets the point looked at, in metres.
  void setTarget(const Eigen::Vector3f& target) { m_target = target; }
  /// Sets the distance to the target in metres, clamped to [kMinDistance, kMaxDistance].
  void setDistance(float distance);
  /// Sets yaw (radians around world z, 0 = camera on +x) and pitch (radians, clamped to ±kMaxPitch).
  void setAngles(float yaw, float pitch);

  /// The point looked at, in metres.
  const Eigen::Vector3f& target() const { return m_target; }
  /// Distance from eye to target in metres.
  float distance() const { return m_distance; }
  /// Yaw in radians.
  float yaw() const { return m_yaw; }
  /// Pitch in radians.
  float pitch() const { return m_pitch; }
  /// Vertical field of view in radians.
  float fieldOfView() const { return m_fovY; }
  /// Eye position in metres.
  Eigen::Vector3f eye() const;
  /// Unit vector from the eye towards the target.
  Eigen::Vector3f forward() const;
  /// Unit vector to the right of the view, horizontal.
  Eigen::Vector3f right() const;
  /// Unit vector up in the view (perpendicular to forward and right).
  Eigen::Vector3f up() const;

  /// Near clip distance in metres (scales with the distance so zooming in keeps precision).
  float nearPlane() const;
  /// Far clip distance in metres.
  float farPlane() const;
  /// World → eye matrix (OpenGL conventions, column-major like GL).
  Eigen::Matrix4f viewMatrix() const;
  /// Eye → clip matrix (OpenGL conventions, depth in [-1, 1]).
  Eigen::Matrix4f projectionMatrix() const;

  /// The ray from the eye through pixel (x, y) of the viewport.
  Ray rayThroughPixel(float x, float y) const;
  /// The pixel where a world point lands (x right, y down); meaningless for points behind the eye.
  Eigen::Vector2f project(const Eigen::Vector3f& world) const;

 private:
  Eigen::Vector3f m_target = Eigen::Vector3f::Zero();
  float m_distance = 3.0f;
  float m_yaw = 0.0f;
  float m_pitch = 0.0f;
  float m_fovY = 0.0f;
  int m_width = 1;
  int m_height = 1;
};

}  // namespace dojo::widgets
