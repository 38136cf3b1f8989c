// Hot paths allocate nothing per step: env stepping, acting, observing and (after warm-up) updates.
// Global operator new is replaced in this test binary to count heap allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/env/env_factory.h"
#include "core/rl/common/algorithm.h"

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
  const auto& entry = core::sceneRegistry().find(id, {}, "scene");
  return core::makeAgentBatchEnv(entry, core::ParamSet(entry.paramSpecs()), Eigen::VectorXd(), numEnvs);
}

// Runs the session's loop for `steps` env steps (act → step → observe → maybe update).
void runLoop(core::AgentBatchEnv& env, rl::Algorithm& algo, long long steps, rl::TrainingProgress& progress) {
  auto& batch = env.batch(0);
  for (long long i = 0; i < steps; ++i) {
    algo.act(batch.observations, batch.actions);
    env.step();
    progress.steps += env.behaviour(0).numAgents;
    algo.observe(batch, progress);
    if (algo.wantsUpdate()) algo.update(progress);
  }
}

TEST(SteadyStateAllocation, EnvSteppingAllocatesNothing) {
  for (const auto& entry : core::sceneRegistry().entries()) {
    auto env = makeScene(entry.id, 4);
    env->reset(1);
    core::Rng rng(2);
    auto& batch = env->batch(0);
    const auto& space = env->behaviour(0).actionSpace;
    Eigen::MatrixXf actions(space.flatSize(), 4);
    for (int i = 0; i < 200; ++i) env->step();  // warm up: episode summaries, buffers
    const long long before = g_allocations.load();
    for (int i = 0; i < 5000; ++i) {
      batch.actions.setZero();
      env->step();
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << "scene " << entry.id;
  }
}

// For each algorithm and a compatible scene: after a warm-up of several updates, a further stretch
// of training allocates nothing.
TEST(SteadyStateAllocation, TrainingLoopAllocatesNothingAfterWarmUp) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"ppo", "cartpole"}, {"dqn", "cartpole"}, {"sac", "pendulum"}};
  for (const auto& [algoId, sceneId] : pairs) {
    const auto* algoEntry = rl::algorithmRegistry().findOrNull(algoId);
    ASSERT_NE(algoEntry, nullptr) << algoId;
    auto env = makeScene(sceneId, algoId == "sac" ? 1 : 4);
    env->reset(3);
    core::ParamSet params(algoEntry->paramSpecs());
    // Small settings so warm-up covers several updates quickly.
    if (params.has("learning_starts")) params.set("learning_starts", 64LL);
    if (params.has("batch_size")) params.set("batch_size", 32LL);
    if (params.has("n_steps")) params.set("n_steps", 32LL);
    if (params.has("buffer_size")) params.set("buffer_size", 5000LL);
    if (params.has("train_freq")) params.set("train_freq", 4LL);
    if (params.has("gradient_steps")) params.set("gradient_steps", 1LL);
    if (params.has("net_arch")) params.set("net_arch", std::vector<long long>{32, 32});
    auto algo = algoEntry->create(params, env->behaviour(0), 4);
    rl::TrainingProgress progress{0, 1000000};
    runLoop(*env, *algo, 1500, progress);
    const long long before = g_allocations.load();
    runLoop(*env, *algo, 1500, progress);
    EXPECT_EQ(g_allocations.load() - before, 0) << algoId << " on " << sceneId;
  }
}

}  // namespace
}  // namespace dojo
