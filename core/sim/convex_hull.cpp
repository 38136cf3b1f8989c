// Convex hulls with Bullet's btConvexHullComputer (Preparata–Hong, in LinearMath).
//
// 1. The hull's faces are planar polygons given as edge loops; each loop is fanned into triangles
//    from its first vertex.
// 2. Each triangle's winding is checked against the direction from the hull's centroid and flipped
//    if it faces inward, so the mesh is outward-facing whatever the library's convention.
// 3. Coplanarity: the thickness of the point cloud along its thinnest principal axis (smallest
//    eigenvector of the covariance) compared with its largest extent.
// 4. Collision: Bullet rounds convex hulls by a margin added outside the points, so the hull is
//    first shrunk by that margin (clamped to a quarter of its inner radius) and the shrink amount
//    becomes the shape's margin; the collision surface then matches the drawn hull up to rounded edges.
#include "core/sim/convex_hull.h"

#include <vector>

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>
#include <Eigen/Eigenvalues>

namespace dojo::sim {
namespace {
constexpr float kCollisionMargin = 0.004f;
constexpr float kShrinkClamp = 0.25f;
}  // namespace

bool pointsSpanVolume(const Eigen::Matrix3Xf& points, float relativeTolerance) {
  if (points.cols() < 4 || !points.allFinite()) return false;
  // Principal axes of the centred cloud (double precision for thin sets).
  const Eigen::Matrix3Xd p = points.cast<double>();
  const Eigen::Vector3d centre = p.rowwise().mean();
  const Eigen::Matrix3Xd centred = p.colwise() - centre;
  const Eigen::Matrix3d covariance = centred * centred.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d thinnest = solver.eigenvectors().col(0);
  // Thickness along the thinnest axis versus the largest extent.
  const double thickness = (thinnest.transpose() * centred).cwiseAbs().maxCoeff();
  const double extent = centred.colwise().norm().maxCoeff();
  return extent > 0.0 && thickness > relativeTolerance * extent;
}

HullMesh convexHullMesh(const Eigen::Matrix3Xf& points) {
  HullMesh mesh;
  if (!pointsSpanVolume(points)) return mesh;
  btConvexHullComputer hull;
  hull.compute(points.data(), 3 * static_cast<int>(sizeof(float)), static_cast<int>(points.cols()), 0.0f, 0.0f);

  // Hull vertices and their centroid.
  mesh.vertices.resize(3, hull.vertices.size());
  for (int i = 0; i < hull.vertices.size(); ++i)
    mesh.vertices.col(i) = Eigen::Vector3f(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  const Eigen::Vector3f centroid = mesh.vertices.rowwise().mean();

  // Fan every face's edge loop into triangles, outward-facing.
  std::vector<Eigen::Vector3i> triangles;
  for (int f = 0; f < hull.faces.size(); ++f) {
    std::vector<int> loop;
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* edge = first;
    do {
      loop.push_back(edge->getTargetVertex());
      edge = edge->getNextEdgeOfFace();
    } while (edge != first && loop.size() <= static_cast<std::size_t>(hull.vertices.size()));
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
      Eigen::Vector3i t(loop[0], loop[k], loop[k + 1]);
      const Eigen::Vector3f a = mesh.vertices.col(t[0]), b = mesh.vertices.col(t[1]), c = mesh.vertices.col(t[2]);
      if ((b - a).cross(c - a).dot((a + b + c) / 3.0f - centroid) < 0.0f) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }
  }
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t i = 0; i < triangles.size(); ++i) mesh.triangles.col(static_cast<Eigen::Index>(i)) = triangles[i];
  return mesh;
}

std::unique_ptr<btCollisionShape> makeConvexHullShape(const Eigen::Matrix3Xf& points) {
  // Shrink by the margin, then let the margin round the shape back out to the hull.
  btConvexHullComputer hull;
  const btScalar shrink = hull.compute(points.data(), 3 * static_cast<int>(sizeof(float)),
                                       static_cast<int>(points.cols()), kCollisionMargin, kShrinkClamp);
  auto shape = std::make_unique<btConvexHullShape>();
  if (shrink > 0.0f && hull.vertices.size() >= 4) {
    for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
    shape->setMargin(shrink);
  } else {
    // Too thin to shrink: the raw points with a small margin.
    for (Eigen::Index i = 0; i < points.cols(); ++i)
      shape->addPoint(btVector3(points(0, i), points(1, i), points(2, i)), false);
    shape->setMargin(0.001f);
  }
  shape->recalcLocalAabb();
  return shape;
}

}  // namespace dojo::sim
