#include "widgets/viewport/primitive_meshes.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {
namespace {

constexpr float kPi = 3.14159265358979f;

// Appends a triangle by vertex index.
void addTriangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Appends one vertex and returns its index.
std::uint32_t addVertex(TriangleMesh& mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  mesh.positions.push_back(p);
  mesh.normals.push_back(n);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

}  // namespace

void LineSet::add(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& color) {
  positions.push_back(a);
  positions.push_back(b);
  colors.push_back(color);
  colors.push_back(color);
}

TriangleMesh PrimitiveMeshes::box() {
  TriangleMesh mesh;
  // Each face gets its own four vertices so its normal is flat: axis k, sign ±1.
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      // Two in-face directions u, v with u × v = n, so the quad winds counter-clockwise outside.
      Eigen::Vector3f u = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      const Eigen::Vector3f v = n.cross(u);
      const Eigen::Vector3f c = 0.5f * n;
      const std::uint32_t first = addVertex(mesh, c - 0.5f * u - 0.5f * v, n);
      addVertex(mesh, c + 0.5f * u - 0.5f * v, n);
      addVertex(mesh, c + 0.5f * u + 0.5f * v, n);
      addVertex(mesh, c - 0.5f * u + 0.5f * v, n);
      addTriangle(mesh, first, first + 1, first + 2);
      addTriangle(mesh, first, first + 2, first + 3);
    }
  }
  return mesh;
}

TriangleMesh PrimitiveMeshes::sphere(int segments, int rings) {
  segments = std::max(segments, 3);
  rings = std::max(rings, 2);
  TriangleMesh mesh;
  // A grid of latitude (ring) × longitude (segment) vertices; on a unit sphere the normal is the position.
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * static_cast<float>(r) / static_cast<float>(rings);  // from +z down
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      addVertex(mesh, p, p.normalized());
    }
  }
  // Two triangles per quad, one at the poles where the quad collapses.
  const auto at = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      if (r != 0) addTriangle(mesh, at(r, s), at(r + 1, s), at(r, s + 1));
      if (r != rings - 1) addTriangle(mesh, at(r, s + 1), at(r + 1, s), at(r + 1, s + 1));
    }
  }
  return mesh;
}

TriangleMesh PrimitiveMeshes::cylinder(int segments) {
  segments = std::max(segments, 3);
  TriangleMesh mesh;
  // The side: a strip of vertex pairs (bottom, top) with radial normals.
  for (int s = 0; s <= segments; ++s) {
    const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
    const Eigen::Vector3f radial(std::cos(phi), std::sin(phi), 0.0f);
    addVertex(mesh, radial - Eigen::Vector3f(0, 0, 0.5f), radial);
    addVertex(mesh, radial + Eigen::Vector3f(0, 0, 0.5f), radial);
  }
  for (int s = 0; s < segments; ++s) {
    const auto b0 = static_cast<std::uint32_t>(2 * s), t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    addTriangle(mesh, b0, b1, t1);
    addTriangle(mesh, b0, t1, t0);
  }
  // The caps: a fan around a centre vertex, with axial normals.
  for (float sign : {1.0f, -1.0f}) {
    const Eigen::Vector3f n(0, 0, sign);
    const std::uint32_t centre = addVertex(mesh, 0.5f * n, n);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
      addVertex(mesh, Eigen::Vector3f(std::cos(phi), std::sin(phi), 0.5f * sign), n);
    }
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s);
      if (sign > 0)
        addTriangle(mesh, centre, a, a + 1);
      else
        addTriangle(mesh, centre, a + 1, a);
    }
  }
  return mesh;
}

TriangleMesh PrimitiveMeshes::cone(int segments) {
  segments = std::max(segments, 3);
  TriangleMesh mesh;
  // The side: one (base, apex) vertex pair per segment edge; normals tilt up by the 45° slope.
  for (int s = 0; s <= segments; ++s) {
    const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
    const Eigen::Vector3f radial(std::cos(phi), std::sin(phi), 0.0f);
    const Eigen::Vector3f n = (radial + Eigen::Vector3f::UnitZ()).normalized();
    addVertex(mesh, radial, n);
    addVertex(mesh, Eigen::Vector3f::UnitZ(), n);
  }
  for (int s = 0; s < segments; ++s) {
    const auto b0 = static_cast<std::uint32_t>(2 * s);
    addTriangle(mesh, b0, b0 + 2, b0 + 1);
  }
  // The base: a fan facing −z.
  const Eigen::Vector3f down = -Eigen::Vector3f::UnitZ();
  const std::uint32_t centre = addVertex(mesh, Eigen::Vector3f::Zero(), down);
  for (int s = 0; s <= segments; ++s) {
    const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
    addVertex(mesh, Eigen::Vector3f(std::cos(phi), std::sin(phi), 0.0f), down);
  }
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s);
    addTriangle(mesh, centre, a + 1, a);
  }
  return mesh;
}

