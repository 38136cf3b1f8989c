#include "widgets/viewport/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {
namespace {

// The default view: from the front-right (−y, +x side), a little above.
constexpr float kDefaultYaw = -1.0f;
constexpr float kDefaultPitch = 0.45f;
constexpr float kDefaultFovY = 0.785398f;  // 45 degrees

}  // namespace

OrbitCamera::OrbitCamera() : m_yaw(kDefaultYaw), m_pitch(kDefaultPitch), m_fovY(kDefaultFovY) {}

void OrbitCamera::reset(const Eigen::Vector3f& target, float distance) {
  m_target = target;
  setDistance(distance);
  setAngles(kDefaultYaw, kDefaultPitch);
}

void OrbitCamera::setViewportSize(int width, int height) {
  m_width = std::max(width, 1);
  m_height = std::max(height, 1);
}

void OrbitCamera::setDistance(float distance) {
  if (std::isnan(distance)) distance = 3.0f;
  m_distance = std::clamp(distance, kMinDistance, kMaxDistance);
}

void OrbitCamera::setAngles(float yaw, float pitch) {
  // Keep yaw in (−π, π] so it never loses precision after many turns.
  constexpr float kTwoPi = 6.28318531f;
  m_yaw = std::remainder(yaw, kTwoPi);
  m_pitch = std::clamp(pitch, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
  // Dragging right moves the eye clockwise seen from above; dragging down lifts the eye.
  setAngles(m_yaw - dxPixels * kRadiansPerPixel, m_pitch + dyPixels * kRadiansPerPixel);
}

void OrbitCamera::pan(float dxPixels, float dyPixels) {
  // One pixel covers this many metres in the plane through the target.
  const float metresPerPixel = 2.0f * m_distance * std::tan(m_fovY * 0.5f) / static_cast<float>(m_height);
  // The scene follows the mouse, so the target moves the other way.
  m_target += (-dxPixels * right() + dyPixels * up()) * metresPerPixel;
}

void OrbitCamera::zoom(float steps) { setDistance(m_distance * std::pow(kZoomPerStep, steps)); }

Eigen::Vector3f OrbitCamera::eye() const {
  const Eigen::Vector3f offset(std::cos(m_pitch) * std::cos(m_yaw), std::cos(m_pitch) * std::sin(m_yaw),
                               std::sin(m_pitch));
  return m_target + m_distance * offset;
}

Eigen::Vector3f OrbitCamera::forward() const { return (m_target - eye()).normalized(); }

Eigen::Vector3f OrbitCamera::right() const {
  // Horizontal by construction: perpendicular to world z and to the yaw direction.
  return Eigen::Vector3f(-std::sin(m_yaw), std::cos(m_yaw), 0.0f);
}

Eigen::Vector3f OrbitCamera::up() const { return right().cross(forward()); }

float OrbitCamera::nearPlane() const { return std::max(0.002f, m_distance * 0.01f); }

float OrbitCamera::farPlane() const { return std::max(200.0f, m_distance * 100.0f); }

Eigen::Matrix4f OrbitCamera::viewMatrix() const {
  // Rows are the camera axes (right, up, −forward); the last column moves the eye to the origin.
  const Eigen::Vector3f f = forward(), s = right(), u = up(), e = eye();
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(e);
  view(1, 3) = -u.dot(e);
  view(2, 3) = f.dot(e);
  return view;
}

Eigen::Matrix4f OrbitCamera::projectionMatrix() const {
  // The classic gluPerspective matrix.
  const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
  const float n = nearPlane(), f = farPlane();
  const float cot = 1.0f / std::tan(m_fovY * 0.5f);
  Eigen::Matrix4f proj = Eigen::Matrix4f::Zero();
  proj(0, 0) = cot / aspect;
  proj(1, 1) = cot;
  proj(2, 2) = (f + n) / (n - f);
  proj(2, 3) = 2.0f * f * n / (n - f);
  proj(3, 2) = -1.0f;
  return proj;
}

Ray OrbitCamera::rayThroughPixel(float x, float y) const {
  // Pixel → normalized device coordinates → a direction on the image plane at distance 1.
  const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
  const float ndcX = 2.0f * x / static_cast<float>(m_width) - 1.0f;
  const float ndcY = 1.0f - 2.0f * y / static_cast<float>(m_height);
  const float halfHeight = std::tan(m_fovY * 0.5f);
  const Eigen::Vector3f direction = forward() + right() * (ndcX * halfHeight * aspect) + up() * (ndcY * halfHeight);
  return Ray{eye(), direction.normalized()};
}

Eigen::Vector2f OrbitCamera::project(const Eigen::Vector3f& world) const {
  const Eigen::Vector4f clip = projectionMatrix() * viewMatrix() * world.homogeneous();
  const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
  return Eigen::Vector2f((ndc.x() + 1.0f) * 0.5f * static_cast<float>(m_width),
                         (1.0f - ndc.y()) * 0.5f * static_cast<float>(m_height));
}

}  // namespace dojo::widgets
