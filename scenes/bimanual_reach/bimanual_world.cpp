// BimanualWorld: the scene file turned into a Bullet world for reaching or grasping.
//
// 1. Reach mode keeps contacts out of the world: robot links collide with nothing and the object
//    is made static, so the arm's state alone determines the next step (exact snapshots).
// 2. Grasp mode lets the robot's links touch static scenery and objects (not each other) and
//    keeps the object dynamic.
#include "scenes/bimanual_reach/bimanual_world.h"

#include "core/base/input_error.h"
#include "core/base/resource_dir.h"
#include "core/sim/humanoid_upper_body.h"

namespace dojo::scenes {
namespace {

// The scene as this mode builds it (object static when reaching).
sim::SceneDescription adapted(const sim::SceneDescription& scene, WorldMode mode) {
  if (scene.robots.empty() || scene.robots.front().builder != "humanoid_upper_body")
    throw core::InputError({.file = scene.file, .key = "robots"},
                           "the scene needs a first robot built by 'humanoid_upper_body'");
  for (const char* name : {"table", "object"})
    if (scene.findBody(name) < 0)
      throw core::InputError({.file = scene.file, .key = "bodies"},
                             std::string("the scene needs a body named '") + name + "'");
  sim::SceneDescription out = scene;
  if (mode == WorldMode::Reach) {
    sim::BodySpec& object = out.bodies[static_cast<std::size_t>(out.findBody("object"))];
    object.mass = 0.0f;
    object.collisionGroup = sim::collision::kStatic;
  }
  return out;
}
}  // namespace

sim::SceneDescription loadBimanualScene(const std::string& sceneFile) {
  return sim::loadSceneFile(sceneFile.empty() ? core::resourceDir() / "scenes/bimanual_reach.yaml"
                                              : core::resolveDataPath(sceneFile));
}

BimanualWorld::BimanualWorld(const sim::SceneDescription& scene, WorldMode mode) : m_world(scene.world), m_mode(mode) {
  // Bodies and the humanoid, with the contact filters of the mode.
  const sim::SceneDescription built = adapted(scene, mode);
  sim::buildWorld(built, m_world, [&](sim::RobotSpec& spec) {
    if (mode != WorldMode::Grasp) return;
    for (sim::LinkSpec& link : spec.links) link.collisionMask = sim::collision::kStatic | sim::collision::kObject;
  });
  m_table = m_world.findBody("table");
  m_object = m_world.findBody("object");
  for (int j = 0; j < 4; ++j) {
    const sim::LinkSpec& link = robot().spec().links[static_cast<std::size_t>(sim::humanoidLink(0, j))];
    m_lower[static_cast<std::size_t>(j)] = link.lower;
    m_upper[static_cast<std::size_t>(j)] = link.upper;
  }
}

ArmAngles BimanualWorld::angles(Hand hand) const {
  ArmAngles out{};
  for (int j = 0; j < 4; ++j)
    out[static_cast<std::size_t>(j)] = robot().jointAngle(sim::humanoidLink(static_cast<int>(hand), j));
  return out;
}

ArmAngles BimanualWorld::targets(Hand hand) const {
  ArmAngles out{};
  for (int j = 0; j < 4; ++j)
    out[static_cast<std::size_t>(j)] = robot().motorTarget(sim::humanoidLink(static_cast<int>(hand), j));
  return out;
}

void BimanualWorld::setTargets(Hand hand, const ArmAngles& targets) {
  for (int j = 0; j < 4; ++j)
    robot().setMotorTarget(sim::humanoidLink(static_cast<int>(hand), j), targets[static_cast<std::size_t>(j)]);
}

void BimanualWorld::resetArm(Hand hand, const ArmAngles& angles) {
  for (int j = 0; j < 4; ++j)
    robot().resetJoint(sim::humanoidLink(static_cast<int>(hand), j), angles[static_cast<std::size_t>(j)]);
}

Eigen::Vector3f BimanualWorld::palmPosition(Hand hand) const {
  return robot().linkPose(sim::humanoidLink(static_cast<int>(hand), 4)).position;
}

void BimanualWorld::setArmTorque(Hand hand, double torque) {
  for (int j = 0; j < 4; ++j) robot().setMaxForce(sim::humanoidLink(static_cast<int>(hand), j), torque);
}

}  // namespace dojo::scenes
