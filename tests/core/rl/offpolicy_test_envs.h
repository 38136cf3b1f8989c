#pragma once
// Tiny environments with known optimal policies and a minimal training loop (act → step →
// observe → update), for the off-policy learners' tests. Envs are plain values, so a loop can be
// copied mid-run to continue two learners from the same state.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/rng.h"
#include "core/env/space.h"
#include "core/rl/common/algorithm.h"

namespace dojo::rl::offpolicy_testing {

/// What a tiny env returns from a step.
struct TinyStep {
  float reward = 0.0f;
  bool terminated = false;
  bool truncated = false;
};

/// A corridor of `length` cells observed one-hot. Action 1 moves right, 0 moves left (the left wall
/// stops it). Reaching the last cell pays 1 and terminates; after `timeLimit` steps the episode is
/// truncated. Optimal: always move right.
struct ChainEnv {
  int length = 5;
  int timeLimit = 20;
  int cell = 0;
  int steps = 0;

  core::Space observationSpace() const {
    return core::Space::box(Eigen::VectorXf::Zero(length), Eigen::VectorXf::Ones(length));
  }
  core::Space actionSpace() const { return core::Space::discrete(2); }
  void observe(Eigen::Ref<Eigen::VectorXf> obs) const {
    obs.setZero();
    obs[cell] = 1.0f;
  }
  void reset(core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    cell = 0;
    steps = 0;
    observe(obs);
  }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    cell = action[0] > 0.5f ? cell + 1 : std::max(0, cell - 1);
    ++steps;
    TinyStep out;
    out.terminated = cell == length - 1;
    out.reward = out.terminated ? 1.0f : 0.0f;
    out.truncated = !out.terminated && steps >= timeLimit;
    observe(obs);
    return out;
  }
};

/// One-step continuous task: observe a target x ~ U(−1, 1), act a ∈ [−2, 2], get −(a − x)².
/// Optimal: a = x.
struct TargetEnv {
  float target = 0.0f;

  core::Space observationSpace() const {
    return core::Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Ones(1));
  }
  core::Space actionSpace() const {
    return core::Space::box(Eigen::VectorXf::Constant(1, -2.0f), Eigen::VectorXf::Constant(1, 2.0f));
  }
  void reset(core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    target = static_cast<float>(rng.uniform(-1.0, 1.0));
    obs[0] = target;
  }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    const float error = action[0] - target;
    TinyStep out;
    out.reward = -error * error;
    out.terminated = true;
    obs[0] = target;  // the final observation; the loop resets right after
    return out;
  }
};

/// One-step task with a skewed payout: action 0 pays 1 with probability 1/3 and 0 otherwise (mean
/// 1/3, median 0), action 1 always pays 0.25. A regression to the mean (MSE, Huber) prefers
/// action 0; an L1 regression, whose minimizer is the median, prefers action 1.
struct SkewedBanditEnv {
  core::Space observationSpace() const { return core::Space::box(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1)); }
  core::Space actionSpace() const { return core::Space::discrete(2); }
  void reset(core::Rng&, Eigen::Ref<Eigen::VectorXf> obs) { obs[0] = 1.0f; }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    TinyStep out;
    out.reward = action[0] > 0.5f ? 0.25f : (rng.uniform() < 1.0 / 3.0 ? 1.0f : 0.0f);
    out.terminated = true;
    obs[0] = 1.0f;
    return out;
  }
};

/// `agents` copies of a tiny env stepped together with auto-reset, filling an AgentBatch as a VecEnv does.
template <class Env>
class TinyLoop {
 public:
  TinyLoop(Env prototype, int agents, std::uint64_t seed)
      : m_envs(static_cast<std::size_t>(agents), prototype), m_rng(seed) {
    const core::Space obsSpace = prototype.observationSpace();
    const core::Space actSpace = prototype.actionSpace();
    m_info.observationSpace = obsSpace;
    m_info.actionSpace = actSpace;
    m_info.numAgents = agents;
    const int obsSize = obsSpace.flatSize();
    m_batch.observations.setZero(obsSize, agents);
    m_batch.actions.setZero(actSpace.flatSize(), agents);
    m_batch.rewards.setZero(agents);
    m_batch.terminated.assign(static_cast<std::size_t>(agents), 0);
    m_batch.truncated.assign(static_cast<std::size_t>(agents), 0);
    m_batch.finalObservations.setZero(obsSize, agents);
    m_batch.rawRewards.setZero(agents);
    for (int i = 0; i < agents; ++i) m_envs[static_cast<std::size_t>(i)].reset(m_rng, m_batch.observations.col(i));
  }

  const BehaviourInfo& behaviour() const { return m_info; }
  AgentBatch& batch() { return m_batch; }

  /// Runs `vectorSteps` steps of training; total env steps of the run are `totalSteps` (for
  /// schedules). Appends every update's stats and every step's actions to the optional logs.
  void train(Algorithm& algo, long long vectorSteps, long long totalSteps, std::vector<UpdateStats>* stats = nullptr,
             std::vector<float>* actionLog = nullptr) {
    for (long long s = 0; s < vectorSteps; ++s) {
      algo.act(m_batch.observations, m_batch.actions);
      if (actionLog)
        actionLog->insert(actionLog->end(), m_batch.actions.data(), m_batch.actions.data() + m_batch.actions.size());
      stepAll();
      m_progress.steps += m_info.numAgents;
      m_progress.totalSteps = totalSteps;
      algo.observe(m_batch, m_progress);
      if (algo.wantsUpdate()) {
        UpdateStats result = algo.update(m_progress);
        if (stats) stats->push_back(std::move(result));
      }
    }
  }

  /// Mean undiscounted return of `episodes` episodes of predict() on a fresh copy of the env.
  double evaluate(Algorithm& algo, int episodes, std::uint64_t seed) const {
    Env env = m_envs.front();
    core::Rng rng(seed);
    Eigen::MatrixXf obs(m_info.observationSpace.flatSize(), 1), action;
    double total = 0.0;
    for (int e = 0; e < episodes; ++e) {
      env.reset(rng, obs.col(0));
      for (int t = 0; t < 10000; ++t) {
        algo.predict(obs, action);
        const TinyStep step = env.step(action.col(0), rng, obs.col(0));
        total += step.reward;
        if (step.terminated || step.truncated) break;
      }
    }
    return total / episodes;
  }

 private:
  void stepAll() {
    for (int i = 0; i < m_info.numAgents; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const TinyStep step = m_envs[k].step(m_batch.actions.col(i), m_rng, m_batch.observations.col(i));
      m_batch.rewards[i] = step.reward;
      m_batch.rawRewards[i] = step.reward;
      m_batch.terminated[k] = step.terminated ? 1 : 0;
      m_batch.truncated[k] = step.truncated ? 1 : 0;
      if (step.terminated || step.truncated) {
        m_batch.finalObservations.col(i) = m_batch.observations.col(i);
        m_envs[k].reset(m_rng, m_batch.observations.col(i));
      }
    }
  }

  std::vector<Env> m_envs;
  core::Rng m_rng;
  BehaviourInfo m_info;
  AgentBatch m_batch;
  TrainingProgress m_progress;
};

/// Serializes a learner's complete state.
inline std::string saveState(const Algorithm& algo) {
  core::BinaryWriter out;
  algo.save(out);
  return out.bytes();
}

/// Restores a state written by saveState.
inline void loadState(Algorithm& algo, const std::string& bytes) {
  core::BinaryReader in(bytes, "state");
  algo.load(in);
}

}  // namespace dojo::rl::offpolicy_testing
