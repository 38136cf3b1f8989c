// GraspWorld and the reset's settling world (gripper-spec §1.1, §1.3).
//
// 1. The scene file holds only static scenery, the gripper and its camera; objects are added per
//    episode between the static bodies and the robot, so the drawables are ordered static bodies,
//    objects, gripper links.
// 2. Objects settle in a world without the gripper (the seed adds it afterwards, and the gripper's
//    multibody at 150 solver iterations would cost more than the whole settle). Settling is 90 % of
//    a reset, so each phase may end once every object is at rest (settle_rest_speed).
#include "scenes/gripper_grasp/grasp_world.h"

#include "core/base/input_error.h"
#include "core/base/resource_dir.h"

namespace dojo::scenes {

GraspScene loadGraspScene(const std::string& scene, int solverIterations) {
  // Built-in names, else a path.
  GraspScene out;
  if (scene == "floor" || scene == "tray")
    out.description = sim::loadSceneFile(core::resourceDir() / ("scenes/gripper_" + scene + ".yaml"));
  else
    out.description = sim::loadSceneFile(core::resolveDataPath(scene));
  sim::SceneDescription& d = out.description;
  d.world.solverIterations = solverIterations;

  // What the scene needs.
  for (std::size_t i = 0; i < d.bodies.size(); ++i)
    if (d.bodies[i].mass > 0.0f)
      throw core::InputError({.file = d.file, .line = d.bodyLines[i], .key = "bodies[" + std::to_string(i) + "].mass"},
                             "the grasping scene adds its own objects; scene bodies must be static");
  if (d.robots.size() != 1 || d.robots.front().builder != "wsg50_gripper")
    throw core::InputError({.file = d.file, .key = "robots"},
                           "the scene needs exactly one robot built by 'wsg50_gripper'");
  if (d.cameras.empty())
    throw core::InputError({.file = d.file, .key = "cameras"}, "the scene needs a camera (the eye-in-hand camera)");
  out.gripper = core::configFrom<sim::Wsg50GripperConfig>(d.robots.front().params);
  if (const sim::SceneMarker* spawn = d.findMarker("spawn")) out.spawn = spawn->position;
  return out;
}

namespace {

// Runs up to `maxSteps` physics steps, stopping once every body in `bodies` has moved slower than
// `restSpeed` for kSettleRestSteps steps in a row (never with restSpeed 0).
void stepUntilRest(sim::World& world, const std::vector<int>& bodies, int maxSteps, double restSpeed) {
  int slowSteps = 0;
  for (int s = 0; s < maxSteps; ++s) {
    world.step();
    if (restSpeed <= 0.0) continue;
    bool slow = true;
    for (int body : bodies) slow = slow && world.bodyLinearVelocity(body).norm() < restSpeed;
    slowSteps = slow ? slowSteps + 1 : 0;
    if (slowSteps >= kSettleRestSteps) return;
  }
}

}  // namespace

std::vector<sim::Pose> settleObjects(const GraspScene& scene, const std::vector<sim::BodySpec>& objects,
                                     const SettleSteps& steps) {
  // Static scenery, then one object at a time, then all together.
  sim::World world(scene.description.world);
  for (const sim::BodySpec& body : scene.description.bodies) world.addBody(body);
  std::vector<int> indices;
  for (const sim::BodySpec& object : objects) {
    indices.push_back(world.addBody(object));
    stepUntilRest(world, indices, steps.drop, steps.restSpeed);
  }
  stepUntilRest(world, indices, steps.settle, steps.restSpeed);
  std::vector<sim::Pose> poses;
  poses.reserve(indices.size());
  for (int index : indices) poses.push_back(world.bodyPose(index));
  return poses;
}

GraspWorld::GraspWorld(const GraspScene& scene, const std::vector<sim::BodySpec>& objects)
    : m_world(std::make_unique<sim::World>(scene.description.world)),
      m_staticBodies(static_cast<int>(scene.description.bodies.size())),
      m_objects(static_cast<int>(objects.size())) {
  // The scene with the objects appended to its bodies, so buildWorld keeps the drawable order.
  sim::SceneDescription withObjects = scene.description;
  for (const sim::BodySpec& object : objects) {
    withObjects.bodies.push_back(object);
    withObjects.bodyLines.push_back(0);
  }
  sim::buildWorld(withObjects, *m_world);
  m_gripper = std::make_unique<sim::Wsg50Gripper>(m_world->robot(0), scene.gripper);
  m_cameras = sim::makeSceneCameras(withObjects, *m_world);
}

void GraspWorld::simulate(int steps) {
  for (int s = 0; s < steps; ++s) m_world->step();
}

bool GraspWorld::seesObject(const std::vector<std::int32_t>& mask) const {
  for (std::int32_t id : mask)
    if (id >= m_staticBodies && id < m_staticBodies + m_objects) return true;
  return false;
}

}  // namespace dojo::scenes
