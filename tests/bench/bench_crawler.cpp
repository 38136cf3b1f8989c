// Crawler benchmark (issue 14): prints
//   1. physics steps/s of one crawler: a bare Bullet loop of the same robot (btMultiBody, plane,
//      limits, motors retargeted every 5 steps from random actions) beside the crawler scene's env
//      (the same physics plus action mapping, contacts, rewards, observations), and the overhead;
//   2. 25 agents with random actions: agent decisions/s with one shared world (collision-filtered)
//      and with a world per agent, side by side in one run, and their ratio.
// Usage: bench_crawler [--decisions N (per robot, default 3000)] [--agents N (default 25)]
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "app/app_catalog.h"
#include "core/base/rng.h"
#include "core/env/env_factory.h"
#include "core/sim/bullet_convert.h"
#include "core/sim/crawler_robot.h"
#include "scenes/crawler/crawler_env.h"
#include "tests/bench/bench_helpers.h"

namespace dojo {
namespace {

using bench::format;
using bench::nowSeconds;

const core::SceneEntry& scene() { return app::appCatalog().scene("crawler"); }

// The bare loop: the crawler's spec built straight into a btMultiBodyDynamicsWorld over a plane.
double bareBulletStepsPerSecond(const sim::RobotSpec& spec, const sim::WorldSettings& settings, int decisions,
                                int period) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(sim::detail::toBt(settings.gravity));
  world.getSolverInfo().m_numIterations = settings.solverIterations;
  // The floor.
  btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
  btRigidBody floor(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &plane));
  floor.setFriction(0.6f);
  world.addRigidBody(&floor, sim::collision::kStatic, sim::collision::kRobot);
  // The multibody: base sphere and the 12 links with their frame rotations.
  const int n = static_cast<int>(spec.links.size());
  auto baseShape = sim::makeCollisionShape(spec.baseShape);
  btVector3 baseInertia;
  baseShape->calculateLocalInertia(spec.baseMass, baseInertia);
  btMultiBody body(n, spec.baseMass, baseInertia, false, false);
  body.setBaseWorldTransform(sim::detail::toBt(spec.basePose));
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  for (int i = 0; i < n; ++i) {
    const sim::LinkSpec& link = spec.links[static_cast<std::size_t>(i)];
    shapes.push_back(sim::makeCollisionShape(link.shape));
    btVector3 inertia;
    shapes.back()->calculateLocalInertia(link.mass, inertia);
    body.setupRevolute(i, link.mass, inertia, link.parent, sim::detail::toBt(link.frameRotation).inverse(),
                       sim::detail::toBt(link.axis), sim::detail::toBt(link.parentToJoint),
                       sim::detail::toBt(link.jointToCenter), true);
  }
  body.finalizeMultiDof();
  body.setCanSleep(false);
  body.setHasSelfCollision(false);
  body.setLinearDamping(spec.linearDamping);
  body.setAngularDamping(spec.angularDamping);
  world.addMultiBody(&body);
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  colliders.push_back(std::make_unique<btMultiBodyLinkCollider>(&body, -1));
  colliders.back()->setCollisionShape(baseShape.get());
  colliders.back()->setWorldTransform(sim::detail::toBt(spec.basePose));
  world.addCollisionObject(colliders.back().get(), spec.baseCollisionGroup, spec.baseCollisionMask);
  body.setBaseCollider(colliders.back().get());
  for (int i = 0; i < n; ++i) {
    const sim::LinkSpec& link = spec.links[static_cast<std::size_t>(i)];
    colliders.push_back(std::make_unique<btMultiBodyLinkCollider>(&body, i));
    colliders.back()->setCollisionShape(shapes[static_cast<std::size_t>(i)].get());
    colliders.back()->setFriction(0.6f);
    world.addCollisionObject(colliders.back().get(), link.collisionGroup, link.collisionMask);
    body.getLink(i).m_collider = colliders.back().get();
  }
  const auto dt = static_cast<float>(settings.timeStep);
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  for (int i = 0; i < n; ++i) {
    const sim::LinkSpec& link = spec.links[static_cast<std::size_t>(i)];
    limits.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(&body, i, link.lower, link.upper));
    motors.push_back(std::make_unique<btMultiBodyJointMotor>(&body, i, 0, 0.0f, link.maxForce * dt));
    world.addMultiBodyConstraint(limits.back().get());
    world.addMultiBodyConstraint(motors.back().get());
  }
  // Random targets and strengths each decision, like the scene's actions.
  core::Rng rng(1);
  const double start = nowSeconds();
  for (int d = 0; d < decisions; ++d) {
    for (int i = 0; i < n; ++i) {
      const sim::LinkSpec& link = spec.links[static_cast<std::size_t>(i)];
      motors[static_cast<std::size_t>(i)]->setPositionTarget(static_cast<btScalar>(rng.uniform(link.lower, link.upper)),
                                                             static_cast<btScalar>(spec.positionGain));
      motors[static_cast<std::size_t>(i)]->setVelocityTarget(0.0f, 1.0f);
      motors[static_cast<std::size_t>(i)]->setErp(1.0f);
      motors[static_cast<std::size_t>(i)]->setRhsClamp(static_cast<btScalar>(link.maxSpeed));
      motors[static_cast<std::size_t>(i)]->setMaxAppliedImpulse(
          static_cast<btScalar>(rng.uniform() * link.maxForce * dt));
    }
    for (int s = 0; s < period; ++s) world.stepSimulation(dt, 0, dt);
    // Keep it walking the same terrain: back to the start pose when it tips over.
    if (body.getBasePos().z() < 0.6f) {
      body.setBaseWorldTransform(sim::detail::toBt(spec.basePose));
      body.setBaseVel(btVector3(0, 0, 0));
      body.setBaseOmega(btVector3(0, 0, 0));
      for (int i = 0; i < n; ++i) {
        body.setJointPos(i, 0.0f);
        body.setJointVel(i, 0.0f);
      }
    }
  }
  const double seconds = nowSeconds() - start;
  for (auto& c : motors) world.removeMultiBodyConstraint(c.get());
  for (auto& c : limits) world.removeMultiBodyConstraint(c.get());
  for (auto& c : colliders) world.removeCollisionObject(c.get());
  world.removeMultiBody(&body);
  world.removeRigidBody(&floor);
  return static_cast<double>(decisions) * period / seconds;
}

