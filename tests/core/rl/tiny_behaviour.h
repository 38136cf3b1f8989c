#pragma once
// A tiny behaviour and hand-made step outcomes, for the learners' hand-computed update checks.

#include <Eigen/Core>

#include "core/env/agent_batch_env.h"
#include "core/env/space.h"
#include "core/rl/common/algorithm.h"

namespace dojo::rl::tiny_testing {

/// A behaviour with 2 inputs and 2 actions, one agent (for hand-computed update steps).
inline BehaviourInfo tinyBehaviour() {
  BehaviourInfo info;
  info.observationSpace = core::Space::box(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2));
  info.actionSpace = core::Space::discrete(2);
  return info;
}

/// One agent's step outcome: reward, termination and the next observation.
inline core::AgentBatch stepBatch(float reward, bool terminated, const Eigen::Vector2f& next) {
  core::AgentBatch batch;
  batch.observations = next;
  batch.finalObservations = next;
  batch.rewards = Eigen::VectorXf::Constant(1, reward);
  batch.terminated = {static_cast<std::uint8_t>(terminated)};
  batch.truncated = {0};
  return batch;
}

}  // namespace dojo::rl::tiny_testing
