// The procedural object generator of gripper-spec §1.4 (our proposal in the spirit of Tobin et al.).
//
// 1. Object k draws from one stream seeded by SplitMix64(base ⊕ k), so it depends on k alone.
// 2. A draw: 1–4 parts, each the hull of 8–24 points on an ellipsoid (semi-axes 8–30 mm, radial
//    jitter ×[0.8, 1]), randomly turned; part j > 0 is centred 3 mm inside a vertex of an earlier
//    part, so neighbours overlap.
// 3. The union is recentred on the volume-weighted centroid and scaled so that its largest
//    bounding-box extent is L ∈ [35, 85] mm; a draw whose narrowest horizontal width over 18 yaws
//    exceeds 80 mm (the opening is 100 mm) is redrawn from the same stream.
// 4. Mass ρ·V with ρ ∈ [300, 1000] kg/m³, clamped to [0.02, 0.25] kg; a random colour.
#include "core/sim/random_object.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "core/base/rng.h"
#include "core/sim/convex_hull.h"
#include "core/sim/mass_properties.h"

namespace dojo::sim {
namespace {

constexpr int kMaxDraws = 200;
constexpr float kOverlap = 0.003f;
constexpr float kMaxWidth = 0.08f;
constexpr float kMinMass = 0.02f;
constexpr float kMaxMass = 0.25f;

// One SplitMix64 output for a seed (the constants are the published ones).
std::uint64_t splitMix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A uniformly random unit vector.
Eigen::Vector3f randomDirection(core::Rng& rng) {
  for (;;) {
    const Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
    if (v.norm() > 1e-9) return (v / v.norm()).cast<float>();
  }
}

// A uniformly random rotation (a normalised 4-D Gaussian).
Eigen::Quaternionf randomRotation(core::Rng& rng) {
  for (;;) {
    const Eigen::Vector4d q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    if (q.norm() > 1e-9) {
      const Eigen::Vector4d u = q / q.norm();
      return Eigen::Quaternionf(static_cast<float>(u[0]), static_cast<float>(u[1]), static_cast<float>(u[2]),
                                static_cast<float>(u[3]));
    }
  }
}

// The points of one part in its own frame: jittered points on an ellipsoid.
Eigen::Matrix3Xf ellipsoidPoints(core::Rng& rng) {
  const int count = 8 + static_cast<int>(rng.integer(17));
  const Eigen::Vector3f axes(static_cast<float>(rng.uniform(0.008, 0.030)),
                             static_cast<float>(rng.uniform(0.008, 0.030)),
                             static_cast<float>(rng.uniform(0.008, 0.030)));
  Eigen::Matrix3Xf points(3, count);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3f direction = randomDirection(rng);
    points.col(i) = axes.cwiseProduct(direction) * static_cast<float>(rng.uniform(0.8, 1.0));
  }
  return points;
}

// One draw of the parts (not yet recentred or scaled); empty when a part came out flat.
std::vector<Eigen::Matrix3Xf> drawParts(core::Rng& rng) {
  const int parts = 1 + static_cast<int>(rng.integer(4));
  std::vector<Eigen::Matrix3Xf> out;
  for (int j = 0; j < parts; ++j) {
    const Eigen::Matrix3Xf local = ellipsoidPoints(rng);
    const Eigen::Quaternionf rotation = randomRotation(rng);
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    if (j > 0) {
      // A vertex of an earlier part, moved 3 mm towards that part's middle.
      const Eigen::Matrix3Xf& host = out[rng.integer(static_cast<std::uint64_t>(j))];
      const Eigen::Vector3f vertex =
          host.col(static_cast<Eigen::Index>(rng.integer(static_cast<std::uint64_t>(host.cols()))));
      const Eigen::Vector3f middle = host.rowwise().mean();
      const Eigen::Vector3f inward = middle - vertex;
      centre = vertex + (inward.norm() > kOverlap ? inward.normalized() * kOverlap : inward);
    }
    Eigen::Matrix3Xf placed = (rotation.toRotationMatrix() * local).colwise() + centre;
    if (!pointsSpanVolume(placed)) return {};
    out.push_back(std::move(placed));
  }
  return out;
}

ShapeSpec hullShape(const Eigen::Matrix3Xf& points) {
  ShapeSpec shape;
  shape.kind = ShapeKind::ConvexMesh;
  shape.vertices = points;
  shape.size = points.rowwise().maxCoeff() - points.rowwise().minCoeff();
  return shape;
}

}  // namespace

