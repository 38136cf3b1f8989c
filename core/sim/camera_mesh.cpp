// Tessellation of drawables into the camera's triangles.
//
// 1. Boxes: one quad (two triangles) per face, corners ordered so that the face's outward axis is
//    (edge u) × (edge v).
// 2. Round shapes are surfaces of revolution about z: a profile of (radius, z) points from the
//    bottom up, turned through kCameraRoundSegments slices; a point of radius 0 is a pole (one
//    vertex, a fan of triangles), any other a ring of vertices. Cylinders are the profile
//    (0, −h) (r, −h) (r, h) (0, h); spheres and capsules add quarter-circle rings.
// 3. Planes are a square of kCameraPlaneHalfExtent at z = 0 facing +z, so the infinite collision
//    plane is seen out to the far plane.
#include "core/sim/camera_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace dojo::sim {
namespace {

using Shape = core::BodyVisual::Shape;

// Collects vertices and triangles, then packs them into matrices.
struct MeshBuilder {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  int vertex(float x, float y, float z) {
    vertices.emplace_back(x, y, z);
    return static_cast<int>(vertices.size()) - 1;
  }
  void triangle(int a, int b, int c) { triangles.emplace_back(a, b, c); }
  void quad(int a, int b, int c, int d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  CameraMesh take() const {
    CameraMesh mesh;
    mesh.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
    mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
    for (std::size_t i = 0; i < vertices.size(); ++i) mesh.vertices.col(static_cast<Eigen::Index>(i)) = vertices[i];
    for (std::size_t i = 0; i < triangles.size(); ++i) mesh.triangles.col(static_cast<Eigen::Index>(i)) = triangles[i];
    return mesh;
  }
};

// A box of full extents `size`: four corners per face, counter-clockwise seen from outside.
void addBox(MeshBuilder& m, const Eigen::Vector3f& size) {
  const Eigen::Vector3f h = 0.5f * size;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (float side : {1.0f, -1.0f}) {
      // Corners in (u, v) order (−,−) (+,−) (+,+) (−,+) face +axis; reversed they face −axis.
      const float us[4] = {-1, 1, 1, -1};
      const float vs[4] = {-1, -1, 1, 1};
      int corner[4];
      for (int i = 0; i < 4; ++i) {
        Eigen::Vector3f p;
        p[axis] = side * h[axis];
        p[u] = us[i] * h[u];
        p[v] = vs[i] * h[v];
        corner[i] = m.vertex(p.x(), p.y(), p.z());
      }
      if (side > 0)
        m.quad(corner[0], corner[1], corner[2], corner[3]);
      else
        m.quad(corner[3], corner[2], corner[1], corner[0]);
    }
  }
}

// A surface of revolution about z from a bottom-to-top profile of (radius, z) points.
void addLathe(MeshBuilder& m, const std::vector<std::pair<float, float>>& profile) {
  const int n = kCameraRoundSegments;
  // Each profile point becomes a pole (radius 0) or a ring; `first` is its first vertex.
  std::vector<int> first;
  for (const auto& [radius, z] : profile) {
    first.push_back(static_cast<int>(m.vertices.size()));
    if (radius <= 0.0f) {
      m.vertex(0.0f, 0.0f, z);
      continue;
    }
    for (int j = 0; j < n; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / n;
      m.vertex(radius * static_cast<float>(std::cos(angle)), radius * static_cast<float>(std::sin(angle)), z);
    }
  }
  // Bands between consecutive profile points: fans at poles, quads between rings.
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    const bool lowerPole = profile[k].first <= 0.0f;
    const bool upperPole = profile[k + 1].first <= 0.0f;
    if (lowerPole && upperPole) continue;
    for (int j = 0; j < n; ++j) {
      const int next = (j + 1) % n;
      if (lowerPole)
        m.triangle(first[k], first[k + 1] + next, first[k + 1] + j);
      else if (upperPole)
        m.triangle(first[k] + j, first[k] + next, first[k + 1]);
      else
        m.quad(first[k] + j, first[k] + next, first[k + 1] + next, first[k + 1] + j);
    }
  }
}

// Quarter-circle rings of a hemisphere of radius r centred at height zc, from its equator
// (excluded) towards the pole (included) on the side `sign` (+1 up, −1 down), `rings` steps.
std::vector<std::pair<float, float>> hemisphere(float r, float zc, float sign, int rings) {
  std::vector<std::pair<float, float>> out;
  for (int i = 1; i <= rings; ++i) {
    const double angle = 0.5 * std::numbers::pi * i / rings;
    const float radius = i == rings ? 0.0f : r * static_cast<float>(std::cos(angle));
    out.emplace_back(radius, zc + sign * r * static_cast<float>(std::sin(angle)));
  }
  return out;
}

}  // namespace

CameraMesh cameraMeshOf(const core::BodyVisual& visual) {
  MeshBuilder m;
  const Eigen::Vector3f& s = visual.size;
  switch (visual.shape) {
    case Shape::Box:
      addBox(m, s);
      break;
    case Shape::Cylinder: {
      const float r = s.x();
      const float h = 0.5f * s.y();
      addLathe(m, {{0.0f, -h}, {r, -h}, {r, h}, {0.0f, h}});
      break;
    }
    case Shape::Sphere:
    case Shape::Capsule: {
      // A capsule is a cylinder of length s.y between two hemispheres; a sphere has length 0.
      const float r = s.x();
      const float h = visual.shape == Shape::Capsule ? 0.5f * s.y() : 0.0f;
      const int rings = 4;
      std::vector<std::pair<float, float>> profile = hemisphere(r, -h, -1.0f, rings);
      std::reverse(profile.begin(), profile.end());
      profile.emplace_back(r, -h);
      if (h > 0.0f) profile.emplace_back(r, h);
      for (const auto& ring : hemisphere(r, h, 1.0f, rings)) profile.push_back(ring);
      addLathe(m, profile);
      break;
    }
    case Shape::Plane: {
      const float L = kCameraPlaneHalfExtent;
      m.quad(m.vertex(-L, -L, 0.0f), m.vertex(L, -L, 0.0f), m.vertex(L, L, 0.0f), m.vertex(-L, L, 0.0f));
      break;
    }
    case Shape::Mesh:
      return {visual.meshVertices, visual.meshTriangles};
  }
  return m.take();
}

}  // namespace dojo::sim
