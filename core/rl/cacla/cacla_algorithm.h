#pragma once
// Continuous Actor-Critic Learning Automaton (van Hasselt & Wiering 2007), an online learner.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/nn/network.h"
#include "core/rl/cacla/cacla_config.h"
#include "core/rl/common/online_algorithm.h"

namespace dojo::rl {

/// CACLA for Box observations and Box actions: a tanh MLP critic learns V by one-step TD, a tanh
/// MLP actor is moved towards the explored action when the TD error is positive. It learns inside
/// observe(), from every transition as it arrives; update() only hands over the statistics of the
/// last log_interval steps, so train.csv gets one row per interval instead of one per step.
class CaclaAlgorithm final : public OnlineAlgorithm {
 public:
  /// A learner for `behaviour` (Box observation and action spaces, else std::invalid_argument)
  /// whose networks and exploration are drawn from `seed`.
  CaclaAlgorithm(const CaclaConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  /// The actor's output plus N(0, σ²) noise per element (Marsaglia polar method), clipped to the Box.
  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  /// The actor's output clipped to the Box; no random draws.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  /// Applies the Live keys; a changed sigma restarts the decay from the new value.
  void setParams(const ParamSet& params) override;
  /// The hyperparameters in effect.
  const ParamSet& params() const override { return m_params; }
  /// train/sigma (current σ) and train/reward_rule (1 while the r(t+1) > r(t) rule is active).
  UpdateStats scheduleValues() const override;
  /// The actor network with the "clip" rule.
  PolicyExport exportPolicy() const override { return {"clip", &m_actor}; }
  /// The actor and the critic, for the divergence guard.
  std::vector<ParameterBlock> parameterBlocks() const override {
    return {networkBlock("actor", m_actor), networkBlock("critic", m_critic)};
  }

  /// The hyperparameters in effect.
  const CaclaConfig& config() const { return m_config; }
  /// The networks (for tests and export).
  nn::Network& actor() { return m_actor; }
  nn::Network& critic() { return m_critic; }
  const nn::Network& actor() const { return m_actor; }
  const nn::Network& critic() const { return m_critic; }
  /// The current exploration standard deviation, in action units.
  double sigma() const { return m_sigma; }
  /// The running average of δ² (Var-CACLA; tracked for every variant, starts at 1).
  double tdVariance() const { return m_tdVariance; }
  /// True while the reward rule r(t+1) > r(t) decides actor updates.
  bool rewardRuleActive() const { return episodes() < m_config.rewardRuleEpisodes; }
  /// Actor updates made for each agent's last transition (0 when the actor was left alone).
  const std::vector<int>& lastActorUpdates() const { return m_actorUpdates; }
  /// Each agent's TD error of the last transition.
  const Eigen::VectorXf& lastTdErrors() const { return m_tdErrors; }

 protected:
  /// Learns from the step act() chose: critic TD update, actor update when the rule says so, and
  /// σ decay for every agent whose episode ended (the base then counts those episodes).
  void learn(const Transition& step, const TrainingProgress& progress) override;
  int logInterval() const override { return m_config.logInterval; }
  /// Adds train/td_variance, sigma, reward_rule, episodes and n_updates as they are now.
  void completeReport(StatReport& report) override;
  /// Writes the sizes, weights, σ, the TD variance, previous rewards and the pending step.
  void saveLearner(core::BinaryWriter& out) const override;
  /// Reads saveLearner() of a learner with the same sizes and agent count; throws InputError otherwise.
  void loadLearner(core::BinaryReader& in) override;
  /// Reads a version 1 state (before the online base), converting its interval sums.
  bool loadUnversioned(core::BinaryReader& in) override;

 private:
  // A saved rule state read into temporaries, committed only once all of it parsed.
  struct RuleState {
    nn::Network actor, critic;
    double sigma = 0.0, tdVariance = 1.0;
    Eigen::VectorXf previousRewards;
    std::vector<std::uint8_t> hasPreviousReward;
    bool pendingStep = false;
    Eigen::MatrixXf stepObservations, stepActions;
  };
  // Refuses a state of other observation/action sizes or agent count.
  void readSizes(core::BinaryReader& in) const;
  // Reads the previous rewards and the pending step, and checks σ and the variance.
  void readMemory(core::BinaryReader& in, RuleState& state) const;
  void commit(RuleState& state);
  // Writes the Box-clipped copy of `raw` into `actions` (resized only on a shape change).
  void clipToBox(const Eigen::MatrixXf& raw, Eigen::MatrixXf& actions) const;
  // Number of actor updates for agent i's transition with TD error δ and reward r.
  int actorUpdatesFor(int agent, float tdError, float reward) const;

  CaclaConfig m_config;
  ParamSet m_params;
  BehaviourInfo m_behaviour;
  int m_observationSize, m_actionSize, m_nAgents;
  Eigen::VectorXf m_actionLow, m_actionHigh;
  nn::Network m_actor, m_critic;

  // Learning state.
  double m_sigma;
  double m_tdVariance = 1.0;
  // Per agent: the reward of its previous step and whether there is one in this episode.
  Eigen::VectorXf m_previousRewards;
  std::vector<std::uint8_t> m_hasPreviousReward;

  // The step between act() and observe(): s_t and the explored, clipped a_t.
  bool m_pendingStep = false;
  Eigen::MatrixXf m_stepObservations, m_stepActions, m_rawActions;

  // Per-step scratch, sized once.
  Eigen::MatrixXf m_nextValues, m_values, m_criticGradient, m_actorGradient, m_predictRaw;
  Eigen::VectorXf m_tdErrors;
  std::vector<int> m_actorUpdates;

  // Statistics: critic loss and δ per transition, actor loss per transition that moved the actor,
  // the share of such transitions, the interval's actor updates, then values as they are now.
  int m_statCriticLoss, m_statTdError, m_statTdVariance, m_statActorLoss, m_statActorFraction, m_statActorUpdates,
      m_statSigma, m_statRewardRule, m_statEpisodes, m_statUpdates;
};

/// Adds the "cacla" entry to the algorithm registry.
void registerCacla(AlgorithmRegistry& registry);

}  // namespace dojo::rl
