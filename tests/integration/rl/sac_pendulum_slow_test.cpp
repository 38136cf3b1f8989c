// SAC on the real Pendulum scene. The Slow test trains a narrower network briefly; the preset's
// full goal (mean ≥ −200 over 10 episodes within 20,000 steps for at least 4 of 5 seeds, with
// 256×256 networks) takes minutes and is a disabled test, run by hand with
// --gtest_also_run_disabled_tests (DOJO_PRESET_SEEDS sets the number of seeds, default 5).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/core/rl/offpolicy_test_envs.h"
#include "tests/integration/rl/preset_run.h"

namespace dojo::rl {
namespace {

void print(const char* what, std::uint64_t seed, const offpolicy_testing::PresetRun& run) {
  std::printf("%s seed %llu (%.1f s train, %lld updates):", what, static_cast<unsigned long long>(seed),
              run.trainSeconds, run.updates);
  for (const auto& [steps, mean] : run.evaluations) std::printf(" %lld:%.1f", steps, mean);
  std::printf("\n");
  std::fflush(stdout);
}

TEST(SacPendulumSlow, SmallNetworkLearnsToSwingUp) {
  // Random torques score about −1200; a swing-up policy better than −400.
  const auto run = offpolicy_testing::runPreset("pendulum", "sac", 1, 6000, 3000, 10, {{"net_arch", "[64, 64]"}});
  print("sac pendulum [64, 64]", 1, run);
  EXPECT_GE(run.evaluations.back().second, -400.0);
}

TEST(SacPendulumPresetSlow, DISABLED_PresetReachesTheGoal) {
  const auto seeds = offpolicy_testing::presetSeeds(5);
  int solved = 0;
  for (std::uint64_t seed : seeds) {
    const auto run = offpolicy_testing::runPreset("pendulum", "sac", seed, 20000, 5000, 10);
    print("sac pendulum preset", seed, run);
    solved += run.evaluations.back().second >= -200.0 ? 1 : 0;
  }
  EXPECT_GE(solved * 5, 4 * static_cast<int>(seeds.size()));
}

}  // namespace
}  // namespace dojo::rl
