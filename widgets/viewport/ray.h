#pragma once
// A half-line in world space, used for picking.

#include <Eigen/Geometry>

namespace dojo::widgets {

/// A ray `origin + t * direction` for t ≥ 0; direction is unit length when made by OrbitCamera.
struct Ray {
  /// Start point in metres.
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  /// Direction (unit length for cameras; pickers accept any non-zero length).
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();
};

}  // namespace dojo::widgets
