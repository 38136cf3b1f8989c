// Compound shapes.
//
// 1. Collision: one btCompoundShape whose children are the pieces' own collision shapes (boxes,
//    spheres, cylinders, capsules, margin-shrunk hulls), owned by the compound. The rigid body
//    moves in the principal frame (centroid, principal axes), so each child sits at
//    principal⁻¹ · piece pose, and the body frame the file speaks of is principal⁻¹ away from it.
// 2. Drawing: the pieces' triangles merged into one mesh in the body frame. Round primitives
//    become the hulls of latitude/longitude rings (16 around, 8 from pole to pole), which is what
//    the viewport needs and keeps one mesh path for every piece.
#include "core/sim/compound_shape.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "core/sim/bullet_convert.h"
#include "core/sim/mass_properties.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

constexpr int kSegments = 16;
constexpr int kRings = 8;
// A hemisphere has kCapRings − 1 rings between its equator and its pole.
constexpr int kCapRings = kRings / 2;

// A compound shape that owns its children.
class OwningCompoundShape final : public btCompoundShape {
 public:
  void addOwnedChild(const btTransform& transform, std::unique_ptr<btCollisionShape> child) {
    addChildShape(transform, child.get());
    m_children.push_back(std::move(child));
  }

 private:
  std::vector<std::unique_ptr<btCollisionShape>> m_children;
};

// Points on a ring of radius r at height z, about the z axis.
void addRing(std::vector<Eigen::Vector3f>& points, float r, float z) {
  for (int k = 0; k < kSegments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSegments;
    points.emplace_back(r * static_cast<float>(std::cos(a)), r * static_cast<float>(std::sin(a)), z);
  }
}

// A hemisphere of radius r around (0, 0, zCentre), towards `side` (±1), without its equator.
void addCap(std::vector<Eigen::Vector3f>& points, float r, float zCentre, float side) {
  for (int ring = 1; ring < kCapRings; ++ring) {
    const double polar = std::numbers::pi / 2.0 * (1.0 - static_cast<double>(ring) / kCapRings);
    addRing(points, r * static_cast<float>(std::sin(polar)), zCentre + side * r * static_cast<float>(std::cos(polar)));
  }
  points.emplace_back(0.0f, 0.0f, zCentre + side * r);
}

// Points whose hull is the piece's surface (exact for boxes and hulls).
Eigen::Matrix3Xf surfacePoints(const ShapeSpec& piece) {
  if (piece.kind == ShapeKind::ConvexMesh) return piece.vertices;
  const Eigen::Vector3f s = piece.size;
  std::vector<Eigen::Vector3f> points;
  switch (piece.kind) {
    case ShapeKind::Box:
      for (int corner = 0; corner < 8; ++corner)
        points.emplace_back((corner & 1 ? 0.5f : -0.5f) * s.x(), (corner & 2 ? 0.5f : -0.5f) * s.y(),
                            (corner & 4 ? 0.5f : -0.5f) * s.z());
      break;
    case ShapeKind::Sphere:
      addRing(points, s.x(), 0.0f);
      addCap(points, s.x(), 0.0f, 1.0f);
      addCap(points, s.x(), 0.0f, -1.0f);
      break;
    case ShapeKind::Cylinder:
      addRing(points, s.x(), 0.5f * s.y());
      addRing(points, s.x(), -0.5f * s.y());
      break;
    case ShapeKind::Capsule:
      addRing(points, s.x(), 0.5f * s.y());
      addRing(points, s.x(), -0.5f * s.y());
      addCap(points, s.x(), 0.5f * s.y(), 1.0f);
      addCap(points, s.x(), -0.5f * s.y(), -1.0f);
      break;
    default:
      break;
  }
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

}  // namespace

std::string compoundPieceProblem(const ShapeSpec& piece) {
  switch (piece.kind) {
    case ShapeKind::Plane:
      return "a plane cannot be a compound piece";
    case ShapeKind::Compound:
      return "a compound cannot be a piece of another compound";
    case ShapeKind::ConvexMesh:
      return pointsSpanVolume(piece.vertices) ? ""
                                              : "a convex_mesh piece needs at least 4 points that are not all in one "
                                                "plane (it has no volume)";
    default:
      break;
  }
  const Eigen::Vector3f s = piece.size;
  if (!s.allFinite()) return "sizes must be finite";
  const bool positive = piece.kind == ShapeKind::Box        ? (s.array() > 0.0f).all()
                        : piece.kind == ShapeKind::Cylinder ? s.x() > 0.0f && s.y() > 0.0f
                                                            : s.x() > 0.0f && s.y() >= 0.0f;
  return positive ? "" : "a piece needs volume: its sizes must be positive";
}

namespace {

// The pieces' shapes, each at `toFrame` · piece pose.
std::unique_ptr<btCollisionShape> compoundIn(const ShapeSpec& shape, const btTransform& toFrame) {
  if (shape.pieces.empty() || shape.pieces.size() > kMaxCompoundPieces)
    throw std::invalid_argument("a compound needs 1 to " + std::to_string(kMaxCompoundPieces) + " pieces");
  for (const CompoundPiece& piece : shape.pieces)
    if (const std::string problem = compoundPieceProblem(piece.shape); !problem.empty())
      throw std::invalid_argument(problem);
  auto compound = std::make_unique<OwningCompoundShape>();
  for (const CompoundPiece& piece : shape.pieces)
    compound->addOwnedChild(toFrame * detail::toBt(piece.pose), makeCollisionShape(piece.shape));
  compound->recalculateLocalAabb();
  return compound;
}

}  // namespace

std::unique_ptr<btCollisionShape> makeCompoundShapeInBodyFrame(const ShapeSpec& shape) {
  btTransform identity;
  identity.setIdentity();
  return compoundIn(shape, identity);
}

std::unique_ptr<btCollisionShape> makeCompoundShape(const ShapeSpec& shape) {
  if (shape.pieces.empty())
    throw std::invalid_argument("a compound needs 1 to " + std::to_string(kMaxCompoundPieces) + " pieces");
  // Children relative to the principal frame the body moves in.
  return compoundIn(shape, detail::toBt(principalFrame(shape).pose).inverse());
}

HullMesh compoundMesh(const ShapeSpec& shape) {
  // Each piece's hull, moved into the body frame, appended with shifted indices.
  HullMesh out;
  std::vector<HullMesh> meshes;
  Eigen::Index vertices = 0, triangles = 0;
  for (const CompoundPiece& piece : shape.pieces) {
    HullMesh mesh = convexHullMesh(surfacePoints(piece.shape));
    const Eigen::Matrix3f r = piece.pose.orientation.normalized().toRotationMatrix();
    mesh.vertices = (r * mesh.vertices).colwise() + piece.pose.position;
    vertices += mesh.vertices.cols();
    triangles += mesh.triangles.cols();
    meshes.push_back(std::move(mesh));
  }
  out.vertices.resize(3, vertices);
  out.triangles.resize(3, triangles);
  Eigen::Index v = 0, t = 0;
  for (const HullMesh& mesh : meshes) {
    out.vertices.middleCols(v, mesh.vertices.cols()) = mesh.vertices;
    out.triangles.middleCols(t, mesh.triangles.cols()) = mesh.triangles.array() + static_cast<int>(v);
    v += mesh.vertices.cols();
    t += mesh.triangles.cols();
  }
  return out;
}

}  // namespace dojo::sim
