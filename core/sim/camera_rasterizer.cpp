// The camera's software rasterizer (gripper-spec §7: z-buffer over hull faces, boxes and the floor
// quad, back-face cull, near-plane clip, an ID buffer as the mask, flat Lambert RGB).
//
// 1. Each part's vertices go to the camera frame once per frame, in double: a floor quad is
//    1000 m wide, and float would move its plane by a tenth of a millimetre.
// 2. A triangle is culled when it faces away from the camera or edge-on (its outward normal n has
//    n · a ≥ 0 for a vertex a, the camera being at the origin), and skipped when it lies wholly
//    before the near plane or beyond the far plane.
// 3. A triangle crossing the near plane is clipped to z ≥ near (Sutherland–Hodgman against one
//    plane gives 3 or 4 vertices), then drawn as a fan.
// 4. Depth is exact per pixel: on the triangle's plane n · p = n · a, the point seen along the ray
//    ((u − cx)/fx, (v − cy)/fy, 1)·z has 1/z = (n · ray)/(n · a), which is linear in (u, v); its
//    three coefficients are computed once per triangle from the plane, not from projected vertices.
// 5. Coverage: pixel centres (c + 0.5, r + 0.5) inside or on the edges of the projected triangle
//    (edge functions, evaluated incrementally along each row); shared edges may be drawn twice and
//    the depth test keeps one. Fragments nearer than what the pixel holds win.
// 6. The mask takes the part index, RGB the part's colour times ambient + (1 − ambient)·max(0, n·l)
//    with the triangle's unit normal and the light direction, both in the camera frame.
#include "core/sim/camera_rasterizer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace dojo::sim {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The image being drawn and the constants of this frame.
struct Target {
  int width;
  int height;
  float* depth;
  std::int32_t* mask;
  std::uint8_t* rgb;  // nullptr when RGB is not drawn
  double invFar;
};

// 1/z over a triangle's plane as a linear function of image coordinates.
struct DepthPlane {
  double a;  // per unit of u
  double b;  // per unit of v
  double c;  // at (u, v) = (0, 0)
};

// What a triangle writes into the pixels it wins.
struct Fragment {
  std::int32_t id;
  std::uint8_t color[3];
};

// Clips the triangle `in` to z ≥ near; returns the vertex count of the result (0, 3 or 4).
int clipToNear(const Vector3d (&in)[3], double near, Vector3d (&out)[4]) {
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Vector3d& a = in[i];
    const Vector3d& b = in[(i + 1) % 3];
    const bool aInside = a.z() >= near;
    const bool bInside = b.z() >= near;
    if (aInside) out[count++] = a;
    if (aInside != bInside) {
      const double t = (near - a.z()) / (b.z() - a.z());
      Vector3d p = a + t * (b - a);
      p.z() = near;
      out[count++] = p;
    }
  }
  return count;
}

// Draws one projected triangle: every pixel centre inside it whose depth beats the z-buffer's.
void fillTriangle(const Vector2d& p0, const Vector2d& p1, const Vector2d& p2, const DepthPlane& plane,
                  const Fragment& fragment, Target& t) {
  // Orientation: edge functions are taken positive inside whichever way the triangle winds.
  const double area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p1.y() - p0.y()) * (p2.x() - p0.x());
  if (!(std::abs(area) > 0.0) || !std::isfinite(area)) return;
  const double sign = area > 0.0 ? 1.0 : -1.0;

  // Pixel range: centres within the bounding box, clamped to the image before rounding.
  const double uMin = std::max(std::min({p0.x(), p1.x(), p2.x()}), -1.0);
  const double uMax = std::min(std::max({p0.x(), p1.x(), p2.x()}), t.width + 1.0);
  const double vMin = std::max(std::min({p0.y(), p1.y(), p2.y()}), -1.0);
  const double vMax = std::min(std::max({p0.y(), p1.y(), p2.y()}), t.height + 1.0);
  const int c0 = std::max(0, static_cast<int>(std::ceil(uMin - 0.5)));
  const int c1 = std::min(t.width - 1, static_cast<int>(std::floor(uMax - 0.5)));
  const int r0 = std::max(0, static_cast<int>(std::ceil(vMin - 0.5)));
  const int r1 = std::min(t.height - 1, static_cast<int>(std::floor(vMax - 0.5)));
  if (c0 > c1 || r0 > r1) return;

  // Edge i runs from vertex i to vertex i + 1: E(u, v) = eu·u + ev·v + e0, ≥ 0 inside.
  const Vector2d* p[3] = {&p0, &p1, &p2};
  double eu[3], ev[3], e0[3];
  for (int i = 0; i < 3; ++i) {
    const Vector2d& a = *p[i];
    const Vector2d& b = *p[(i + 1) % 3];
    eu[i] = -sign * (b.y() - a.y());
    ev[i] = sign * (b.x() - a.x());
    e0[i] = sign * ((b.y() - a.y()) * a.x() - (b.x() - a.x()) * a.y());
  }

  // Scan the rows, stepping the edge functions and 1/z one pixel at a time.
  const double uStart = c0 + 0.5;
  for (int r = r0; r <= r1; ++r) {
    const double v = r + 0.5;
    double e[3];
    for (int i = 0; i < 3; ++i) e[i] = eu[i] * uStart + ev[i] * v + e0[i];
    double invZ = plane.a * uStart + plane.b * v + plane.c;
    const int row = r * t.width;
    for (int c = c0; c <= c1; ++c) {
      if (e[0] >= 0.0 && e[1] >= 0.0 && e[2] >= 0.0 && invZ > t.invFar) {
        const auto z = static_cast<float>(1.0 / invZ);
        const int index = row + c;
        if (z < t.depth[index]) {
          t.depth[index] = z;
          t.mask[index] = fragment.id;
          if (t.rgb) std::copy(fragment.color, fragment.color + 3, t.rgb + 3 * index);
        }
      }
      for (int i = 0; i < 3; ++i) e[i] += eu[i];
      invZ += plane.a;
    }
  }
}

}  // namespace