ObjectIdRange objectSplitRange(ObjectSplit split) {
  switch (split) {
    case ObjectSplit::Train:
      return {0, 699};
    case ObjectSplit::Validation:
      return {700, 849};
    case ObjectSplit::Test:
      return {850, 999};
  }
  return {0, kRandomObjectCount - 1};
}

const char* objectSplitName(ObjectSplit split) {
  switch (split) {
    case ObjectSplit::Train:
      return "train";
    case ObjectSplit::Validation:
      return "validation";
    case ObjectSplit::Test:
      return "test";
  }
  return "train";
}

void requireObjectInSplit(int id, ObjectSplit split, const core::InputLocation& where) {
  if (id < 0 || id >= kRandomObjectCount)
    throw core::InputError(where, "object id " + std::to_string(id) + " is outside 0–999");
  const ObjectIdRange range = objectSplitRange(split);
  if (id < range.first || id > range.last)
    throw core::InputError(where, "object id " + std::to_string(id) + " is not in the " + objectSplitName(split) +
                                      " split (" + std::to_string(range.first) + "–" + std::to_string(range.last) +
                                      ")");
}

float narrowestHorizontalWidth(const Eigen::Matrix3Xf& points) {
  float narrowest = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 18; ++k) {
    const double yaw = k * std::numbers::pi / 18.0;
    const Eigen::RowVector3f direction(static_cast<float>(std::cos(yaw)), static_cast<float>(std::sin(yaw)), 0.0f);
    const Eigen::RowVectorXf along = direction * points;
    narrowest = std::min(narrowest, along.maxCoeff() - along.minCoeff());
  }
  return narrowest;
}

RandomObject generateRandomObject(int id) {
  if (id < 0 || id >= kRandomObjectCount) throw std::out_of_range("random object id " + std::to_string(id));
  core::Rng rng(splitMix64(kRandomObjectBase ^ static_cast<std::uint64_t>(id)));
  for (int draw = 1; draw <= kMaxDraws; ++draw) {
    std::vector<Eigen::Matrix3Xf> parts = drawParts(rng);
    const float scale = static_cast<float>(rng.uniform(0.035, 0.085));
    if (parts.empty()) continue;

    // Recentre on the volume-weighted centroid of the parts.
    double volume = 0.0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (const Eigen::Matrix3Xf& part : parts) {
      const MassProperties properties = massProperties(hullShape(part));
      volume += properties.volume;
      weighted += properties.volume * properties.centroid;
    }
    if (!(volume > 0.0)) continue;
    const Eigen::Vector3f centroid = (weighted / volume).cast<float>();

    // Scale the largest extent to L, then check the width the gripper must span.
    Eigen::Index total = 0;
    for (const auto& part : parts) total += part.cols();
    Eigen::Matrix3Xf all(3, total);
    Eigen::Index at = 0;
    for (const auto& part : parts) {
      all.middleCols(at, part.cols()) = part.colwise() - centroid;
      at += part.cols();
    }
    const float largest = (all.rowwise().maxCoeff() - all.rowwise().minCoeff()).maxCoeff();
    const float factor = scale / largest;
    all *= factor;
    const float width = narrowestHorizontalWidth(all);
    if (width > kMaxWidth) continue;

    // The compound, its mass and colour.
    RandomObject object;
    object.id = id;
    object.draws = draw;
    object.shape.kind = ShapeKind::Compound;
    at = 0;
    for (const auto& part : parts) {
      CompoundPiece piece;
      piece.shape = hullShape(all.middleCols(at, part.cols()));
      object.shape.pieces.push_back(std::move(piece));
      at += part.cols();
    }
    object.extents = all.rowwise().maxCoeff() - all.rowwise().minCoeff();
    object.shape.size = object.extents;
    object.volume = volume * static_cast<double>(factor) * factor * factor;
    object.density = static_cast<float>(rng.uniform(300.0, 1000.0));
    object.mass = std::clamp(static_cast<float>(object.density * object.volume), kMinMass, kMaxMass);
    object.narrowestWidth = width;
    object.color =
        Eigen::Vector4f(static_cast<float>(rng.uniform(0.25, 0.95)), static_cast<float>(rng.uniform(0.25, 0.95)),
                        static_cast<float>(rng.uniform(0.25, 0.95)), 1.0f);
    return object;
  }
  throw std::logic_error("random object " + std::to_string(id) + ": no draw passed the width check");
}

}  // namespace dojo::sim
