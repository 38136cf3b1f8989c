// CNN learner benchmark (issue 12): SAC updates with the Nature CNN on 64×64 depth (+ width) at batch 64
// and DQN updates with the Nature CNN on 4×84×84 stacked frames at batch 32, each on 1 and 2 learner
// threads, against the single-threaded Eigen GEMM time of the CNN products one SAC update runs. Prints
// Markdown tables; the targets are ≥ 40 SAC updates/s, ≤ 2× the GEMM time and ≥ 1.7× on 2 threads.
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench_helpers.h"
#include "core/nn/image_features_layer.h"
#include "core/rl/dqn/dqn_algorithm.h"
#include "core/rl/sac/sac_algorithm.h"

namespace dojo::bench {
namespace {

// An image behaviour: a Box {C, H, W} in [0, 1] and the given action space.
rl::BehaviourInfo imageBehaviour(int channels, int side, const core::Space& action) {
  rl::BehaviourInfo info;
  const int size = channels * side * side;
  info.observationSpace =
      core::Space::box(Eigen::VectorXf::Zero(size), Eigen::VectorXf::Ones(size), {channels, side, side});
  info.actionSpace = action;
  info.numAgents = 1;
  return info;
}

// Process CPU seconds (all threads): on a machine shared with other work, wall time mostly measures the
// other work, so both are printed.
double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Timing {
  double wallMs = 0.0, cpuMs = 0.0;
};

// Feeds random transitions and times `updates` gradient steps after a warm-up; per update.
Timing timeUpdates(rl::Algorithm& algo, const rl::BehaviourInfo& info, int warmup, int updates) {
  core::Rng rng(3);
  rl::AgentBatch batch;
  const int obs = info.observationSpace.flatSize();
  batch.observations.setZero(obs, 1);
  batch.finalObservations.setZero(obs, 1);
  batch.actions.setZero(info.actionSpace.flatSize(), 1);
  batch.rewards.setZero(1);
  batch.rawRewards.setZero(1);
  batch.terminated.assign(1, 0);
  batch.truncated.assign(1, 0);
  rl::TrainingProgress progress;
  progress.totalSteps = 1000000;
  double start = 0.0, cpuStart = 0.0;
  int done = 0;
  while (done < warmup + updates) {
    for (Eigen::Index i = 0; i < obs; ++i) batch.observations(i, 0) = static_cast<float>(rng.uniform());
    algo.act(batch.observations, batch.actions);
    batch.rewards[0] = static_cast<float>(rng.uniform(-1.0, 1.0));
    progress.steps += 1;
    algo.observe(batch, progress);
    if (!algo.wantsUpdate()) continue;
    if (done == warmup) {
      start = nowSeconds();
      cpuStart = cpuSeconds();
    }
    algo.update(progress);
    ++done;
  }
  return {(nowSeconds() - start) * 1e3 / updates, (cpuSeconds() - cpuStart) * 1e3 / updates};
}

// Single-threaded time of the trunk GEMMs of one SAC update: 4 forward passes (actor at s′ and s,
// target critic trunk at s′, critic trunk at s) and 2 backward passes (actor, critic trunk; the first
// convolution's input gradient skipped), each product on preallocated matrices.
Timing gemmMilliseconds(const nn::ImageFeaturesSpec& spec, int batch, int repeats, double& gflop) {
  struct Product {
    Eigen::MatrixXf a, b, c;
  };
  std::vector<Product> forward, backward;
  auto product = [](int m, int k, int n) {
    return Product{Eigen::MatrixXf::Random(m, k), Eigen::MatrixXf::Random(k, n), Eigen::MatrixXf(m, n)};
  };
  nn::ImageFeaturesLayer layer(spec);
  bool first = true;
  for (const auto& inner : layer.layers()) {
    if (const auto* conv = dynamic_cast<const nn::Conv2dLayer*>(inner.get())) {
      const auto& s = conv->shape();
      const int rows = s.outHeight() * s.outWidth() * batch;
      forward.push_back(product(rows, s.patchSize(), s.outChannels));               // Y = P·Wᵀ
      backward.push_back(product(s.outChannels, rows, s.patchSize()));              // dW = Gᵀ·P
      if (!first) backward.push_back(product(rows, s.outChannels, s.patchSize()));  // dP = G·W
      first = false;
    } else if (inner->parameterCount() > 0) {
      forward.push_back(product(inner->outputSize(), inner->inputSize(), batch));   // Y = W·X
      backward.push_back(product(inner->outputSize(), batch, inner->inputSize()));  // dW = G·Xᵀ
      backward.push_back(product(inner->inputSize(), inner->outputSize(), batch));  // dX = Wᵀ·G
    }
  }
  gflop = 0.0;
  for (int pass = 0; pass < 4; ++pass)
    for (auto& p : forward) gflop += 2.0 * p.a.rows() * p.a.cols() * p.b.cols() * 1e-9;
  for (int pass = 0; pass < 2; ++pass)
    for (auto& p : backward) gflop += 2.0 * p.a.rows() * p.a.cols() * p.b.cols() * 1e-9;
  auto once = [&] {
    for (int pass = 0; pass < 4; ++pass)
      for (auto& p : forward) p.c.noalias() = p.a * p.b;
    for (int pass = 0; pass < 2; ++pass)
      for (auto& p : backward) p.c.noalias() = p.a * p.b;
  };
  once();
  const double start = nowSeconds(), cpuStart = cpuSeconds();
  for (int r = 0; r < repeats; ++r) once();
  return {(nowSeconds() - start) * 1e3 / repeats, (cpuSeconds() - cpuStart) * 1e3 / repeats};
}

rl::SacConfig sacConfig(int threads) {
  rl::SacConfig config;
  config.bufferSize = 2000;
  config.learningStarts = 100;
  config.batchSize = 64;
  config.netArch = {64, 64};
  config.features.extractor = rl::Extractor::NatureCnn;
  config.features.featuresDim = 512;
  config.features.extraChannels = 1;
  config.features.learnerThreads = threads;
  return config;
}

rl::DqnConfig dqnConfig(int threads) {
  rl::DqnConfig config;
  config.bufferSize = 2000;
  config.learningStarts = 100;
  config.batchSize = 32;
  config.trainFreq = 1;
  config.netArch = {};
  config.features.extractor = rl::Extractor::NatureCnn;
  config.features.featuresDim = 512;
  config.features.learnerThreads = threads;
  return config;
}

}  // namespace
}  // namespace dojo::bench

