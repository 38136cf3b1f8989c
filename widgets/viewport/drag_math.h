#pragma once
// DragMath: the geometry behind dragging things in the viewport (rays, planes, axes, snapping).

#include <optional>

#include <Eigen/Geometry>

#include "core/base/render_description.h"
#include "widgets/viewport/ray.h"

namespace dojo::widgets {

/// Plain math for edit-mode drags, testable without OpenGL. Angles are radians, lengths metres.
class DragMath {
 public:
  /// Rotation snap step: 15° in radians.
  static constexpr float kYawSnapStep = 0.2617993878f;

  /// Where the ray meets the plane through `point` with normal `normal`; nothing when the ray is
  /// (nearly) parallel to the plane or the plane lies behind the ray's origin.
  static std::optional<Eigen::Vector3f> intersectPlane(const Ray& ray, const Eigen::Vector3f& point,
                                                       const Eigen::Vector3f& normal);
  /// The parameter s of the point `origin + s · axis` (axis unit length) closest to the ray;
  /// nothing when the ray is (nearly) parallel to the axis or the closest point lies behind the eye.
  static std::optional<float> closestOnAxis(const Ray& ray, const Eigen::Vector3f& origin, const Eigen::Vector3f& axis);
  /// `value` rounded to the nearest multiple of `step` (step ≤ 0: unchanged).
  static float snap(float value, float step);
  /// The angle of `point` around world z as seen from `centre` (atan2 of the xy offset), in (−π, π].
  static float yawAround(const Eigen::Vector3f& point, const Eigen::Vector3f& centre);
  /// `angle` wrapped into (−π, π].
  static float wrapAngle(float angle);
  /// The heading of an orientation: the angle of its rotated x axis around world z (z-y-x yaw).
  static float yawOf(const Eigen::Quaternionf& orientation);
  /// `pose` turned about world z by `angle` around its own position.
  static core::Pose rotatedAboutZ(const core::Pose& pose, float angle);
  /// The pose a body ends at when its owner moves rigidly from `from` to `to`: to · from⁻¹ · body.
  static core::Pose carried(const core::Pose& body, const core::Pose& from, const core::Pose& to);
  /// Distance from `point` to the segment a–b (all in pixels).
  static float distanceToSegment(const Eigen::Vector2f& point, const Eigen::Vector2f& a, const Eigen::Vector2f& b);
  /// True when the two poses differ by more than float noise (1e-6 m, 1e-6 in quaternion terms).
  static bool differs(const core::Pose& a, const core::Pose& b);
};

}  // namespace dojo::widgets
