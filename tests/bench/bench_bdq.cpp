// BDQ update benchmark (issue 13): one gradient step of BdqAlgorithm at the gripper seed's sizes
// (observation 100, N = 3 branches, batch 64, small [64, 64]/[32]/[32] and big [512, 256]/[128]/[128])
// against tests/bench/bdq_update_torch.py with the same sizes, both on one thread, in one run.
// Prints a Markdown table; the goal is ≥ 2× PyTorch at the small size. Process CPU time is printed
// beside wall time: on a machine shared with other work, wall time mostly measures the other work.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench_helpers.h"
#include "core/rl/bdq/bdq_algorithm.h"

namespace dojo::bench {
namespace {

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Rate {
  double wall = 0.0, cpu = 0.0;  // updates per second
};

struct Size {
  const char* name;
  int pads;
  std::vector<int> shared, branch, value;
};

std::string joined(const std::vector<int>& widths) {
  std::string out;
  for (int w : widths) out += (out.empty() ? "" : ",") + std::to_string(w);
  return out;
}

// Random transitions into the buffer, then `updates` timed update() calls (one gradient step each).
Rate ourRate(const Size& size, double seconds) {
  rl::BehaviourInfo info;
  info.observationSpace = core::Space::box(Eigen::VectorXf::Constant(100, -1.0f), Eigen::VectorXf::Ones(100));
  info.actionSpace = core::Space::multiDiscrete({size.pads, size.pads, size.pads});
  rl::BdqConfig config;
  config.bufferSize = 10000;
  config.learningStarts = 1000;
  config.sharedArch = size.shared;
  config.branchArch = size.branch;
  config.valueArch = size.value;
  rl::BdqAlgorithm algo(config, info, 1);
  core::Rng rng(3);
  rl::AgentBatch batch;
  batch.observations.setZero(100, 1);
  batch.finalObservations.setZero(100, 1);
  batch.actions.setZero(3, 1);
  batch.rewards.setZero(1);
  batch.rawRewards.setZero(1);
  batch.terminated.assign(1, 0);
  batch.truncated.assign(1, 0);
  rl::TrainingProgress progress;
  progress.totalSteps = 1000000000;
  double wall = 0.0, cpu = 0.0;
  long long counted = 0, warmup = 50;
  while (wall < seconds) {
    for (Eigen::Index i = 0; i < 100; ++i) batch.observations(i, 0) = static_cast<float>(rng.uniform(-1.0, 1.0));
    algo.act(batch.observations, batch.actions);
    batch.rewards[0] = static_cast<float>(rng.uniform(-1.0, 1.0));
    progress.steps += 1;
    algo.observe(batch, progress);
    if (!algo.wantsUpdate()) continue;
    const double start = nowSeconds(), cpuStart = cpuSeconds();
    algo.update(progress);
    if (warmup > 0) {
      --warmup;
      continue;
    }
    wall += nowSeconds() - start;
    cpu += cpuSeconds() - cpuStart;
    ++counted;
  }
  return {static_cast<double>(counted) / wall, static_cast<double>(counted) / std::max(cpu, 1e-9)};
}

// The PyTorch script's rates, or negative values when PyTorch is missing.
Rate torchRate(const Size& size, double seconds) {
  const std::string script = std::string(DOJO_SOURCE_DIR) + "/tests/bench/bdq_update_torch.py";
  const std::string command = "/usr/bin/python3 " + script + " " + std::to_string(seconds) + " 3 " +
                              std::to_string(size.pads) + " " + joined(size.shared) + " " + joined(size.branch) + " " +
                              joined(size.value) + " 2>/dev/null";
  Rate rate{-1.0, -1.0};
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return rate;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) {
    std::sscanf(line, "torch_bdq_updates_per_s %lf", &rate.wall);
    std::sscanf(line, "torch_bdq_updates_per_cpu_s %lf", &rate.cpu);
  }
  ::pclose(pipe);
  return rate;
}

}  // namespace
}  // namespace dojo::bench

int main(int argc, char** argv) {
  using namespace dojo::bench;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  const std::vector<Size> sizes = {
      {"small", 4, {64, 64}, {32}, {32}}, {"small", 33, {64, 64}, {32}, {32}}, {"big", 33, {512, 256}, {128}, {128}}};
  std::printf("## BDQ update (obs 100, 3 branches, batch 64, one thread): RoboDojo against PyTorch\n\n");
  Table table({"size", "pads", "RoboDojo updates/s (wall)", "RoboDojo updates/CPU s", "PyTorch updates/s (wall)",
               "PyTorch updates/CPU s", "ratio (CPU, goal >= 2 at small)", "ratio (wall)"});
  for (const Size& size : sizes) {
    const Rate ours = ourRate(size, seconds);
    const Rate torch = torchRate(size, seconds);
    if (torch.cpu <= 0.0) {
      table.row({size.name, std::to_string(size.pads), format("%.0f", ours.wall), format("%.0f", ours.cpu),
                 "not measured: /usr/bin/python3 with python3-torch missing", "-", "-", "-"});
      continue;
    }
    table.row({size.name, std::to_string(size.pads), format("%.0f", ours.wall), format("%.0f", ours.cpu),
               format("%.0f", torch.wall), format("%.0f", torch.cpu), format("%.2f", ours.cpu / torch.cpu),
               format("%.2f", ours.wall / torch.wall)});
  }
  return 0;
}
