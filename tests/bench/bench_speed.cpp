// Speed benchmark: env stepping, training throughput of PPO / DQN / SAC, the Eigen GEMM peak for
// SAC's shapes and a PyTorch CPU implementation of the same SAC update — all in one run, so the
// ratios compare like with like on a shared, noisy machine. Prints Markdown tables; never fails
// on time. Single-threaded throughout (Eigen is built without OpenMP; PyTorch is set to 1 thread).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "app/app_catalog.h"
#include "bench_helpers.h"
#include "core/env/env_factory.h"
#include "core/train/session.h"

namespace dojo::bench {
namespace {

// Random-action stepping of one scene copy through the full pipeline (time limit included).
double envStepsPerSecond(const std::string& sceneId, double seconds) {
  const auto& entry = app::appCatalog().scene(sceneId);
  auto env = core::makeEnv(entry, core::ParamSet(entry.paramSpecs()));
  core::Rng rng(1);
  Eigen::VectorXf observation, action(env->actionSpace().flatSize());
  core::StepResult result;
  env->reset(1, observation);
  const bool discrete = env->actionSpace().kind == core::Space::Kind::Discrete;
  const int n = discrete ? env->actionSpace().nvec[0] : 0;
  long long steps = 0;
  const double start = nowSeconds();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 100000; ++i) {
      if (discrete)
        action[0] = static_cast<float>(rng.integer(static_cast<std::uint64_t>(n)));
      else
        action.setConstant(static_cast<float>(rng.uniform(-1.0, 1.0)));
      env->step(action, result);
      if (result.terminated || result.truncated) env->reset(std::nullopt, observation);
    }
    steps += 100000;
    elapsed = nowSeconds() - start;
  }
  return static_cast<double>(steps) / elapsed;
}

// Floating-point rate of the three GEMM shapes of a 256-wide dense layer at batch 256
// (forward W·X, backward Wᵀ·G and G·Xᵀ), in GFLOP/s.
double gemmPeakGflops(double seconds) {
  const int n = 256;
  Eigen::MatrixXf w = Eigen::MatrixXf::Random(n, n), x = Eigen::MatrixXf::Random(n, n),
                  g = Eigen::MatrixXf::Random(n, n);
  Eigen::MatrixXf out(n, n);
  long long products = 0;
  const double start = nowSeconds();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 20; ++i) {
      out.noalias() = w * x;
      out.noalias() += w.transpose() * g;
      out.noalias() += g * x.transpose();
    }
    products += 60;
    elapsed = nowSeconds() - start;
  }
  std::printf("<!-- checksum %g -->\n", static_cast<double>(out.sum()));
  return 2.0 * n * n * n * static_cast<double>(products) / elapsed / 1e9;
}

// FLOPs of one SAC update with obs 3, action 1, two hidden layers of 256, batch 256, counting
// only the products it cannot avoid: 8 forward passes (actor on s and s', two target critics,
// two critics on (s, a), two critics on (s, π(s))), critic backward (weights and inputs), the
// critics' input gradient for the actor loss, and the actor backward.
double sacUpdateFlops() {
  const double b = 256, h = 256;
  auto layerFlops = [&](double in, double out) { return 2.0 * in * out * b; };
  const double actorForward = layerFlops(3, h) + layerFlops(h, h) + layerFlops(h, 2);
  const double criticForward = layerFlops(4, h) + layerFlops(h, h) + layerFlops(h, 1);
  const double criticBackwardFull = 2.0 * criticForward;  // weight and input gradients
  const double criticBackwardInput = criticForward;       // input gradients only
  const double actorBackward = 2.0 * actorForward;
  return 2 * actorForward + 6 * criticForward + 2 * criticBackwardFull + 2 * criticBackwardInput + actorBackward;
}

struct TrainingSpeed {
  double stepsPerSecond = 0.0;
  double updatesPerSecond = 0.0;
};

