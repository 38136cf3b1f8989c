// Pong benchmark: agent steps per CPU second of the Pong-like scene with DeepMind's preprocessing on one core,
// next to the bare game, the bare RGB scene and each wrapper added in turn, all in one run so the ratios
// compare like with like on a shared machine. Target (issue 15): ≥ 20,000 agent steps/s with the full
// preprocessing; ALE Pong with the baselines wrappers runs ≈ 1,200–2,000 (gym study spec §4). Prints
// Markdown; never fails on time.
#include <time.h>

#include <cstdio>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "app/app_catalog.h"
#include "bench_helpers.h"
#include "core/env/env_factory.h"
#include "core/env/pixel_env.h"
#include "scenes/pong/pong_env.h"

namespace dojo::bench {
namespace {

// CPU seconds of this thread: on a machine shared with other jobs this is what one core delivers,
// where the wall clock also counts the time other processes held the core.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Random actions on one env for about `seconds`; returns steps per second.
double stepsPerSecond(core::Env& env, double seconds) {
  core::Rng rng(1);
  Eigen::VectorXf observation, action(1);
  core::StepResult result;
  env.reset(1, observation);
  long long steps = 0;
  const double start = threadSeconds();
  double elapsed = 0.0;
  double checksum = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 2000; ++i) {
      action[0] = static_cast<float>(rng.integer(6));
      env.step(action, result);
      if (result.terminated || result.truncated) env.reset(std::nullopt, observation);
    }
    checksum += result.observation[result.observation.size() / 2];
    steps += 2000;
    elapsed = threadSeconds() - start;
  }
  std::printf("<!-- checksum %g -->\n", checksum);
  return static_cast<double>(steps) / elapsed;
}

// The game's rules alone (no frame drawn), frames per second.
double gameFramesPerSecond(double seconds) {
  scenes::PongEnv env;
  core::Rng rng(1);
  Eigen::VectorXf action(1);
  core::StepResult result;
  env.resetFrame(1);
  long long frames = 0;
  const double start = threadSeconds();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 20000; ++i) {
      action[0] = static_cast<float>(rng.integer(6));
      env.stepFrame(action, result);
      if (result.terminated) env.resetFrame(std::nullopt);
    }
    frames += 20000;
    elapsed = threadSeconds() - start;
  }
  return static_cast<double>(frames) / elapsed;
}

// The scene through the pipeline's single-env path with the given Preprocessing keys.
std::unique_ptr<core::Env> pongWith(const std::vector<std::pair<std::string, core::ParamValue>>& settings) {
  const auto& entry = app::appCatalog().scene("pong");
  core::ParamSet params(entry.paramSpecs());
  // Start from no preprocessing at all, then switch on what is asked for.
  params.set("noop_max", 0LL);
  params.set("frame_skip", 1LL);
  params.set("grayscale", false);
  params.set("screen_size", 0LL);
  params.set("frame_stack", 1LL);
  params.set("clip_reward_sign", false);
  for (const auto& [key, value] : settings) params.set(key, value);
  return core::makeEnv(entry, params);
}

// The full default pipeline as a run steps it (VecEnv of one copy, auto-reset), agent steps per second.
double batchStepsPerSecond(double seconds) {
  const auto& entry = app::appCatalog().scene("pong");
  auto env = core::makeAgentBatchEnv(entry, core::ParamSet(entry.paramSpecs()), {}, 1);
  env->reset(1);
  core::Rng rng(1);
  long long steps = 0;
  const double start = threadSeconds();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 2000; ++i) {
      env->batch(0).actions(0, 0) = static_cast<float>(rng.integer(6));
      env->step();
    }
    steps += 2000;
    elapsed = threadSeconds() - start;
  }
  return static_cast<double>(steps) / elapsed;
}

std::string fmt(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

}  // namespace
}  // namespace dojo::bench

int main() {
  using namespace dojo::bench;
  using dojo::core::ParamValue;
  const double seconds = 3.0;
  const double target = 20000.0, aleLow = 1200.0, aleHigh = 2000.0;
  std::printf("## Pong-like, one core, random actions (%.0f CPU s per row; rates per CPU second of the thread)\n\n",
              seconds);
  Table table({"what", "steps/s", "frames/s", "vs target 20k", "vs ALE 1.2k-2k"});
  auto report = [&](const std::string& what, double stepsPerSecond, int framesPerStep) {
    char ratio[32], ale[48];
    std::snprintf(ratio, sizeof ratio, "%.2fx", stepsPerSecond / target);
    std::snprintf(ale, sizeof ale, "%.0f-%.0fx", stepsPerSecond / aleHigh, stepsPerSecond / aleLow);
    table.row({what, fmt(stepsPerSecond), fmt(stepsPerSecond * framesPerStep), ratio, ale});
  };
  const double game = gameFramesPerSecond(seconds);
  table.row({"game rules only (no frame drawn)", fmt(game), fmt(game), "-", "-"});
  report("RGB 210x160 observation, 1 frame/step", stepsPerSecond(*pongWith({}), seconds), 1);
  report("+ frame skip 4 with max-pool", stepsPerSecond(*pongWith({{"frame_skip", ParamValue(4LL)}}), seconds), 4);
  report("+ grayscale",
         stepsPerSecond(*pongWith({{"frame_skip", ParamValue(4LL)}, {"grayscale", ParamValue(true)}}), seconds), 4);
  report("+ 84x84 area resize",
         stepsPerSecond(
             *pongWith(
                 {{"frame_skip", ParamValue(4LL)}, {"grayscale", ParamValue(true)}, {"screen_size", ParamValue(84LL)}}),
             seconds),
         4);
  const auto& entry = dojo::app::appCatalog().scene("pong");
  auto full = dojo::core::makeEnv(entry, dojo::core::ParamSet(entry.paramSpecs()));
  report("full DeepMind preprocessing (pong's defaults: + no-op 30, stack 4)", stepsPerSecond(*full, seconds), 4);
  dojo::core::ParamSet clipped(entry.paramSpecs());
  clipped.set("clip_reward_sign", true);
  report("full + reward sign clipping", stepsPerSecond(*dojo::core::makeEnv(entry, clipped), seconds), 4);
  dojo::core::ParamSet sticky(entry.paramSpecs());
  sticky.set("repeat_action_probability", 0.25);
  report("full + sticky actions 0.25", stepsPerSecond(*dojo::core::makeEnv(entry, sticky), seconds), 4);
  report("full, as a run steps it (VecEnv, 1 copy)", batchStepsPerSecond(seconds), 4);
  return 0;
}
