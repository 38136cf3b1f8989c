#pragma once
// Tiny envs with a known optimal policy, and a minimal session loop, for learner tests.
//
// IdentityEnv (as SB3's IdentityEnv): the observation is a one-hot index, reward 1 when the
// action repeats it. IdentityBoxEnv: the observation is a number in [-1, 1], reward −(a − o)².
// MultiIdentityEnv: two one-hot indices, reward ½ per branch repeated. Episodes are truncated
// after `episodeLength` steps, so time-limit bootstrapping is exercised too.

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/binary_io.h"
#include "core/env/env.h"
#include "core/env/rng_state_io.h"
#include "core/env/vec_env.h"
#include "core/rl/common/algorithm.h"

namespace dojo::rl::testing {

/// Base of the identity envs: a random target per step, truncation after episodeLength steps.
class TargetEnvBase : public core::Env {
 public:
  explicit TargetEnvBase(int episodeLength) : m_episodeLength(episodeLength) {
    m_terms = {{.key = "match",
                .label = "Match",
                .help = "How well the action repeats the observation.",
                .defaultWeight = 1.0}};
    m_rewardWeights = Eigen::VectorXd::Ones(1);
  }
  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_terms; }

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override {
    if (seed) m_rng.reseed(*seed);
    m_steps = 0;
    drawTarget();
    observe(observation);
  }
  void step(const Eigen::VectorXf& action, core::StepResult& out) override {
    out.rewardTerms.resize(1);
    out.rewardTerms(0) = score(action);
    out.reward = weightedReward(out.rewardTerms);
    ++m_steps;
    out.terminated = false;
    out.truncated = m_steps >= m_episodeLength;
    drawTarget();
    observe(out.observation);
  }
  std::string snapshot() const override {
    core::BinaryWriter out;
    out.write<int>(m_steps);
    out.writeVector(m_target);
    core::writeRngState(out, m_rng);
    return out.bytes();
  }
  void restore(const std::string& snapshot) override {
    core::BinaryReader in(snapshot, "target env");
    m_steps = in.read<int>();
    m_target = in.readVector<float>();
    core::readRngState(in, m_rng);
  }

 protected:
  virtual void drawTarget() = 0;
  virtual void observe(Eigen::VectorXf& observation) const = 0;
  virtual double score(const Eigen::VectorXf& action) const = 0;

  core::Space m_observationSpace, m_actionSpace;
  std::vector<core::RewardTermSpec> m_terms;
  core::Rng m_rng;
  std::vector<float> m_target;
  int m_episodeLength;
  int m_steps = 0;
};

/// Observation one-hot(k) of n, Discrete(n) action, reward 1 when the action is k.
class IdentityEnv final : public TargetEnvBase {
 public:
  explicit IdentityEnv(int n = 4, int episodeLength = 20) : TargetEnvBase(episodeLength), m_n(n) {
    m_observationSpace = core::Space::box(Eigen::VectorXf::Zero(n), Eigen::VectorXf::Ones(n));
    m_actionSpace = core::Space::discrete(n);
    m_target.assign(1, 0.0f);
  }

 protected:
  void drawTarget() override { m_target[0] = static_cast<float>(m_rng.integer(static_cast<std::uint64_t>(m_n))); }
  void observe(Eigen::VectorXf& observation) const override {
    observation.setZero(m_n);
    observation(static_cast<int>(m_target[0])) = 1.0f;
  }
  double score(const Eigen::VectorXf& action) const override { return action(0) == m_target[0] ? 1.0 : 0.0; }

 private:
  int m_n;
};

/// Observation o ∈ [-1, 1], Box action in [-2, 2], reward −(a − o)².
class IdentityBoxEnv final : public TargetEnvBase {
 public:
  explicit IdentityBoxEnv(int episodeLength = 20) : TargetEnvBase(episodeLength) {
    m_observationSpace = core::Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Constant(1, 1.0f));
    m_actionSpace = core::Space::box(Eigen::VectorXf::Constant(1, -2.0f), Eigen::VectorXf::Constant(1, 2.0f));
    m_target.assign(1, 0.0f);
  }

 protected:
  void drawTarget() override { m_target[0] = static_cast<float>(m_rng.uniform(-1.0, 1.0)); }
  void observe(Eigen::VectorXf& observation) const override { observation.setConstant(1, m_target[0]); }
  double score(const Eigen::VectorXf& action) const override {
    const double error = action(0) - m_target[0];
    return -error * error;
  }
};

