// Mass properties of uniform solids.
//
// 1. Primitives use the closed forms: box m(b²+c²)/12; sphere 2mr²/5; cylinder m(3r²+L²)/12 across
//    and mr²/2 along; capsule = cylinder + two hemispheres moved out by the parallel-axis theorem
//    (each hemisphere 2mr²/5 about the capsule's centre along its axis, m(2r²/5 + L²/4 + 3Lr/8)
//    across).
// 2. A convex mesh is its hull's triangles, each closing a tetrahedron with an interior point;
//    the tetrahedron (0, a, b, c) has volume det[a b c]/6 and second moment
//    V/20 · (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c; inertia = trace(C)·1 − C.
// 3. A compound adds its pieces, each turned by its pose, shifted to the common centroid by the
//    parallel-axis theorem.
// 4. The principal frame diagonalises the inertia (Eigen's symmetric solver, ascending moments);
//    the axes are made right-handed so they form a rotation.
#include "core/sim/mass_properties.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/sim/convex_hull.h"

namespace dojo::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A diagonal inertia (volume, then the three moments) about the origin.
MassProperties diagonal(double volume, double ixx, double iyy, double izz) {
  MassProperties p;
  p.volume = volume;
  p.inertia = Eigen::Vector3d(ixx, iyy, izz).asDiagonal();
  return p;
}

// The hull of the points, split into tetrahedra from an interior point.
MassProperties hullProperties(const Eigen::Matrix3Xf& points) {
  MassProperties p;
  const HullMesh mesh = convexHullMesh(points);
  if (mesh.triangles.cols() == 0) return p;
  const Eigen::Matrix3Xd v = mesh.vertices.cast<double>();
  const Eigen::Vector3d origin = v.rowwise().mean();
  // Volume, first and second moments about `origin`.
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3d a = v.col(mesh.triangles(0, t)) - origin;
    const Eigen::Vector3d b = v.col(mesh.triangles(1, t)) - origin;
    const Eigen::Vector3d c = v.col(mesh.triangles(2, t)) - origin;
    const double volume = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    p.volume += volume;
    first += volume * s / 4.0;
    second += volume / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(p.volume > 0.0)) return MassProperties{};
  // Move the second moment to the centroid, then turn it into an inertia tensor.
  const Eigen::Vector3d centroid = first / p.volume;
  const Eigen::Matrix3d central = second - p.volume * centroid * centroid.transpose();
  p.centroid = origin + centroid;
  p.inertia = central.trace() * Eigen::Matrix3d::Identity() - central;
  return p;
}

// The sum of the pieces, in the compound's frame, about their common centroid.
MassProperties compoundProperties(const std::vector<CompoundPiece>& pieces) {
  MassProperties sum;
  std::vector<MassProperties> placed;
  for (const CompoundPiece& piece : pieces) {
    MassProperties p = massProperties(piece.shape);
    const Eigen::Matrix3d r = piece.pose.orientation.normalized().toRotationMatrix().cast<double>();
    p.centroid = r * p.centroid + piece.pose.position.cast<double>();
    p.inertia = r * p.inertia * r.transpose();
    sum.volume += p.volume;
    sum.centroid += p.volume * p.centroid;
    placed.push_back(p);
  }
  if (!(sum.volume > 0.0)) return MassProperties{};
  sum.centroid /= sum.volume;
  for (const MassProperties& p : placed) {
    const Eigen::Vector3d d = p.centroid - sum.centroid;
    sum.inertia += p.inertia + p.volume * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return sum;
}

}  // namespace

MassProperties massProperties(const ShapeSpec& shape) {
  const Eigen::Vector3d s = shape.size.cast<double>();
  switch (shape.kind) {
    case ShapeKind::Box: {
      const double v = s.x() * s.y() * s.z();
      return diagonal(v, v * (s.y() * s.y() + s.z() * s.z()) / 12.0, v * (s.x() * s.x() + s.z() * s.z()) / 12.0,
                      v * (s.x() * s.x() + s.y() * s.y()) / 12.0);
    }
    case ShapeKind::Sphere: {
      const double r = s.x(), v = 4.0 / 3.0 * kPi * r * r * r;
      return diagonal(v, 0.4 * v * r * r, 0.4 * v * r * r, 0.4 * v * r * r);
    }
    case ShapeKind::Cylinder: {
      const double r = s.x(), length = s.y(), v = kPi * r * r * length;
      const double across = v * (3.0 * r * r + length * length) / 12.0;
      return diagonal(v, across, across, 0.5 * v * r * r);
    }
    case ShapeKind::Capsule: {
      // The cylinder between the caps, plus two hemispheres (together one sphere's volume).
      const double r = s.x(), length = s.y();
      const double cylinder = kPi * r * r * length, hemisphere = 2.0 / 3.0 * kPi * r * r * r;
      const double along = 0.5 * cylinder * r * r + 2.0 * 0.4 * hemisphere * r * r;
      const double across = cylinder * (3.0 * r * r + length * length) / 12.0 +
                            2.0 * hemisphere * (0.4 * r * r + 0.25 * length * length + 0.375 * length * r);
      return diagonal(cylinder + 2.0 * hemisphere, across, across, along);
    }
    case ShapeKind::Plane:
      return MassProperties{};
    case ShapeKind::ConvexMesh:
      return hullProperties(shape.vertices);
    case ShapeKind::Compound:
      return compoundProperties(shape.pieces);
  }
  return MassProperties{};
}

PrincipalFrame principalFrame(const ShapeSpec& shape) {
  const MassProperties p = massProperties(shape);
  PrincipalFrame frame;
  frame.volume = p.volume;
  frame.pose.position = p.centroid.cast<float>();
  if (!(p.volume > 0.0)) return frame;
  // Principal axes as the columns of a rotation (right-handed).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(p.inertia);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  frame.pose.orientation = Eigen::Quaterniond(axes).normalized().cast<float>();
  frame.moments = solver.eigenvalues();
  return frame;
}

}  // namespace dojo::sim