TriangleMesh PrimitiveMeshes::torus(float minorRadius, int segments, int tubeSegments) {
  segments = std::max(segments, 3);
  tubeSegments = std::max(tubeSegments, 3);
  TriangleMesh mesh;
  // A grid of (around z) × (around the tube) vertices; the normal points from the tube's centre line.
  for (int s = 0; s <= segments; ++s) {
    const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
    const Eigen::Vector3f radial(std::cos(phi), std::sin(phi), 0.0f);
    for (int t = 0; t <= tubeSegments; ++t) {
      const float theta = 2.0f * kPi * static_cast<float>(t) / static_cast<float>(tubeSegments);
      const Eigen::Vector3f n = std::cos(theta) * radial + std::sin(theta) * Eigen::Vector3f::UnitZ();
      addVertex(mesh, radial + minorRadius * n, n);
    }
  }
  const auto at = [&](int s, int t) { return static_cast<std::uint32_t>(s * (tubeSegments + 1) + t); };
  for (int s = 0; s < segments; ++s)
    for (int t = 0; t < tubeSegments; ++t) {
      addTriangle(mesh, at(s, t), at(s + 1, t), at(s + 1, t + 1));
      addTriangle(mesh, at(s, t), at(s + 1, t + 1), at(s, t + 1));
    }
  return mesh;
}

TriangleMesh PrimitiveMeshes::plane() {
  TriangleMesh mesh;
  const Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
  addVertex(mesh, {-0.5f, -0.5f, 0.0f}, n);
  addVertex(mesh, {0.5f, -0.5f, 0.0f}, n);
  addVertex(mesh, {0.5f, 0.5f, 0.0f}, n);
  addVertex(mesh, {-0.5f, 0.5f, 0.0f}, n);
  addTriangle(mesh, 0, 1, 2);
  addTriangle(mesh, 0, 2, 3);
  return mesh;
}

TriangleMesh PrimitiveMeshes::fromTriangles(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles) {
  TriangleMesh mesh;
  const long count = vertices.cols();
  for (long t = 0; t < triangles.cols(); ++t) {
    // Skip triangles that point outside the vertex list or have no area (no normal).
    const Eigen::Vector3i tri = triangles.col(t);
    if ((tri.array() < 0).any() || (tri.array() >= count).any()) continue;
    const Eigen::Vector3f a = vertices.col(tri[0]), b = vertices.col(tri[1]), c = vertices.col(tri[2]);
    const Eigen::Vector3f normal = (b - a).cross(c - a);
    if (!(normal.norm() > 1e-12f)) continue;
    // Unshared vertices give each triangle its own flat normal.
    const Eigen::Vector3f n = normal.normalized();
    const std::uint32_t first = addVertex(mesh, a, n);
    addVertex(mesh, b, n);
    addVertex(mesh, c, n);
    addTriangle(mesh, first, first + 1, first + 2);
  }
  return mesh;
}

LineSet PrimitiveMeshes::grid(float halfExtent, float spacing, int majorEvery) {
  LineSet lines;
  if (!(spacing > 0.0f) || !(halfExtent > 0.0f)) return lines;
  const Eigen::Vector3f minor(0.33f, 0.35f, 0.38f), major(0.45f, 0.47f, 0.5f);
  const int n = static_cast<int>(std::floor(halfExtent / spacing));
  const float e = static_cast<float>(n) * spacing;
  // Lines parallel to y at each x, and parallel to x at each y; the axes draw the ones through 0.
  for (int i = -n; i <= n; ++i) {
    const float c = static_cast<float>(i) * spacing;
    const Eigen::Vector3f& color = (majorEvery > 0 && i % majorEvery == 0) ? major : minor;
    if (i == 0) {
      // Only the negative halves: the positive halves are covered by the X and Y axes.
      lines.add({-e, 0, 0}, {0, 0, 0}, major);
      lines.add({0, -e, 0}, {0, 0, 0}, major);
      lines.add({1.0f, 0, 0}, {e, 0, 0}, major);
      lines.add({0, 1.0f, 0}, {0, e, 0}, major);
      continue;
    }
    lines.add({c, -e, 0}, {c, e, 0}, color);
    lines.add({-e, c, 0}, {e, c, 0}, color);
  }
  return lines;
}

LineSet PrimitiveMeshes::axes(float length) {
  LineSet lines;
  lines.add({0, 0, 0}, {length, 0, 0}, {0.95f, 0.25f, 0.2f});
  lines.add({0, 0, 0}, {0, length, 0}, {0.3f, 0.85f, 0.3f});
  lines.add({0, 0, 0}, {0, 0, length}, {0.3f, 0.5f, 1.0f});
  return lines;
}

LineSet PrimitiveMeshes::boxEdges(const Eigen::Vector3f& min, const Eigen::Vector3f& max,
                                  const Eigen::Vector3f& color) {
  LineSet lines;
  // Corner k has coordinate `max` on axis a when bit a of k is set.
  const auto corner = [&](int k) {
    return Eigen::Vector3f(k & 1 ? max.x() : min.x(), k & 2 ? max.y() : min.y(), k & 4 ? max.z() : min.z());
  };
  // Each edge joins two corners that differ in one bit.
  for (int k = 0; k < 8; ++k)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(k & bit)) lines.add(corner(k), corner(k | bit), color);
  return lines;
}

}  // namespace dojo::widgets
