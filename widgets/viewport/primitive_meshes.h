#pragma once
// PrimitiveMeshes: triangle and line geometry for the viewport, as plain arrays (no OpenGL).

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace dojo::widgets {

/// An indexed triangle mesh with one unit normal per vertex.
struct TriangleMesh {
  /// Vertex positions in the shape's local frame.
  std::vector<Eigen::Vector3f> positions;
  /// Unit normals, one per position.
  std::vector<Eigen::Vector3f> normals;
  /// Three indices into positions per triangle, counter-clockwise seen from outside.
  std::vector<std::uint32_t> indices;

  /// Number of vertices.
  int vertexCount() const { return static_cast<int>(positions.size()); }
  /// Number of triangles.
  int triangleCount() const { return static_cast<int>(indices.size() / 3); }
};

/// Coloured line segments: positions and colours come in pairs, one pair per segment.
struct LineSet {
  /// Segment end points in metres.
  std::vector<Eigen::Vector3f> positions;
  /// RGB colour per end point, in [0, 1].
  std::vector<Eigen::Vector3f> colors;

  /// Appends one segment of a single colour.
  void add(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& color);
  /// Number of segments.
  int segmentCount() const { return static_cast<int>(positions.size() / 2); }
};

/// Unit-sized primitive meshes, shared by every body of a shape and scaled by the model matrix.
class PrimitiveMeshes {
 public:
  /// Sides around the sphere and cylinder.
  static constexpr int kSegments = 32;
  /// Latitude bands of the sphere.
  static constexpr int kRings = 16;

  /// A cube with corners at ±0.5 (full extent 1), flat-shaded: 24 vertices, 12 triangles.
  static TriangleMesh box();
  /// A UV sphere of radius 1: (rings + 1) × (segments + 1) vertices, 2 · segments · (rings − 1) triangles.
  static TriangleMesh sphere(int segments = kSegments, int rings = kRings);
  /// A closed cylinder of radius 1 along z from −0.5 to 0.5, with flat caps.
  static TriangleMesh cylinder(int segments = kSegments);
  /// A closed cone of base radius 1 along z, base at z = 0 and apex at z = 1 (gizmo arrow tips).
  static TriangleMesh cone(int segments = kSegments);
  /// A torus around z with major radius 1 and tube radius `minorRadius` (the gizmo's yaw ring).
  static TriangleMesh torus(float minorRadius = 0.03f, int segments = 64, int tubeSegments = 8);
  /// A square of side 1 in the xy plane, centred, normal +z: 4 vertices, 2 triangles.
  static TriangleMesh plane();
  /// A flat-shaded mesh from 3 × V vertices and 3 × T triangle indices; triangles with an index out of
  /// range or zero area are skipped, so bad scene data never crashes the viewport.
  static TriangleMesh fromTriangles(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles);

  /// Ground grid in the z = 0 plane: lines every `spacing` metres out to ±halfExtent, every
  /// `majorEvery`-th line brighter; the lines through the origin leave their first metre along +x
  /// and +y free for axes(1).
  static LineSet grid(float halfExtent = 10.0f, float spacing = 0.5f, int majorEvery = 2);
  /// X (red), Y (green) and Z (blue) axes from the origin, `length` metres long.
  static LineSet axes(float length = 1.0f);
  /// The 12 edges of an axis-aligned box, in one colour.
  static LineSet boxEdges(const Eigen::Vector3f& min, const Eigen::Vector3f& max, const Eigen::Vector3f& color);
};

}  // namespace dojo::widgets