int main(int argc, char** argv) {
  using namespace dojo;
  using namespace dojo::bench;
  const int updates = argc > 1 ? std::atoi(argv[1]) : 40;
  const core::Space box4 = core::Space::box(Eigen::VectorXf::Constant(4, -1.0f), Eigen::VectorXf::Ones(4));

  // SAC, Nature CNN on 64×64 depth + width channel, batch 64; then the same products as bare GEMMs.
  const rl::BehaviourInfo depth = imageBehaviour(2, 64, box4);
  std::vector<Timing> sacTimes;
  for (int threads : {1, 2}) {
    rl::SacAlgorithm sac(sacConfig(threads), depth, 1);
    sacTimes.push_back(timeUpdates(sac, depth, 5, updates));
  }
  double gflop = 0.0;
  const nn::ImageFeaturesSpec spec = rl::imageFeaturesSpec(sacConfig(1).features, depth.observationSpace);
  const Timing gemm = gemmMilliseconds(spec, 64, std::max(5, updates / 2), gflop);

  std::printf("## CNN-SAC update, Nature CNN on 64×64 depth + width, batch 64, A = 4\n\n");
  Table sac({"learner threads", "wall ms/update", "updates/s (wall)", "CPU ms/update (all threads)", "wall × GEMM wall",
             "CPU × GEMM CPU", "wall speed-up vs 1 thread", "250k updates (h, wall)"});
  for (std::size_t i = 0; i < sacTimes.size(); ++i) {
    const Timing& t = sacTimes[i];
    sac.row({std::to_string(i + 1), format("%.1f", t.wallMs), format("%.1f", 1e3 / t.wallMs), format("%.1f", t.cpuMs),
             format("%.2f", t.wallMs / gemm.wallMs), format("%.2f", t.cpuMs / gemm.cpuMs),
             format("%.2f", sacTimes[0].wallMs / t.wallMs), format("%.2f", 250000.0 * t.wallMs / 3.6e6)});
  }
  std::printf(
      "\nEigen GEMM time of the same trunk products (1 thread): %.1f ms wall, %.1f ms CPU for %.2f GFLOP "
      "(%.1f GFLOP/s of CPU time)\n\n",
      gemm.wallMs, gemm.cpuMs, gflop, gflop / gemm.cpuMs * 1e3);

  // DQN, Nature CNN on 4×84×84 stacked frames, batch 32.
  const rl::BehaviourInfo frames = imageBehaviour(4, 84, core::Space::discrete(6));
  std::printf("## DQN update, Nature CNN on 4×84×84, batch 32, 6 actions\n\n");
  Table dqn({"learner threads", "wall ms/update", "updates/s (wall)", "CPU ms/update (all threads)",
             "wall speed-up vs 1 thread"});
  double dqnOne = 0.0;
  for (int threads : {1, 2}) {
    rl::DqnAlgorithm algo(dqnConfig(threads), frames, 1);
    const Timing t = timeUpdates(algo, frames, 5, updates);
    if (threads == 1) dqnOne = t.wallMs;
    dqn.row({std::to_string(threads), format("%.1f", t.wallMs), format("%.1f", 1e3 / t.wallMs), format("%.1f", t.cpuMs),
             format("%.2f", dqnOne / t.wallMs)});
  }
  return 0;
}
