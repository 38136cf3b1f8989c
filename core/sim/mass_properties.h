#pragma once
// Mass properties of solid shapes of uniform density: volume, centroid, inertia and the principal
// frame a compound body is simulated in.

#include <Eigen/Core>

#include "core/sim/shapes.h"

namespace dojo::sim {

/// Volume, centroid and inertia of a solid shape of density 1 kg/m³ (multiply the inertia by the
/// density for kg·m²).
struct MassProperties {
  /// Volume, m³ (0 for a plane or a flat point set).
  double volume = 0.0;
  /// Centroid in the shape's frame, m.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  /// Inertia tensor about the centroid in the shape's axes, per unit density, m⁵.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// Exact mass properties of a box, sphere, cylinder, capsule, convex mesh (its hull) or compound
/// (the sum of its pieces; pieces are assumed not to overlap, overlapping volume counts twice).
/// A plane has none (volume 0).
MassProperties massProperties(const ShapeSpec& shape);

/// Where a compound body's centre of mass and principal axes are.
struct PrincipalFrame {
  /// The principal frame in the body frame: origin at the centroid, axes along the principal axes.
  core::Pose pose;
  /// Principal moments of inertia per unit density, m⁵ (multiply by mass / volume for kg·m²).
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
  /// Volume, m³.
  double volume = 0.0;
};

/// The principal frame of a shape (deterministic: the same shape always gives the same frame).
PrincipalFrame principalFrame(const ShapeSpec& shape);

}  // namespace dojo::sim
