// DQN with the CartPole preset (RL Zoo's hyperparameters) on the real scene. One seed by default;
// DOJO_PRESET_SEEDS=5 runs the preset's full goal (mean ≥ 475 over 20 episodes within 50,000
// steps for at least 3 of 5 seeds).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/core/rl/offpolicy_test_envs.h"
#include "tests/integration/rl/preset_run.h"

namespace dojo::rl {
namespace {

TEST(DqnCartPoleSlow, PresetBalancesThePole) {
  const auto seeds = offpolicy_testing::presetSeeds(1);
  int solved = 0;
  double best = -1.0;
  for (std::uint64_t seed : seeds) {
    const auto run = offpolicy_testing::runPreset("cartpole", "dqn", seed, 50000, 10000, 20);
    std::printf("dqn cartpole seed %llu (%.1f s train):", static_cast<unsigned long long>(seed), run.trainSeconds);
    for (const auto& [steps, mean] : run.evaluations) std::printf(" %lld:%.1f", steps, mean);
    std::printf("\n");
    std::fflush(stdout);
    const double last = run.evaluations.back().second;
    solved += last >= 475.0 ? 1 : 0;
    best = std::max(best, last);
  }
  if (seeds.size() >= 5) {
    EXPECT_GE(solved * 5, 3 * static_cast<int>(seeds.size()));
  }
  // One seed: well past random play (about 22) and a clear sign the preset learns.
  EXPECT_GE(best, 300.0);
}

}  // namespace
}  // namespace dojo::rl
