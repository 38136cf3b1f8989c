#include "core/sim/shapes.h"

#include "core/sim/compound_shape.h"
#include "core/sim/convex_hull.h"

namespace dojo::sim {

core::BodyVisual::Shape visualShape(ShapeKind kind) {
  using Shape = core::BodyVisual::Shape;
  switch (kind) {
    case ShapeKind::Box:
      return Shape::Box;
    case ShapeKind::Sphere:
      return Shape::Sphere;
    case ShapeKind::Cylinder:
      return Shape::Cylinder;
    case ShapeKind::Capsule:
      return Shape::Capsule;
    case ShapeKind::Plane:
      return Shape::Plane;
    case ShapeKind::ConvexMesh:
    case ShapeKind::Compound:
      return Shape::Mesh;
  }
  return Shape::Box;
}

const char* shapeName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Box:
      return "box";
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::Cylinder:
      return "cylinder";
    case ShapeKind::Capsule:
      return "capsule";
    case ShapeKind::Plane:
      return "plane";
    case ShapeKind::ConvexMesh:
      return "convex_mesh";
    case ShapeKind::Compound:
      return "compound";
  }
  return "box";
}

core::BodyVisual shapeVisual(const ShapeSpec& shape, const std::string& name, const Eigen::Vector4f& color) {
  core::BodyVisual visual{.name = name, .shape = visualShape(shape.kind), .size = shape.size, .color = color};
  // A hull (or a compound's pieces) is drawn as its triangles; its size is their bounding box.
  if (shape.kind == ShapeKind::ConvexMesh || shape.kind == ShapeKind::Compound) {
    HullMesh mesh = shape.kind == ShapeKind::Compound ? compoundMesh(shape) : convexHullMesh(shape.vertices);
    if (mesh.vertices.cols() > 0) visual.size = mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff();
    visual.meshVertices = std::move(mesh.vertices);
    visual.meshTriangles = std::move(mesh.triangles);
  }
  return visual;
}

}  // namespace dojo::sim