// Trains a preset headless through the real Session (evaluation and periodic checkpoints off).
TrainingSpeed trainingSpeed(const std::string& sceneId, const std::string& algoId, long long steps,
                            const std::vector<std::string>& extra) {
  core::RunConfigSources sources;
  sources.sceneId = sceneId;
  sources.algorithmId = algoId;
  sources.presetDir = std::string(DOJO_SOURCE_DIR) + "/resources/configs";
  sources.overrides = {core::parseOverride("trainer.steps=" + std::to_string(steps)),
                       core::parseOverride("trainer.eval_every=0"), core::parseOverride("trainer.checkpoint_every=0"),
                       core::parseOverride("trainer.log_every=0")};
  for (const auto& e : extra) sources.overrides.push_back(core::parseOverride(e));
  const auto dir = freshTempDir(sceneId + "_" + algoId);
  core::Session session(app::appCatalog(), core::resolveRunConfig(app::appCatalog(), sources), dir);
  const double start = nowSeconds();
  session.start();
  session.wait();
  const double elapsed = nowSeconds() - start;
  const auto state = session.state();
  std::filesystem::remove_all(dir);
  return {static_cast<double>(state.steps) / elapsed, static_cast<double>(state.updates) / elapsed};
}

// SAC updates/s of the PyTorch reference script, or a negative value when PyTorch is missing.
double torchSacUpdatesPerSecond(double seconds) {
  const std::string script = std::string(DOJO_SOURCE_DIR) + "/tests/bench/sac_update_torch.py";
  const std::string command = "/usr/bin/python3 " + script + " " + std::to_string(seconds) + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return -1.0;
  double value = -1.0;
  char line[256];
  while (std::fgets(line, sizeof line, pipe))
    if (std::sscanf(line, "torch_sac_updates_per_s %lf", &value) == 1) break;
  ::pclose(pipe);
  return value;
}

}  // namespace
}  // namespace dojo::bench

int main(int argc, char** argv) {
  using namespace dojo::bench;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;

  std::printf("\n## Env stepping (random actions, one core)\n\n");
  {
    Table table({"scene", "steps/s", "goal", "ratio to goal"});
    const double cartpole = envStepsPerSecond("cartpole", seconds);
    table.row({"cartpole", format("%.3g", cartpole), "5e6", format("%.2f", cartpole / 5e6)});
    const double pendulum = envStepsPerSecond("pendulum", seconds);
    table.row({"pendulum", format("%.3g", pendulum), "-", "-"});
  }

  std::printf("\n## Training throughput (headless Session, presets, evaluation off, one core)\n\n");
  TrainingSpeed sac;
  {
    Table table({"run", "env steps/s", "updates/s", "reference"});
    const auto ppo = trainingSpeed("cartpole", "ppo", 200000, {});
    table.row({"PPO cartpole", format("%.0f", ppo.stepsPerSecond), format("%.1f", ppo.updatesPerSecond),
               format("goal 50000 steps/s: ratio %.2f; SB3 on CPU ~700: ratio %.0f", ppo.stepsPerSecond / 50000,
                      ppo.stepsPerSecond / 700)});
    const auto dqn = trainingSpeed("cartpole", "dqn", 20000, {});
    table.row({"DQN cartpole", format("%.0f", dqn.stepsPerSecond), format("%.1f", dqn.updatesPerSecond), "-"});
    sac = trainingSpeed("pendulum", "sac", 1500, {"algorithm.learning_starts=100"});
    table.row({"SAC pendulum (256x256, batch 256)", format("%.0f", sac.stepsPerSecond),
               format("%.1f", sac.updatesPerSecond), "see below"});
  }

  std::printf("\n## SAC update rate against the GEMM peak and PyTorch (same sizes, one thread)\n\n");
  {
    const double peak = gemmPeakGflops(seconds);
    const double flops = sacUpdateFlops();
    const double peakUpdates = peak * 1e9 / flops;
    const double torch = torchSacUpdatesPerSecond(seconds + 2.0);
    Table table({"measure", "value"});
    table.row({"Eigen GEMM peak, 256x256 by 256 (GFLOP/s)", format("%.1f", peak)});
    table.row({"FLOPs per SAC update (unavoidable products)", format("%.3g", flops)});
    table.row({"updates/s if every product ran at the peak", format("%.1f", peakUpdates)});
    table.row({"RoboDojo SAC updates/s (incl. env steps)", format("%.1f", sac.updatesPerSecond)});
    table.row({"fraction of the peak (goal >= 0.60)", format("%.2f", sac.updatesPerSecond / peakUpdates)});
    if (torch > 0) {
      table.row({"PyTorch CPU SAC updates/s", format("%.1f", torch)});
      table.row({"RoboDojo / PyTorch (goal >= 2)", format("%.2f", sac.updatesPerSecond / torch)});
    } else {
      table.row({"PyTorch CPU SAC updates/s", "not measured: /usr/bin/python3 with python3-torch missing"});
    }
  }
  return 0;
}
