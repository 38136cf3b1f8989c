#pragma once
// A push: an external force on one drawable (a body or a robot link), the studio's Ctrl+drag
// perturbation, applied by the session through Env::applyPush.

#include <Eigen/Core>

namespace dojo::core {

/// A force on one drawable for the next step.
struct ExternalPush {
  /// The drawable's index in the RenderDescription's bodies (as PoseSnapshot and the camera mask).
  int body = -1;
  /// Where the force acts, world coordinates, m.
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  /// The force, world coordinates, N.
  Eigen::Vector3f force = Eigen::Vector3f::Zero();
};

/// A spring pull on a drawable: the session turns it into an ExternalPush at every step, from the
/// drawable's pose at that step.
struct PushSpring {
  /// The drawable's index (as ExternalPush::body).
  int body = -1;
  /// The grabbed point in the drawable's frame, m.
  Eigen::Vector3f localAnchor = Eigen::Vector3f::Zero();
  /// Where the spring pulls the point to, world coordinates, m.
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  /// Spring stiffness, N/m (> 0).
  double stiffness = 200.0;
  /// Largest force, N (> 0).
  double maxForce = 500.0;
};

/// The spring's force on the anchor now at `anchorWorld`: stiffness × (target − anchor), its length
/// capped at maxForce.
inline Eigen::Vector3f springForce(const PushSpring& spring, const Eigen::Vector3f& anchorWorld) {
  Eigen::Vector3f f = static_cast<float>(spring.stiffness) * (spring.target - anchorWorld);
  const float n = f.norm();
  if (n > static_cast<float>(spring.maxForce)) f *= static_cast<float>(spring.maxForce) / n;
  return f;
}

}  // namespace dojo::core
