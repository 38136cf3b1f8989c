#pragma once
// Shared checks of the maze learners: a small L-shaped maze where a reactive policy is optimal,
// a loop that counts goal reaches, and an exact save/load continuation check.

#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/base/binary_io.h"
#include "core/env/vec_env.h"
#include "core/rl/common/algorithm.h"
#include "core/rl/random/random_algorithm.h"
#include "scenes/maze/maze_env.h"

namespace dojo::rl::maze_testing {

/// Start top left, goal at the bottom of the right arm: 11 moves (right × 6, down × 5). Every cell
/// of the optimal path has its own 8-neighbourhood reading class (row: go right, column: go down).
inline const char* kLMaze =
    "#########\n"
    "#S......#\n"
    "#######.#\n"
    "#######.#\n"
    "#######.#\n"
    "#######.#\n"
    "#######G#\n"
    "#########\n";

/// One agent on the L maze running task 1 for good, reset with `seed`.
inline std::unique_ptr<core::VecEnv> makeLMaze(int frameStack, std::uint64_t seed = 1) {
  std::vector<std::unique_ptr<core::Env>> envs;
  scenes::MazeConfig config;
  config.frameStack = frameStack;
  config.task = scenes::MazeTask::Task1;
  envs.push_back(std::make_unique<scenes::MazeEnv>(config, scenes::parseMaze(kLMaze, "l-maze")));
  auto vec = std::make_unique<core::VecEnv>(std::move(envs));
  vec->reset(seed);
  return vec;
}

/// The behaviour of the L maze with `frameStack` frames.
inline BehaviourInfo lMazeBehaviour(int frameStack) {
  auto env = makeLMaze(frameStack);
  return env->behaviour(0);
}

/// Runs the session protocol for `steps` steps; returns the goal reaches of the last `countLast` steps.
inline long long trainAndCountReaches(core::AgentBatchEnv& env, Algorithm& learner, long long steps,
                                      long long countLast, long long totalSteps = 0) {
  core::AgentBatch& batch = env.batch(0);
  long long reaches = 0;
  for (long long s = 1; s <= steps; ++s) {
    learner.act(batch.observations, batch.actions);
    env.step();
    const TrainingProgress progress{s, totalSteps > 0 ? totalSteps : steps};
    learner.observe(batch, progress);
    if (learner.wantsUpdate()) learner.update(progress);
    if (s > steps - countLast && batch.terminated[0]) ++reaches;
  }
  return reaches;
}

/// The baseline the maze learners must beat: goal reaches of random actions (seeded with `seed`)
/// on a fresh L maze in the last 10,000 of 30,000 steps, the window the learning tests count.
inline long long randomLMazeReaches(std::uint64_t seed) {
  auto env = makeLMaze(1);
  RandomAlgorithm random(env->behaviour(0), seed);
  return trainAndCountReaches(*env, random, 30000, 10000);
}

/// Trains a learner for `before` steps, saves it and the env, loads both into fresh copies and
/// checks that `after` further steps give identical actions and update statistics.
inline void expectExactResume(const std::function<std::unique_ptr<Algorithm>()>& make, int frameStack, long long before,
                              long long after) {
  auto envA = makeLMaze(frameStack, 5);
  auto learnerA = make();
  trainAndCountReaches(*envA, *learnerA, before, 0, before + after);
  core::BinaryWriter learnerBytes, envBytes;
  learnerA->save(learnerBytes);
  envA->save(envBytes);

  auto envB = makeLMaze(frameStack, 99);
  auto learnerB = make();
  core::BinaryReader learnerIn(learnerBytes.bytes(), "learner");
  learnerB->load(learnerIn);
  core::BinaryReader envIn(envBytes.bytes(), "env");
  envB->load(envIn);

  core::AgentBatch& a = envA->batch(0);
  core::AgentBatch& b = envB->batch(0);
  for (long long s = before + 1; s <= before + after; ++s) {
    learnerA->act(a.observations, a.actions);
    learnerB->act(b.observations, b.actions);
    ASSERT_EQ(a.actions, b.actions) << "step " << s;
    envA->step();
    envB->step();
    const TrainingProgress progress{s, before + after};
    learnerA->observe(a, progress);
    learnerB->observe(b, progress);
    ASSERT_EQ(learnerA->wantsUpdate(), learnerB->wantsUpdate());
    if (learnerA->wantsUpdate()) {
      const UpdateStats statsA = learnerA->update(progress);
      const UpdateStats statsB = learnerB->update(progress);
      ASSERT_EQ(statsA, statsB) << "step " << s;
    }
  }
  // A truncated state is refused.
  auto learnerC = make();
  const std::string bytes = learnerBytes.bytes();
  core::BinaryReader shortIn(bytes.substr(0, bytes.size() / 2), "learner");
  EXPECT_THROW(learnerC->load(shortIn), core::InputError);
}

}  // namespace dojo::rl::maze_testing
