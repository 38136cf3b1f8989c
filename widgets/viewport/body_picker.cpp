#include "widgets/viewport/body_picker.h"

#include <algorithm>
#include <cmath>

#include "widgets/viewport/scene_draw_list.h"

namespace dojo::widgets {
namespace {

using Shape = core::BodyVisual::Shape;
constexpr float kMiss = BodyPicker::kMiss;

// Smallest positive root of a·t² + b·t + c, or kMiss.
float smallestPositiveRoot(float a, float b, float c) {
  if (std::fabs(a) < 1e-12f) return kMiss;
  const float disc = b * b - 4.0f * a * c;
  if (disc < 0.0f) return kMiss;
  const float sq = std::sqrt(disc);
  const float t0 = (-b - sq) / (2.0f * a), t1 = (-b + sq) / (2.0f * a);
  if (t0 >= 0.0f) return t0;
  if (t1 >= 0.0f) return t1;
  return kMiss;
}

// Slab test against an axis-aligned box.
float hitBox(const Ray& r, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  float tNear = 0.0f, tFar = kMiss;
  for (int k = 0; k < 3; ++k) {
    const float o = r.origin[k], d = r.direction[k];
    if (std::fabs(d) < 1e-12f) {
      if (o < lo[k] || o > hi[k]) return kMiss;
      continue;
    }
    float t0 = (lo[k] - o) / d, t1 = (hi[k] - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
    if (tNear > tFar) return kMiss;
  }
  // A ray starting inside hits the far side.
  return tNear > 0.0f ? tNear : tFar;
}

float hitSphere(const Ray& r, const Eigen::Vector3f& centre, float radius) {
  const Eigen::Vector3f oc = r.origin - centre;
  return smallestPositiveRoot(r.direction.squaredNorm(), 2.0f * oc.dot(r.direction),
                              oc.squaredNorm() - radius * radius);
}

// A cylinder around z with |z| ≤ halfLength, optionally with flat caps.
float hitCylinder(const Ray& r, float radius, float halfLength, bool caps) {
  float best = kMiss;
  // The side: the infinite cylinder x² + y² = radius², kept where the hit is within the length.
  const Eigen::Vector2f o = r.origin.head<2>(), d = r.direction.head<2>();
  const float a = d.squaredNorm(), b = 2.0f * o.dot(d), c = o.squaredNorm() - radius * radius;
  if (a > 1e-12f) {
    const float disc = b * b - 4.0f * a * c;
    if (disc >= 0.0f) {
      const float sq = std::sqrt(disc);
      for (float t : {(-b - sq) / (2.0f * a), (-b + sq) / (2.0f * a)})
        if (t >= 0.0f && std::fabs(r.origin.z() + t * r.direction.z()) <= halfLength) best = std::min(best, t);
    }
  }
  // The caps: the planes z = ±halfLength, kept inside the radius.
  if (caps && std::fabs(r.direction.z()) > 1e-12f) {
    for (float z : {halfLength, -halfLength}) {
      const float t = (z - r.origin.z()) / r.direction.z();
      if (t >= 0.0f && (o + t * d).squaredNorm() <= radius * radius) best = std::min(best, t);
    }
  }
  return best;
}

// Möller–Trumbore ray/triangle test, both faces.
float hitTriangle(const Ray& r, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f e1 = b - a, e2 = c - a;
  const Eigen::Vector3f p = r.direction.cross(e2);
  const float det = e1.dot(p);
  if (std::fabs(det) < 1e-12f) return kMiss;
  const float inv = 1.0f / det;
  const Eigen::Vector3f s = r.origin - a;
  const float u = s.dot(p) * inv;
  if (u < 0.0f || u > 1.0f) return kMiss;
  const Eigen::Vector3f q = s.cross(e1);
  const float v = r.direction.dot(q) * inv;
  if (v < 0.0f || u + v > 1.0f) return kMiss;
  const float t = e2.dot(q) * inv;
  return t >= 0.0f ? t : kMiss;
}

float hitMesh(const Ray& r, const core::BodyVisual& body) {
  float best = kMiss;
  const long count = body.meshVertices.cols();
  for (long t = 0; t < body.meshTriangles.cols(); ++t) {
    const Eigen::Vector3i tri = body.meshTriangles.col(t);
    if ((tri.array() < 0).any() || (tri.array() >= count).any()) continue;
    best = std::min(best, hitTriangle(r, body.meshVertices.col(tri[0]), body.meshVertices.col(tri[1]),
                                      body.meshVertices.col(tri[2])));
  }
  return best;
}

}  // namespace

float BodyPicker::hitDistance(const core::BodyVisual& body, const core::Pose& pose, const Ray& ray) {
  // Move the ray into the body's frame; a rotation keeps lengths, so t is the same in both frames.
  const Eigen::Quaternionf toLocal = pose.orientation.normalized().conjugate();
  const Ray local{toLocal * (ray.origin - pose.position), toLocal * ray.direction};
  const Eigen::Vector3f s = body.size.cwiseAbs();
  switch (body.shape) {
    case Shape::Box:
      return hitBox(local, -0.5f * s, 0.5f * s);
    case Shape::Sphere:
      return hitSphere(local, Eigen::Vector3f::Zero(), s.x());
    case Shape::Cylinder:
      return hitCylinder(local, s.x(), 0.5f * s.y(), true);
    case Shape::Capsule: {
      const Eigen::Vector3f tip(0, 0, 0.5f * s.y());
      return std::min({hitCylinder(local, s.x(), 0.5f * s.y(), false), hitSphere(local, tip, s.x()),
                       hitSphere(local, -tip, s.x())});
    }
    case Shape::Plane: {
      // A plane is hit where the ray crosses z = 0 inside its extents.
      if (std::fabs(local.direction.z()) < 1e-12f) return kMiss;
      const float t = -local.origin.z() / local.direction.z();
      const Eigen::Vector3f p = local.origin + t * local.direction;
      return (t >= 0.0f && std::fabs(p.x()) <= 0.5f * s.x() && std::fabs(p.y()) <= 0.5f * s.y()) ? t : kMiss;
    }
    case Shape::Mesh:
      return hitMesh(local, body);
  }
  return kMiss;
}

int BodyPicker::pick(const SceneDrawList& scene, const Ray& ray) {
  int best = -1;
  float bestT = kMiss;
  for (int i = 0; i < scene.bodyCount(); ++i) {
    const float t = hitDistance(scene.description().bodies[static_cast<std::size_t>(i)], scene.pose(i), ray);
    if (t < bestT) bestT = t, best = i;
  }
  return best;
}

}  // namespace dojo::widgets