/// Two branches of three choices: observation one-hot(k₁) ⊕ one-hot(k₂), MultiDiscrete([3 3])
/// action, reward ½ per branch whose choice matches.
class MultiIdentityEnv final : public TargetEnvBase {
 public:
  explicit MultiIdentityEnv(int episodeLength = 20) : TargetEnvBase(episodeLength) {
    m_observationSpace = core::Space::box(Eigen::VectorXf::Zero(6), Eigen::VectorXf::Ones(6));
    m_actionSpace = core::Space::multiDiscrete({3, 3});
    m_target.assign(2, 0.0f);
  }

 protected:
  void drawTarget() override {
    for (float& t : m_target) t = static_cast<float>(m_rng.integer(3));
  }
  void observe(Eigen::VectorXf& observation) const override {
    observation.setZero(6);
    observation(static_cast<int>(m_target[0])) = 1.0f;
    observation(3 + static_cast<int>(m_target[1])) = 1.0f;
  }
  double score(const Eigen::VectorXf& action) const override {
    return 0.5 * (action(0) == m_target[0]) + 0.5 * (action(1) == m_target[1]);
  }
};

/// `count` copies of an env type in a VecEnv, reset with `seed`.
template <class EnvType, class... Args>
std::unique_ptr<core::VecEnv> makeVecEnv(int count, std::uint64_t seed, Args... args) {
  std::vector<std::unique_ptr<core::Env>> envs;
  for (int i = 0; i < count; ++i) envs.push_back(std::make_unique<EnvType>(args...));
  auto vec = std::make_unique<core::VecEnv>(std::move(envs));
  vec->reset(seed);
  return vec;
}

/// What a training loop saw.
struct LoopResult {
  /// Finished episodes and the mean of their returns.
  long long episodes = 0;
  double meanReturn = 0.0;
  /// Statistics of the last update.
  UpdateStats lastUpdate;
  int updates = 0;
};

/// The session's protocol on behaviour 0 for `vecSteps` vectorized steps: act → step → observe →
/// update when wanted. `stepsDone` counts env steps (summed over agents) across calls.
inline LoopResult runTraining(core::AgentBatchEnv& env, Algorithm& learner, long long vecSteps, long long totalSteps,
                              long long& stepsDone) {
  LoopResult result;
  core::AgentBatch& batch = env.batch(0);
  const int agents = env.behaviour(0).numAgents;
  double returnSum = 0.0;
  for (long long s = 0; s < vecSteps; ++s) {
    learner.act(batch.observations, batch.actions);
    env.step();
    stepsDone += agents;
    const TrainingProgress progress{stepsDone, totalSteps};
    learner.observe(batch, progress);
    for (const auto& episode : batch.finishedEpisodes) {
      returnSum += episode.episodeReturn;
      ++result.episodes;
    }
    if (learner.wantsUpdate()) {
      result.lastUpdate = learner.update(progress);
      ++result.updates;
    }
  }
  result.meanReturn = result.episodes > 0 ? returnSum / static_cast<double>(result.episodes) : 0.0;
  return result;
}

/// Mean return of `episodes` episodes of the deterministic policy (predict) on a fresh copy per episode set.
inline double evaluate(core::AgentBatchEnv& env, Algorithm& learner, int episodes) {
  core::AgentBatch& batch = env.batch(0);
  double returnSum = 0.0;
  int done = 0;
  while (done < episodes) {
    learner.predict(batch.observations, batch.actions);
    env.step();
    for (const auto& episode : batch.finishedEpisodes) {
      if (done < episodes) returnSum += episode.episodeReturn;
      ++done;
    }
  }
  return returnSum / episodes;
}

/// Behaviour facts of an env type, for constructing learners without a VecEnv.
inline BehaviourInfo behaviourOf(const core::Env& env, int agents) {
  BehaviourInfo info;
  info.observationSpace = env.observationSpace();
  info.actionSpace = env.actionSpace();
  info.numAgents = agents;
  info.rewardTerms = env.rewardTerms();
  return info;
}

}  // namespace dojo::rl::testing
