#pragma once
// Procedural grasping objects (gripper-spec §1.4 proposal): object k of 1000 is a compound of one
// to four convex hulls of jittered ellipsoid points, a pure function of k, split by id into
// train (0–699), validation (700–849) and test (850–999).

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "core/base/input_error.h"
#include "core/sim/shapes.h"

namespace dojo::sim {

/// The three fixed id ranges of the procedural objects.
enum class ObjectSplit { Train, Validation, Test };

/// Ids of a split, both ends included.
struct ObjectIdRange {
  int first = 0;
  int last = 0;
};

/// Number of procedural objects (ids 0 … kRandomObjectCount − 1).
inline constexpr int kRandomObjectCount = 1000;

/// The id range of a split: train 0–699, validation 700–849, test 850–999.
ObjectIdRange objectSplitRange(ObjectSplit split);
/// "train", "validation" or "test".
const char* objectSplitName(ObjectSplit split);
/// Throws InputError at `where` when `id` is outside 0–999 or outside `split`'s range.
void requireObjectInSplit(int id, ObjectSplit split, const core::InputLocation& where);

/// One generated object, in its body frame (origin at the volume-weighted centroid).
struct RandomObject {
  /// Its id, 0–999.
  int id = 0;
  /// A compound of 1 to 4 convex-mesh pieces (each piece's vertices in the body frame, identity poses).
  ShapeSpec shape;
  /// Mass, kg, in [0.02, 0.25].
  float mass = 0.0f;
  /// Density drawn for it, kg/m³, in [300, 1000] (mass = clamp(density · volume)).
  float density = 0.0f;
  /// Sum of the pieces' volumes, m³ (overlaps count twice).
  double volume = 0.0;
  /// Bounding-box extents, m; the largest equals the drawn scale L ∈ [35, 85] mm.
  Eigen::Vector3f extents = Eigen::Vector3f::Zero();
  /// The narrowest horizontal width over 18 yaws (0°, 10°, …, 170°), m; at most 0.08.
  float narrowestWidth = 0.0f;
  /// RGBA drawing colour.
  Eigen::Vector4f color = Eigen::Vector4f::Ones();
  /// Draws it took until the width check passed (1 when the first one did).
  int draws = 1;
};

/// The base of the per-id seeds: object k uses SplitMix64(kRandomObjectBase ⊕ k).
inline constexpr std::uint64_t kRandomObjectBase = 0x6772617370303031ull;  // "grasp001"

/// Generates object `id` (0–999; std::out_of_range otherwise). Deterministic: the same id gives the
/// same geometry, mass and colour on every call and platform.
RandomObject generateRandomObject(int id);

/// The narrowest extent of `points` (3 × N) along the horizontal directions at yaw 0°, 10°, …, 170°, m.
float narrowestHorizontalWidth(const Eigen::Matrix3Xf& points);

}  // namespace dojo::sim
