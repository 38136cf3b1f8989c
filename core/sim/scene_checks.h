#pragma once
// Checks a scene description for the problems an editor shows in place: bodies that overlap at
// the start, bodies outside the workspace and extreme mass ratios between touching bodies.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/sim/scene_file.h"

namespace dojo::sim {

/// One problem the editor shows in place.
struct SceneWarning {
  enum class Kind { Overlap, OutsideWorkspace, MassRatio };
  Kind kind;
  /// Names of the bodies/robots involved (robot names, not link names).
  std::vector<std::string> names;
  /// One sentence for the user, e.g. "box and table overlap by 12 mm at the start".
  std::string message;
};

/// Limits for checkScene.
struct SceneCheckOptions {
  /// Bodies whose centre lies outside this box are flagged, m. A marker named "workspace" (kind area) in the scene
  /// overrides it.
  Eigen::Vector3f workspaceMin = Eigen::Vector3f(-5, -5, -1);
  /// Upper corner of the workspace box, m.
  Eigen::Vector3f workspaceMax = Eigen::Vector3f(5, 5, 5);
  /// Penetration depth above which two bodies count as overlapping, m.
  float overlapTolerance = 0.001f;
  /// Mass ratio above which two touching dynamic bodies are flagged.
  float maxMassRatio = 100.0f;
};

/// Overlapping bodies at the start pose, bodies outside the workspace, and mass ratios above the limit between bodies
/// in contact (touching within a small margin), in a stable order. Throws what buildWorld throws for a scene it cannot
/// build (InputError for robot parameters, std::invalid_argument for a body World refuses, such as a convex mesh
/// without volume).
std::vector<SceneWarning> checkScene(const SceneDescription& scene, const SceneCheckOptions& options = {});

}  // namespace dojo::sim
