// Gripper physics benchmark (issue 12, gripper-spec §7): physics steps per second of the grasping
// world — a floor, 5 objects of 3 convex hulls each (compound bodies) and the WSG-50 gripper
// (6 motored joints) at 240 Hz — at 150, 50 and 20 solver iterations, side by side in one run.
// The gripper repeats a grasp cycle over the objects (descend, close, lift, open) in 24-step
// actions, so contacts, limits and motors are all in play. Prints µs per step, the cost of one
// 24-step action and the physics-only ceiling of env steps/s, and the ratios to 150 iterations.
// Usage: bench_gripper_physics [--steps N (timed steps per setting, default 2400)]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "core/sim/world.h"
#include "core/sim/wsg50_gripper.h"
#include "tests/bench/bench_helpers.h"

namespace dojo {
namespace {

using bench::format;
using bench::nowSeconds;

// CPU time of this thread, s (the machine is shared, so wall time alone overstates the cost).
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Cost of one step, µs: wall clock and this thread's CPU time.
struct StepCost {
  double wall = 0.0;
  double cpu = 0.0;
};

// An object of three hulls of 12 points on small ellipsoids, from a fixed random stream.
sim::ShapeSpec threeHullObject(std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), axis(0.008f, 0.02f);
  sim::ShapeSpec shape{sim::ShapeKind::Compound};
  for (int part = 0; part < 3; ++part) {
    const Eigen::Vector3f semi(axis(rng), axis(rng), axis(rng));
    Eigen::Matrix3Xf points(3, 12);
    for (int k = 0; k < 12; ++k) {
      Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
      points.col(k) = semi.cwiseProduct(d.normalized());
    }
    sim::CompoundPiece piece{.shape = {sim::ShapeKind::ConvexMesh, Eigen::Vector3f::Zero(), points}};
    piece.pose.position =
        Eigen::Vector3f(0.012f * static_cast<float>(part - 1), 0.006f * unit(rng), 0.004f * unit(rng));
    shape.pieces.push_back(std::move(piece));
  }
  return shape;
}

// The world: floor, five objects resting in a cluster (settled for 1 s), the gripper above them.
struct GraspWorld {
  sim::World world;
  int robot = -1;

  explicit GraspWorld(int iterations) : world(sim::WorldSettings{.solverIterations = iterations}) {
    world.addBody({.name = "floor",
                   .shape = {sim::ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)},
                   .material = {.friction = 1.0f},
                   .collisionGroup = sim::collision::kStatic});
    std::mt19937 rng(12);
    for (int i = 0; i < 5; ++i) {
      sim::BodySpec object{.name = "object" + std::to_string(i),
                           .shape = threeHullObject(rng),
                           .material = {.friction = 1.0f},
                           .mass = 0.08f};
      object.pose.position =
          Eigen::Vector3f(0.05f * static_cast<float>(i - 2), 0.02f * static_cast<float>(i % 2), 0.05f);
      world.addBody(object);
    }
    for (int i = 0; i < 240; ++i) world.step();
    sim::Pose pose;
    pose.position = Eigen::Vector3f(0, 0, 0.35f);
    robot = world.addRobot(sim::buildWsg50Gripper({}, pose, "wsg"));
  }
};

// Microseconds per step over `steps` steps of the grasp cycle at `iterations` solver iterations.
StepCost microsecondsPerStep(int iterations, int steps) {
  GraspWorld g(iterations);
  sim::Wsg50Gripper gripper(g.world.robot(g.robot), sim::Wsg50GripperConfig{});
  // Actions of 24 steps: down 3 cm at a time to the objects, close (48), up, open (48), across.
  const double start = nowSeconds(), startCpu = threadCpuSeconds();
  int done = 0;
  double z = 0.0, x = -0.1;
  int phase = 0;
  while (done < steps) {
    if (phase < 3) {
      z -= 0.03;
      gripper.setTarget({x, 0.0, z}, 0.0);
    } else if (phase == 3) {
      gripper.close();
    } else if (phase < 7) {
      z += 0.03;
      gripper.setTarget({x, 0.0, z}, 0.0);
    } else {
      gripper.open();
      x = x >= 0.1 ? -0.1 : x + 0.05;
    }
    const int n = phase == 3 || phase == 7 ? 48 : 24;
    for (int i = 0; i < n && done < steps; ++i, ++done) g.world.step();
    phase = (phase + 1) % 8;
  }
  return {.wall = (nowSeconds() - start) / steps * 1e6, .cpu = (threadCpuSeconds() - startCpu) / steps * 1e6};
}

}  // namespace
}  // namespace dojo

int main(int argc, char** argv) {
  using dojo::bench::format;
  int steps = 2400;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--steps") == 0) steps = std::max(24, std::atoi(argv[i + 1]));
  std::printf("Gripper physics: floor + 5 objects of 3 hulls + WSG-50 (6 motored joints), 240 Hz, %d timed steps\n\n",
              steps);
  dojo::bench::Table table({"solver iterations", "µs / step (wall)", "µs / step (CPU)", "steps / s (CPU)",
                            "ms / action (24 steps, CPU)", "env steps / s ceiling (CPU)", "CPU time vs 150"});
  double reference = 0.0;
  for (int iterations : {150, 50, 20}) {
    const dojo::StepCost cost = dojo::microsecondsPerStep(iterations, steps);
    const double us = cost.cpu;
    if (iterations == 150) reference = us;
    table.row({std::to_string(iterations), format("%.0f", cost.wall), format("%.0f", us), format("%.0f", 1e6 / us),
               format("%.2f", us * 24e-3), format("%.0f", 1e6 / (24.0 * us)), format("%.2f", us / reference)});
  }
  std::printf("\nSpec (gripper-spec §7, scratch program): 360 µs/step at 150 iterations, 152 at 50, 117 at 20.\n");
  return 0;
}