void CameraRasterizer::render(const CameraGeometry& geometry, const Pose& cameraPose, const CameraIntrinsics& k,
                              const CameraShading& shading, CameraImage& image, bool withRgb) {
  // Clear the image: far and nothing everywhere (the vectors keep their capacity).
  const int pixels = k.width * k.height;
  image.width = k.width;
  image.height = k.height;
  image.depth.assign(static_cast<std::size_t>(pixels), static_cast<float>(k.far));
  image.mask.assign(static_cast<std::size_t>(pixels), -1);
  if (withRgb)
    image.rgb.assign(static_cast<std::size_t>(3 * pixels), 0);
  else
    image.rgb.clear();
  Target target{k.width,    k.height, image.depth.data(), image.mask.data(), withRgb ? image.rgb.data() : nullptr,
                1.0 / k.far};

  // World → camera, and the light in the camera frame.
  const Eigen::Matrix3d cameraToWorld = cameraPose.orientation.cast<double>().normalized().toRotationMatrix();
  const Eigen::Matrix3d worldToCamera = cameraToWorld.transpose();
  const Vector3d cameraOrigin = cameraPose.position.cast<double>();
  const Vector3d light = worldToCamera * shading.lightDirection.normalized();

  m_cameraVertices.resize(static_cast<std::size_t>(geometry.vertices().cols()));
  const auto& parts = geometry.parts();
  for (std::size_t partIndex = 0; partIndex < parts.size(); ++partIndex) {
    const CameraGeometry::Part& part = parts[partIndex];
    const Pose& pose = geometry.poses()[partIndex];

    // The part's vertices in the camera frame.
    const Eigen::Matrix3d rotation = worldToCamera * pose.orientation.cast<double>().normalized().toRotationMatrix();
    const Vector3d translation = worldToCamera * (pose.position.cast<double>() - cameraOrigin);
    for (int i = part.firstVertex; i < part.firstVertex + part.numVertices; ++i)
      m_cameraVertices[static_cast<std::size_t>(i)] =
          rotation * geometry.vertices().col(i).cast<double>() + translation;

    for (int tri = part.firstTriangle; tri < part.firstTriangle + part.numTriangles; ++tri) {
      const Vector3d corners[3] = {m_cameraVertices[static_cast<std::size_t>(geometry.triangles()(0, tri))],
                                   m_cameraVertices[static_cast<std::size_t>(geometry.triangles()(1, tri))],
                                   m_cameraVertices[static_cast<std::size_t>(geometry.triangles()(2, tri))]};

      // Cull back faces and edge-on faces, and triangles wholly outside the clip planes.
      const Vector3d normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
      const double offset = normal.dot(corners[0]);
      if (!(offset < 0.0)) continue;
      const double zMin = std::min({corners[0].z(), corners[1].z(), corners[2].z()});
      const double zMax = std::max({corners[0].z(), corners[1].z(), corners[2].z()});
      if (zMax < k.near || zMin > k.far) continue;

      // 1/z over the triangle's plane, linear in image coordinates.
      const DepthPlane plane{normal.x() / (k.fx * offset), normal.y() / (k.fy * offset),
                             (normal.z() - normal.x() * k.cx / k.fx - normal.y() * k.cy / k.fy) / offset};

      // The triangle's mask id and flat Lambert colour.
      Fragment fragment{static_cast<std::int32_t>(partIndex), {0, 0, 0}};
      if (withRgb) {
        const double lit = shading.ambient + (1.0 - shading.ambient) * std::max(0.0, normal.normalized().dot(light));
        for (int ch = 0; ch < 3; ++ch)
          fragment.color[ch] =
              static_cast<std::uint8_t>(std::lround(std::clamp(part.color[ch] * lit, 0.0, 1.0) * 255.0));
      }

      // Clip at the near plane, project and draw the polygon as a fan.
      Vector3d polygon[4];
      int count = 3;
      if (zMin < k.near)
        count = clipToNear(corners, k.near, polygon);
      else
        std::copy(corners, corners + 3, polygon);
      Vector2d projected[4];
      for (int i = 0; i < count; ++i)
        projected[i] =
            Vector2d(k.fx * polygon[i].x() / polygon[i].z() + k.cx, k.fy * polygon[i].y() / polygon[i].z() + k.cy);
      for (int i = 1; i + 1 < count; ++i)
        fillTriangle(projected[0], projected[i], projected[i + 1], plane, fragment, target);
    }
  }
}

}  // namespace dojo::sim
