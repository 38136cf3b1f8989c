#include "widgets/editor/scene_simulation.h"

#include "widgets/editor/scene_render.h"

namespace dojo::widgets {

SceneSimulation::SceneSimulation(const sim::SceneDescription& scene)
    : m_world(std::make_unique<sim::World>(scene.world)) {
  sim::buildWorld(scene, *m_world);
  for (const sim::SceneMarker& marker : scene.markers)
    for (const PlacedVisual& placed : markerVisuals(marker)) m_markerPoses.push_back(placed.pose);
}

SceneSimulation::~SceneSimulation() = default;

void SceneSimulation::step(int steps) {
  for (int i = 0; i < steps; ++i) m_world->step();
}

double SceneSimulation::time() const { return m_world->time(); }

double SceneSimulation::timeStep() const { return m_world->settings().timeStep; }

void SceneSimulation::poses(core::PoseSnapshot& out) const {
  // World poses (bodies, then robot links), then the fixed markers.
  m_world->poses(m_worldPoses);
  out.poses.resize(m_worldPoses.size() + m_markerPoses.size());
  std::copy(m_worldPoses.begin(), m_worldPoses.end(), out.poses.begin());
  std::copy(m_markerPoses.begin(), m_markerPoses.end(), out.poses.begin() + static_cast<long>(m_worldPoses.size()));
}

std::vector<core::Pose> SceneSimulation::bodyPoses() const {
  std::vector<core::Pose> out;
  for (int b = 0; b < m_world->numBodies(); ++b) out.push_back(m_world->bodyPose(b));
  return out;
}

float SceneSimulation::maxBodySpeed() const {
  float speed = 0.0f;
  for (int b = 0; b < m_world->numBodies(); ++b) speed = std::max(speed, m_world->bodyLinearVelocity(b).norm());
  return speed;
}

}  // namespace dojo::widgets
