#pragma once
// The grasping scene's physical world: the scene file's static bodies, the episode's objects, the
// WSG-50 gripper and its eye-in-hand camera; and the objects-only world the objects settle in.

#include <memory>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/sim/camera_sensor.h"
#include "core/sim/scene_file.h"
#include "core/sim/world.h"
#include "core/sim/wsg50_gripper.h"

namespace dojo::scenes {

/// A loaded grasping scene file: static bodies, one `wsg50_gripper` robot, at least one camera.
struct GraspScene {
  sim::SceneDescription description;
  sim::Wsg50GripperConfig gripper;
  /// Where objects are dropped (the `spawn` marker, default (0, 0, 0.1)); x and y are offsets.
  Eigen::Vector3f spawn = Eigen::Vector3f(0.0f, 0.0f, 0.1f);
};

/// Loads `floor`, `tray` (resources/scenes/gripper_{floor,tray}.yaml) or a scene-file path and
/// checks what the scene needs: no dynamic bodies, exactly one robot built by wsg50_gripper, a
/// camera. `solverIterations` replaces the file's. Errors name the file and the key.
GraspScene loadGraspScene(const std::string& scene, int solverIterations);

/// How long objects fall and settle at reset.
struct SettleSteps {
  /// Physics steps each object falls alone before the next is dropped.
  int drop = 96;
  /// Physics steps all settle together at the end.
  int settle = 240;
  /// A phase ends early once every object has moved slower than this (m/s) for kSettleRestSteps
  /// steps in a row; 0 runs every step.
  double restSpeed = 0.0;
};

/// Consecutive slow steps that count as rest.
inline constexpr int kSettleRestSteps = 12;

/// Drops each object alone at its pose, then lets them all settle, as `steps` says, in a world of
/// the scene's static bodies only; returns the resting poses.
std::vector<sim::Pose> settleObjects(const GraspScene& scene, const std::vector<sim::BodySpec>& objects,
                                     const SettleSteps& steps);

/// The episode's world: static bodies, then the objects (at their specs' poses), then the gripper,
/// with the scene's first camera on it.
class GraspWorld {
 public:
  GraspWorld(const GraspScene& scene, const std::vector<sim::BodySpec>& objects);

  sim::World& world() { return *m_world; }
  const sim::World& world() const { return *m_world; }
  sim::Wsg50Gripper& gripper() { return *m_gripper; }
  const sim::Wsg50Gripper& gripper() const { return *m_gripper; }
  sim::CameraSensor& camera() { return m_cameras.front(); }
  const sim::CameraSensor& camera() const { return m_cameras.front(); }

  /// Number of static scene bodies (the objects' body indices follow them).
  int staticBodies() const { return m_staticBodies; }
  /// Number of objects.
  int objects() const { return m_objects; }
  /// Advances `steps` physics steps.
  void simulate(int steps);
  /// True when some pixel of `mask` shows an object.
  bool seesObject(const std::vector<std::int32_t>& mask) const;

 private:
  std::unique_ptr<sim::World> m_world;
  std::unique_ptr<sim::Wsg50Gripper> m_gripper;
  std::vector<sim::CameraSensor> m_cameras;
  int m_staticBodies = 0;
  int m_objects = 0;
};

}  // namespace dojo::scenes
