// PushDrag: pick the body and the point, then keep the target on a camera-facing plane.
#include "widgets/viewport/push_drag.h"

#include <cmath>

#include "widgets/viewport/body_picker.h"
#include "widgets/viewport/scene_draw_list.h"

namespace dojo::widgets {

bool PushDrag::begin(const SceneDrawList& scene, const OrbitCamera& camera, const Eigen::Vector2f& pixel) {
  // The nearest body under the cursor and the hit point in its frame.
  const Ray ray = camera.rayThroughPixel(pixel.x(), pixel.y());
  const int body = BodyPicker::pick(scene, ray);
  if (body < 0) return false;
  const core::Pose& pose = scene.pose(body);
  const float t = BodyPicker::hitDistance(scene.description().bodies[static_cast<std::size_t>(body)], pose, ray);
  if (!std::isfinite(t)) return false;
  const Eigen::Vector3f hit = ray.origin + t * ray.direction;
  m_active = true;
  m_body = body;
  m_localAnchor = pose.orientation.conjugate() * (hit - pose.position);
  m_target = m_planePoint = hit;
  m_planeNormal = camera.forward();
  return true;
}

bool PushDrag::move(const OrbitCamera& camera, const Eigen::Vector2f& pixel) {
  // Ray-plane intersection; a ray parallel to the plane keeps the old target.
  if (!m_active) return false;
  const Ray ray = camera.rayThroughPixel(pixel.x(), pixel.y());
  const float denom = ray.direction.dot(m_planeNormal);
  if (std::abs(denom) < 1e-6f) return true;
  const float t = (m_planePoint - ray.origin).dot(m_planeNormal) / denom;
  if (t > 0.0f) m_target = ray.origin + t * ray.direction;
  return true;
}

}  // namespace dojo::widgets
