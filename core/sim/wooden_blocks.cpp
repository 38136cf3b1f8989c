// The wooden blocks of gripper-spec §1.4, built exactly from the table's dimensions and masses.
//
// Boxes and the cylinder are primitives; the prism and the segment are convex meshes whose points
// are shifted so that their centroid (mass_properties.h) is the body origin, as convex-mesh bodies
// require.
#include "core/sim/wooden_blocks.h"

#include <cmath>
#include <numbers>

#include "core/sim/mass_properties.h"

namespace dojo::sim {
namespace {

constexpr int kSegmentArcPoints = 17;

ShapeSpec boxShape(float x, float y, float z) {
  ShapeSpec shape;
  shape.kind = ShapeKind::Box;
  shape.size = Eigen::Vector3f(x, y, z);
  return shape;
}

// A convex mesh of `points`, moved so that its centroid is the origin.
ShapeSpec centredMesh(Eigen::Matrix3Xf points) {
  ShapeSpec shape;
  shape.kind = ShapeKind::ConvexMesh;
  shape.vertices = points;
  const Eigen::Vector3f centroid = massProperties(shape).centroid.cast<float>();
  shape.vertices = points.colwise() - centroid;
  shape.size = shape.vertices.rowwise().maxCoeff() - shape.vertices.rowwise().minCoeff();
  return shape;
}

// An equilateral triangle of side 0.04 in the x–z plane, extruded 0.03 along y.
ShapeSpec trianglePrism() {
  const float side = 0.04f;
  const float height = side * std::sqrt(3.0f) / 2.0f;
  Eigen::Matrix3Xf points(3, 6);
  for (int k = 0; k < 2; ++k) {
    const float y = k == 0 ? -0.015f : 0.015f;
    points.col(3 * k + 0) = Eigen::Vector3f(-side / 2, y, 0.0f);
    points.col(3 * k + 1) = Eigen::Vector3f(side / 2, y, 0.0f);
    points.col(3 * k + 2) = Eigen::Vector3f(0.0f, y, height);
  }
  return centredMesh(points);
}

// A circular segment of chord 0.05 (y) and rise 0.02 (z), 0.03 thick (x).
ShapeSpec circularSegment() {
  const float chord = 0.05f;
  const float rise = 0.02f;
  const float radius = (chord * chord / 4.0f + rise * rise) / (2.0f * rise);
  const float half = std::asin(chord / (2.0f * radius));
  Eigen::Matrix3Xf points(3, 2 * kSegmentArcPoints);
  for (int k = 0; k < 2; ++k) {
    const float x = k == 0 ? -0.015f : 0.015f;
    for (int i = 0; i < kSegmentArcPoints; ++i) {
      const float angle = -half + 2.0f * half * static_cast<float>(i) / (kSegmentArcPoints - 1);
      points.col(k * kSegmentArcPoints + i) =
          Eigen::Vector3f(x, radius * std::sin(angle), radius * std::cos(angle) - (radius - rise));
    }
  }
  return centredMesh(points);
}

}  // namespace

const char* woodenBlockName(WoodenBlock block) {
  switch (block) {
    case WoodenBlock::Cube:
      return "cube";
    case WoodenBlock::Cuboid0:
      return "cuboid0";
    case WoodenBlock::Cuboid1:
      return "cuboid1";
    case WoodenBlock::Cylinder:
      return "cylinder";
    case WoodenBlock::TrianglePrism:
      return "triangle_prism";
    case WoodenBlock::CircularSegment:
      return "circular_segment";
  }
  return "cube";
}

BodySpec woodenBlockBody(WoodenBlock block, const std::string& name) {
  BodySpec body;
  body.name = name;
  body.material.friction = 1.0f;
  body.color = Eigen::Vector4f(0.76f, 0.60f, 0.42f, 1.0f);
  switch (block) {
    case WoodenBlock::Cube:
      body.shape = boxShape(0.03f, 0.03f, 0.03f);
      body.mass = 0.020f;
      break;
    case WoodenBlock::Cuboid0:
      body.shape = boxShape(0.03f, 0.06f, 0.03f);
      body.mass = 0.035f;
      break;
    case WoodenBlock::Cuboid1:
      body.shape = boxShape(0.015f, 0.09f, 0.03f);
      body.mass = 0.025f;
      break;
    case WoodenBlock::Cylinder:
      body.shape.kind = ShapeKind::Cylinder;
      body.shape.size = Eigen::Vector3f(0.015f, 0.06f, 0.0f);
      body.mass = 0.025f;
      body.material.rollingFriction = 0.004f;
      break;
    case WoodenBlock::TrianglePrism:
      body.shape = trianglePrism();
      body.mass = 0.020f;
      break;
    case WoodenBlock::CircularSegment:
      body.shape = circularSegment();
      body.mass = 0.014f;
      break;
  }
  return body;
}

}  // namespace dojo::sim
