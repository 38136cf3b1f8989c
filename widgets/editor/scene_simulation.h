#pragma once
// SceneSimulation: the editor's "Simulate" — physics without learning, so objects settle.

#include <memory>
#include <vector>

#include "core/base/render_description.h"
#include "core/sim/scene_file.h"
#include "core/sim/world.h"

namespace dojo::widgets {

/// A world built from a scene description, stepped on request; its poses come in the draw order of
/// renderScene (bodies, robot links, then the markers, which stay put).
class SceneSimulation {
 public:
  /// Builds the world; throws InputError or std::invalid_argument when the scene cannot be built.
  explicit SceneSimulation(const sim::SceneDescription& scene);
  ~SceneSimulation();

  /// Advances `steps` fixed physics steps.
  void step(int steps);
  /// Simulated time, s.
  double time() const;
  /// The physics time step, s.
  double timeStep() const;
  /// Every drawn pose, in renderScene order.
  void poses(core::PoseSnapshot& out) const;
  /// The current pose of each body, in SceneDescription::bodies order.
  std::vector<core::Pose> bodyPoses() const;
  /// The largest linear speed of any dynamic body, m/s (near 0 once everything has settled).
  float maxBodySpeed() const;

 private:
  std::unique_ptr<sim::World> m_world;
  std::vector<core::Pose> m_markerPoses;
  mutable std::vector<core::Pose> m_worldPoses;
};

}  // namespace dojo::widgets