// The scene's single-agent env with random actions: physics steps/s.
double sceneStepsPerSecond(int decisions) {
  auto env = core::makeEnv(scene(), core::ParamSet(scene().paramSpecs()));
  core::Rng rng(1);
  Eigen::VectorXf observation;
  core::StepResult result;
  env->reset(1, observation);
  const double start = nowSeconds();
  for (int d = 0; d < decisions; ++d) {
    env->step(env->actionSpace().sample(rng), result);
    if (result.terminated || result.truncated) env->reset(std::nullopt, observation);
  }
  return static_cast<double>(decisions) * 5 / (nowSeconds() - start);
}

// N agents in one batch env of the given world mode, random actions: agent decisions/s.
double batchDecisionsPerSecond(const char* mode, int agents, int decisionsPerAgent) {
  core::ParamSet params(scene().paramSpecs());
  params.set("world_mode", std::string(mode));
  auto env = core::makeAgentBatchEnv(scene(), params, {}, agents);
  env->reset(1);
  core::Rng rng(1);
  const double start = nowSeconds();
  for (int d = 0; d < decisionsPerAgent; ++d) {
    core::AgentBatch& batch = env->batch(0);
    for (Eigen::Index i = 0; i < batch.actions.cols(); ++i)
      batch.actions.col(i) = env->behaviour(0).actionSpace.sample(rng);
    env->step();
  }
  return static_cast<double>(agents) * decisionsPerAgent / (nowSeconds() - start);
}

}  // namespace
}  // namespace dojo

int main(int argc, char** argv) {
  using namespace dojo;
  int decisions = 3000;
  int agents = 25;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--decisions") == 0) decisions = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--agents") == 0) agents = std::atoi(argv[i + 1]);
  }
  // 1. One robot: bare Bullet beside the scene, alternating twice to even out the machine's load.
  sim::SceneDescription description;
  const scenes::CrawlerSceneConfig config =
      scenes::crawlerConfigFrom(core::ParamSet(scene().paramSpecs()), description);
  scenes::CrawlerArena arena(description, config, 1);
  const sim::RobotSpec spec = arena.robot(0).spec();
  const sim::WorldSettings settings = arena.world().settings();
  double bare = 0.0, ours = 0.0;
  for (int round = 0; round < 2; ++round) {
    bare += bareBulletStepsPerSecond(spec, settings, decisions, config.decisionPeriod);
    ours += sceneStepsPerSecond(decisions);
  }
  bench::Table table({"what", "value"});
  table.row({"bare Bullet loop, one crawler, physics steps / s", format("%.0f", bare / 2)});
  table.row({"crawler scene env, one crawler, physics steps / s", format("%.0f", ours / 2)});
  table.row({"scene overhead over bare Bullet", format("%.1f %%", (bare / ours - 1.0) * 100.0)});
  // 2. Many agents: shared world beside a world per agent.
  const int perAgent = std::max(1, decisions / agents * 4);
  const double shared = batchDecisionsPerSecond("shared", agents, perAgent);
  const double separate = batchDecisionsPerSecond("separate", agents, perAgent);
  table.row({format("%d agents, shared world, agent decisions / s", agents), format("%.0f", shared)});
  table.row({format("%d agents, world per agent, agent decisions / s", agents), format("%.0f", separate)});
  table.row({"shared / separate", format("%.3f", shared / separate)});
  return 0;
}
