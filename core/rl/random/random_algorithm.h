#pragma once
// Control learners that learn nothing: uniformly random actions, and random actions that never
// walk into a wall (the maze experiment's two controls).

#include <cstdint>
#include <vector>

#include "core/base/rng.h"
#include "core/params/param_binding.h"
#include "core/rl/common/algorithm.h"

namespace dojo::rl {

/// `random` has no hyperparameters; this empty config gives it an (empty) ParamSet.
struct RandomConfig {
  template <class Binder>
  void describe(Binder&) {}
};

/// Wall-aware random control settings.
struct RandomWallAwareConfig {
  /// For each action, the observation element that is 1 when the action is blocked; the default
  /// matches the maze's layout (up, down, left, right → neighbours 1, 6, 3, 4 of frame 0) (blocked_index).
  std::vector<int> blockedIndex = {1, 6, 3, 4};
  /// An element at or above this value means blocked (blocked_threshold).
  double blockedThreshold = 0.5;

  template <class Binder>
  void describe(Binder& b) {
    b.field(blockedIndex, {.key = "blocked_index",
                           .label = "Blocked-flag index",
                           .help = "Per action, the observation element that is 1 when that action walks into a "
                                   "wall (maze: [1, 6, 3, 4]).",
                           .min = 0,
                           .max = 1e6,
                           .group = "Heuristic"});
    b.field(blockedThreshold, {.key = "blocked_threshold",
                               .label = "Blocked threshold",
                               .help = "An observation element at or above this value marks its action as blocked.",
                               .min = -1e9,
                               .max = 1e9,
                               .group = "Heuristic",
                               .when = core::ApplyWhen::Live});
  }
};

/// Uniformly random actions from the action space; never updates.
class RandomAlgorithm final : public Algorithm {
 public:
  /// Draws from `behaviour`'s action space with a stream seeded by `seed`.
  RandomAlgorithm(const BehaviourInfo& behaviour, std::uint64_t seed);
  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  /// Same as act() but from a separate stream, so evaluation leaves act()'s stream untouched.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void observe(const AgentBatch&, const TrainingProgress&) override {}
  bool wantsUpdate() const override { return false; }
  UpdateStats update(const TrainingProgress&) override { return {}; }
  std::vector<std::string> updateStatKeys() const override { return {}; }
  void setParams(const ParamSet&) override {}
  const ParamSet& params() const override { return m_params; }
  void save(core::BinaryWriter& out) const override;
  void load(core::BinaryReader& in) override;

 private:
  void draw(core::Rng& rng, int agents, Eigen::MatrixXf& actions) const;
  core::Space m_actionSpace;
  ParamSet m_params;
  core::Rng m_rng;
  core::Rng m_evalRng;
};

/// Uniformly random among the Discrete actions whose blocked flag in the current observation is
/// off (uniform over all actions when every one is blocked); never updates.
class RandomWallAwareAlgorithm final : public Algorithm {
 public:
  /// Throws core::InputError when blocked_index does not have one in-range index per action.
  RandomWallAwareAlgorithm(const RandomWallAwareConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);
  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void observe(const AgentBatch&, const TrainingProgress&) override {}
  bool wantsUpdate() const override { return false; }
  UpdateStats update(const TrainingProgress&) override { return {}; }
  std::vector<std::string> updateStatKeys() const override { return {}; }
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  void save(core::BinaryWriter& out) const override;
  void load(core::BinaryReader& in) override;

 private:
  void draw(core::Rng& rng, const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions);
  RandomWallAwareConfig m_config;
  ParamSet m_params;
  core::Rng m_rng;
  core::Rng m_evalRng;
  std::vector<int> m_open;  // free actions of the current agent
};

/// Registers "random" and "random_wall_aware".
void registerRandom(AlgorithmRegistry& registry);

}  // namespace dojo::rl
