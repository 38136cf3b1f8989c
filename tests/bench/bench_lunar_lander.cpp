// LunarLander benchmark and full statistical gate, in one run:
// 1. random-action stepping through the env pipeline (time limit included), discrete and
//    continuous, against the goal of 75,000 steps/s and Gymnasium's 35,200 in Python;
// 2. the gym-study spec's gate (§1.7): Gymnasium's heuristic over seeds 0…4999 must give a mean
//    return of 239.2 ± 5 (discrete) and 282.4 ± 2 (continuous) with ≥ 200 rates of at least 0.88
//    and 0.99. Exits 1 when the gate fails; speed never fails the run.
// Usage: bench_lunar_lander [seconds per speed figure = 3] [gate seeds = 5000]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <Eigen/Core>

#include "app/app_catalog.h"
#include "bench_helpers.h"
#include "core/env/env_factory.h"
#include "scenes/lunar_lander/lunar_lander_heuristic.h"

namespace dojo::bench {
namespace {

// This thread's CPU time in seconds: on a shared machine it counts only the time the core was ours.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct SteppingRate {
  double wall = 0.0, cpu = 0.0;  // steps per wall-clock second and per CPU second
};

// Random-action stepping of one lunar_lander copy through the pipeline.
SteppingRate stepsPerSecond(bool continuous, double seconds) {
  const auto& entry = app::appCatalog().scene("lunar_lander");
  core::ParamSet params(entry.paramSpecs());
  params.set("continuous", continuous);
  auto env = core::makeEnv(entry, params);
  core::Rng rng(1);
  Eigen::VectorXf observation, action(env->actionSpace().flatSize());
  core::StepResult result;
  env->reset(1, observation);
  long long steps = 0;
  const double start = nowSeconds(), startCpu = threadCpuSeconds();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 10000; ++i) {
      if (continuous)
        for (Eigen::Index k = 0; k < action.size(); ++k) action[k] = static_cast<float>(rng.uniform(-1.0, 1.0));
      else
        action[0] = static_cast<float>(rng.integer(4));
      env->step(action, result);
      if (result.terminated || result.truncated) env->reset(std::nullopt, observation);
    }
    steps += 10000;
    elapsed = nowSeconds() - start;
  }
  return {.wall = static_cast<double>(steps) / elapsed,
          .cpu = static_cast<double>(steps) / (threadCpuSeconds() - startCpu)};
}

}  // namespace
}  // namespace dojo::bench

int main(int argc, char** argv) {
  using namespace dojo::bench;
  using dojo::scenes::lunar::runHeuristicGate;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 5000;

  std::printf("\n## LunarLander random stepping (env pipeline, one core)\n\n");
  {
    Table table({"mode", "steps/s (wall)", "steps/CPU-s", "goal 75000: ratio (CPU)", "Gymnasium 35200: ratio (CPU)"});
    for (const bool continuous : {false, true}) {
      const SteppingRate rate = stepsPerSecond(continuous, seconds);
      table.row({continuous ? "continuous" : "discrete", format("%.0f", rate.wall), format("%.0f", rate.cpu),
                 format("%.2f", rate.cpu / 75000.0), format("%.2f", rate.cpu / 35200.0)});
    }
  }

  std::printf("\n## LunarLander heuristic gate (seeds 0..%d)\n\n", seeds - 1);
  bool pass = true;
  {
    Table table({"mode", "return", "gate", ">=200", "gate", "length", "rest / crash / timeout", "verdict"});
    struct Mode {
      bool continuous;
      double mean, tolerance, rate;
    };
    for (const Mode m : {Mode{false, 239.2, 5.0, 0.88}, Mode{true, 282.4, 2.0, 0.99}}) {
      const double start = nowSeconds();
      const auto s = runHeuristicGate(m.continuous, 0, seeds);
      const double took = nowSeconds() - start;
      const bool ok = std::abs(s.meanReturn - m.mean) <= m.tolerance && s.rateAtLeast200 >= m.rate;
      pass = pass && ok;
      table.row({m.continuous ? "continuous" : "discrete", format("%.2f ± %.2f", s.meanReturn, s.stdReturn),
                 format("%.1f ± %.0f", m.mean, m.tolerance), format("%.3f", s.rateAtLeast200),
                 format(">= %.2f", m.rate), format("%.1f", s.meanLength),
                 format("%d / %d / %d", s.rests, s.crashes, s.timeouts),
                 format("%s (%.1f s)", ok ? "pass" : "FAIL", took)});
    }
  }
  return pass ? 0 : 1;
}
