#include "widgets/viewport/drag_math.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {
namespace {

constexpr float kPi = 3.14159265358979f;
// Below this |cos| between a ray and a plane (or |sin| between a ray and an axis) the answer is unstable.
constexpr float kParallelEpsilon = 1e-4f;

}  // namespace

std::optional<Eigen::Vector3f> DragMath::intersectPlane(const Ray& ray, const Eigen::Vector3f& point,
                                                        const Eigen::Vector3f& normal) {
  // Solve n·(o + t d − p) = 0 for t; only hits in front of the origin count.
  const float denominator = normal.dot(ray.direction);
  if (std::abs(denominator) < kParallelEpsilon * normal.norm() * ray.direction.norm()) return std::nullopt;
  const float t = normal.dot(point - ray.origin) / denominator;
  if (!(t >= 0.0f) || !std::isfinite(t)) return std::nullopt;
  return ray.origin + t * ray.direction;
}

std::optional<float> DragMath::closestOnAxis(const Ray& ray, const Eigen::Vector3f& origin,
                                             const Eigen::Vector3f& axis) {
  // Closest points of two lines o + t d and p + s a: minimise |o + t d − p − s a|² over t and s.
  const Eigen::Vector3f d = ray.direction.normalized();
  const Eigen::Vector3f a = axis.normalized();
  const Eigen::Vector3f w = ray.origin - origin;
  const float b = d.dot(a);
  const float denominator = 1.0f - b * b;
  if (denominator < kParallelEpsilon) return std::nullopt;
  const float dw = d.dot(w), aw = a.dot(w);
  const float t = (b * aw - dw) / denominator;
  const float s = (aw - b * dw) / denominator;
  if (t < 0.0f || !std::isfinite(s)) return std::nullopt;
  return s;
}

float DragMath::snap(float value, float step) {
  if (!(step > 0.0f)) return value;
  return std::round(value / step) * step;
}

float DragMath::yawAround(const Eigen::Vector3f& point, const Eigen::Vector3f& centre) {
  return std::atan2(point.y() - centre.y(), point.x() - centre.x());
}

float DragMath::wrapAngle(float angle) {
  // Into (−π, π] by whole turns.
  angle = std::remainder(angle, 2.0f * kPi);
  return angle <= -kPi ? angle + 2.0f * kPi : angle;
}

float DragMath::yawOf(const Eigen::Quaternionf& q) {
  return std::atan2(2.0f * (q.w() * q.z() + q.x() * q.y()), 1.0f - 2.0f * (q.y() * q.y() + q.z() * q.z()));
}

core::Pose DragMath::rotatedAboutZ(const core::Pose& pose, float angle) {
  core::Pose out = pose;
  out.orientation =
      (Eigen::Quaternionf(Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitZ())) * pose.orientation).normalized();
  return out;
}

core::Pose DragMath::carried(const core::Pose& body, const core::Pose& from, const core::Pose& to) {
  // The owner's motion delta = to · from⁻¹, applied to the body's pose.
  const Eigen::Quaternionf rotation = to.orientation * from.orientation.conjugate();
  core::Pose out;
  out.position = to.position + rotation * (body.position - from.position);
  out.orientation = (rotation * body.orientation).normalized();
  return out;
}

float DragMath::distanceToSegment(const Eigen::Vector2f& point, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  // Project onto the segment, clamped to its ends.
  const Eigen::Vector2f ab = b - a;
  const float lengthSquared = ab.squaredNorm();
  const float t = lengthSquared > 0.0f ? std::clamp((point - a).dot(ab) / lengthSquared, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - point).norm();
}

bool DragMath::differs(const core::Pose& a, const core::Pose& b) {
  // q and −q are the same rotation.
  const float rotation = 1.0f - std::abs(a.orientation.dot(b.orientation));
  return (a.position - b.position).cwiseAbs().maxCoeff() > 1e-6f || rotation > 1e-6f;
}

}  // namespace dojo::widgets
