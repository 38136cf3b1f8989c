// gripper_grasp env benchmark (issue 12, gripper-spec §7 targets: ≥ 110 env steps/s at 150 solver
// iterations with the depth observation on one core, reset ≤ 20 ms, render ≤ 0.2 ms). In one run,
// on one thread, for 150 and 50 iterations: env steps/s of the full task with random actions
// (resets timed apart), the physics alone (24 physics steps per action), the camera alone (one
// 64 × 64 depth render) and the reset. Prints wall and thread-CPU figures and the ratios.
// Usage: bench_gripper_grasp [--steps N (timed env steps per setting, default 600)]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "core/base/rng.h"
#include "core/env/scene_registry.h"
#include "scenes/all_scenes.h"
#include "scenes/gripper_grasp/gripper_grasp_env.h"
#include "tests/bench/bench_helpers.h"

namespace dojo {
namespace {

using bench::nowSeconds;

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall and CPU seconds of a block.
struct Cost {
  double wall = 0.0;
  double cpu = 0.0;
};

template <class F>
Cost timed(F&& f) {
  const double w0 = nowSeconds();
  const double c0 = threadCpuSeconds();
  f();
  return {nowSeconds() - w0, threadCpuSeconds() - c0};
}

struct Row {
  int iterations = 0;
  Cost envSteps, physics, render, resets;
  int steps = 0;
  int resetCount = 0;
};

Row measure(const core::SceneEntry& entry, int iterations, int steps) {
  core::ParamSet params(entry.paramSpecs());
  params.set("solver_iterations", static_cast<long long>(iterations));
  scenes::GripperGraspEnv env(scenes::gripperGraspConfigFrom(params));
  Row row;
  row.iterations = iterations;
  row.steps = steps;
  core::Rng rng(1);
  Eigen::VectorXf observation;
  core::StepResult result;
  env.reset(1, observation);
  // Env steps with random actions; a finished or 150-step episode resets outside the clock.
  int length = 0;
  for (int i = 0; i < steps; ++i) {
    const Eigen::VectorXf action = env.actionSpace().sample(rng);
    const Cost c = timed([&] { env.step(action, result); });
    row.envSteps.wall += c.wall;
    row.envSteps.cpu += c.cpu;
    if (result.terminated || ++length >= 150) {
      const Cost r = timed([&] { env.reset(std::nullopt, observation); });
      row.resets.wall += r.wall;
      row.resets.cpu += r.cpu;
      ++row.resetCount;
      length = 0;
    }
  }
  // Physics only: the same number of 24-step actions in the current episode's world.
  env.reset(std::nullopt, observation);
  row.physics = timed([&] {
    for (int i = 0; i < steps; ++i) env.world().simulate(env.config().actionSubsteps);
  });
  // Render only: depth and mask of the wrist camera.
  sim::CameraImage image;
  row.render = timed([&] {
    for (int i = 0; i < steps; ++i) env.world().camera().render(env.world().world(), image, false);
  });
  // Resets alone, when the run had none.
  if (row.resetCount == 0) {
    row.resets = timed([&] {
      for (int i = 0; i < 10; ++i) env.reset(std::nullopt, observation);
    });
    row.resetCount = 10;
  }
  return row;
}

// CPU ms per reset at 150 iterations with the scene parameters `set` (name, value pairs).
double resetCpuMs(const core::SceneEntry& entry, const std::vector<std::pair<std::string, core::ParamValue>>& set) {
  core::ParamSet params(entry.paramSpecs());
  for (const auto& [key, value] : set) params.set(key, value);
  scenes::GripperGraspEnv env(scenes::gripperGraspConfigFrom(params));
  Eigen::VectorXf observation;
  env.reset(1, observation);
  constexpr int kResets = 20;
  const Cost c = timed([&] {
    for (int i = 0; i < kResets; ++i) env.reset(std::nullopt, observation);
  });
  return 1e3 * c.cpu / kResets;
}

}  // namespace
}  // namespace dojo

int main(int argc, char** argv) {
  using namespace dojo;
  int steps = 600;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--steps") == 0) steps = std::max(10, std::atoi(argv[i + 1]));
  core::SceneRegistry registry;
  scenes::registerAll(registry);
  const core::SceneEntry& entry = registry.find("gripper_grasp", {}, "scene");
  std::printf("gripper_grasp, full task, depth_width observation, 5 random objects, %d env steps per setting\n", steps);
  std::printf("%-10s | %-22s | %-22s | %-22s | %-18s | %s\n", "iterations", "env steps/s (wall, cpu)",
              "physics ms/action", "render ms/image", "reset ms", "physics share");
  Row rows[2];
  int k = 0;
  for (int iterations : {150, 50}) {
    const Row r = measure(entry, iterations, steps);
    rows[k++] = r;
    std::printf("%-10d | %9.1f, %9.1f     | %8.3f, %8.3f     | %8.4f, %8.4f     | %6.1f, %6.1f    | %.0f %%\n",
                iterations, r.steps / r.envSteps.wall, r.steps / r.envSteps.cpu, 1e3 * r.physics.wall / r.steps,
                1e3 * r.physics.cpu / r.steps, 1e3 * r.render.wall / r.steps, 1e3 * r.render.cpu / r.steps,
                1e3 * r.resets.wall / r.resetCount, 1e3 * r.resets.cpu / r.resetCount,
                100.0 * r.physics.cpu / r.envSteps.cpu);
  }
  std::printf("ratio 50 / 150 iterations, env steps/s (cpu): %.2f\n",
              (rows[1].steps / rows[1].envSteps.cpu) / (rows[0].steps / rows[0].envSteps.cpu));
  // Where a reset's time goes: the objects' drop and settle against the rest (world, camera).
  const double toRest = resetCpuMs(entry, {});
  const double full = resetCpuMs(entry, {{"settle_rest_speed", 0.0}});
  const double noSettle = resetCpuMs(entry, {{"drop_steps", 0LL}, {"settle_steps", 0LL}});
  std::printf(
      "reset cpu ms at 150 iterations: %.1f settling to rest (default), %.1f with every drop and settle step "
      "(settle_rest_speed 0), %.1f without settling; full / to-rest %.2f\n",
      toRest, full, noSettle, full / toRest);
  return 0;
}
