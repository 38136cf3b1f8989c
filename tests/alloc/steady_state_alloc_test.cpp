// Hot paths allocate nothing per step: env stepping, acting, observing and (after warm-up) updates.
// Global operator new is replaced in this test binary to count heap allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/env/env_factory.h"
#include "core/rl/common/algorithm.h"
#include "core/sim/camera_sensor.h"
#include "core/sim/world.h"
#include "tests/support/test_catalog.h"

// The replacements pair malloc with free on purpose; GCC cannot see that and warns.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace dojo {
namespace {

// Builds a scene's batch env with its default parameters.
std::unique_ptr<core::AgentBatchEnv> makeScene(const std::string& id, int numEnvs) {
  const auto& entry = core::testing::catalog().scenes.find(id, {}, "scene");
  return core::makeAgentBatchEnv(entry, core::ParamSet(entry.paramSpecs()), Eigen::VectorXd(), numEnvs);
}

// Allocation counts of a stretch of the session's loop (act → step → observe → maybe update).
struct LoopAllocations {
  long long perStepPath = 0;  // act, env step, observe
  long long inUpdates = 0;    // update() calls
  long long updates = 0;
};

LoopAllocations runLoop(core::AgentBatchEnv& env, rl::Algorithm& algo, long long steps,
                        rl::TrainingProgress& progress) {
  LoopAllocations counts;
  auto& batch = env.batch(0);
  for (long long i = 0; i < steps; ++i) {
    const long long before = g_allocations.load();
    algo.act(batch.observations, batch.actions);
    env.step();
    progress.steps += env.behaviour(0).numAgents;
    algo.observe(batch, progress);
    counts.perStepPath += g_allocations.load() - before;
    if (algo.wantsUpdate()) {
      const long long beforeUpdate = g_allocations.load();
      const auto stats = algo.update(progress);
      counts.inUpdates += g_allocations.load() - beforeUpdate;
      ++counts.updates;
    }
  }
  return counts;
}

TEST(SteadyStateAllocation, EnvSteppingAllocatesNothing) {
  for (const auto& entry : core::testing::catalog().scenes.entries()) {
    auto env = makeScene(entry.id, 4);
    env->reset(1);
    core::Rng rng(2);
    auto& batch = env->batch(0);
    const auto& space = env->behaviour(0).actionSpace;
    Eigen::MatrixXf actions(space.flatSize(), 4);
    for (int i = 0; i < 200; ++i) env->step();  // warm up: episode summaries, buffers
    // Steps that started a new episode are counted apart: gripper_grasp builds each episode's world
    // afresh (objects dropped and settled in a new Bullet world), every other scene reuses its own.
    long long inSteps = 0, inResets = 0;
    for (int i = 0; i < 5000; ++i) {
      batch.actions.setZero();
      const long long before = g_allocations.load();
      env->step();
      const long long made = g_allocations.load() - before;
      bool reset = false;
      for (std::size_t a = 0; a < batch.terminated.size(); ++a)
        reset = reset || batch.terminated[a] || batch.truncated[a];
      (reset ? inResets : inSteps) += made;
    }
    EXPECT_EQ(inSteps, 0) << "scene " << entry.id;
    if (entry.id != "gripper_grasp") {
      EXPECT_EQ(inResets, 0) << "scene " << entry.id << " (steps that reset)";
    }
  }
}

// For each algorithm and a compatible scene, after a warm-up of several updates: acting, stepping
// and observing allocate nothing, and an update allocates only the statistics it returns (a
// few small strings, independent of network and batch size), never matrices.
TEST(SteadyStateAllocation, TrainingLoopAllocatesNothingAfterWarmUp) {
  struct Case {
    std::string algo, scene;
    long long warmUp, measured;
  };
  const std::vector<Case> cases = {{"ppo", "cartpole", 1500, 1500},
                                   {"dqn", "cartpole", 1500, 1500},
                                   {"sac", "pendulum", 200, 100},
                                   {"cacla", "pendulum", 1500, 3000}};
  for (const auto& c : cases) {
    const auto* algoEntry = core::testing::catalog().algorithms.findOrNull(c.algo);
    ASSERT_NE(algoEntry, nullptr) << c.algo;
    auto env = makeScene(c.scene, c.algo == "sac" ? 1 : 4);
    env->reset(3);
    core::ParamSet params(algoEntry->paramSpecs());
    // Small settings so the warm-up covers several updates quickly; SAC keeps its 256x256 networks.
    if (params.has("learning_starts")) params.set("learning_starts", 64LL);
    if (params.has("n_steps")) params.set("n_steps", 32LL);
    if (params.has("buffer_size")) params.set("buffer_size", 5000LL);
    if (c.algo == "dqn") {
      params.set("batch_size", 32LL);
      params.set("train_freq", 4LL);
      params.set("gradient_steps", 1LL);
    }
    auto algo = algoEntry->create(params, env->behaviour(0), 4);
    rl::TrainingProgress progress{0, 1000000};
    runLoop(*env, *algo, c.warmUp, progress);
    const LoopAllocations counts = runLoop(*env, *algo, c.measured, progress);
    EXPECT_EQ(counts.perStepPath, 0) << c.algo << " on " << c.scene;
    ASSERT_GT(counts.updates, 0) << c.algo;
    const auto keys = static_cast<long long>(algo->updateStatKeys().size());
    EXPECT_LE(counts.inUpdates, counts.updates * (2 * keys + 2)) << c.algo << " on " << c.scene;
  }
}

// A camera sensor renders depth, RGB and mask of a moving world without allocating after its first image.
TEST(SteadyStateAllocation, CameraRenderAllocatesNothing) {
  sim::World world;
  world.addBody({.name = "floor", .shape = {sim::ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)}});
  const int box = world.addBody({.name = "box",
                                 .shape = {sim::ShapeKind::Box, Eigen::Vector3f(0.1f, 0.1f, 0.1f)},
                                 .mass = 1.0f,
                                 .pose = {.position = Eigen::Vector3f(0, 0, 0.3f)}});
  world.addBody({.name = "can",
                 .shape = {sim::ShapeKind::Cylinder, Eigen::Vector3f(0.03f, 0.1f, 0)},
                 .pose = {.position = Eigen::Vector3f(0.1f, 0, 0.05f)}});
  sim::CameraConfig config;
  config.mount = "box";
  config.rotation = {0.0, 1.0, 0.0, 0.0};
  sim::CameraSensor camera(world, config);
  core::Rng rng(1);
  sim::CameraImage image;
  camera.render(world, image);
  const long long before = g_allocations.load();
  for (int i = 0; i < 50; ++i) {
    if (i % 10 == 0) camera.randomize(rng);
    world.step();
    camera.render(world, image, i % 2 == 0);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_LT(world.bodyPose(box).position.z(), 0.3f);  // the camera rode a falling body
}

}  // namespace
}  // namespace dojo
