#pragma once
// The associative search element (ASE) — a reward-modulated Hebbian learner with Oja's
// normalization — optionally driven by an adaptive critic element (ACE). Discrete action spaces.

#include <cstdint>
#include <vector>

#include "core/params/param_binding.h"
#include "core/rl/common/online_algorithm.h"

namespace dojo::rl {

/// What the chosen neuron's eligibility trace accumulates.
enum class AseTraceRule {
  Oja,    ///< y_a·x − y_a²·W_a (the paper's equation 27)
  Action  ///< x alone, the one-hot action times the input (the original code)
};

/// ASE / ASE-ACE hyperparameters; the defaults are the maze experiment's tuned values.
struct AseConfig {
  /// α, the Hebbian learning rate of the ASE and the ACE (learning_rate, > 0).
  double learningRate = 0.001;
  /// δ, decay of the ASE's eligibility trace per step (eligibility_decay, in [0, 1)).
  double eligibilityDecay = 0.9;
  /// σ, standard deviation of the Gaussian noise added to every output neuron (noise_std, ≥ 0).
  double noiseStd = 0.5;
  /// Drive the ASE with the ACE's internal reward r̂ instead of the env's reward (adaptive_critic).
  bool adaptiveCritic = false;
  /// γ, discount of the ACE's temporal difference (gamma, in [0, 1]).
  double gamma = 0.99;
  /// λ, decay of the ACE's input trace x̄ per step (input_trace_decay, in [0, 1)).
  double inputTraceDecay = 0.7;
  /// Standard deviation of the normal initial weights (weight_init_std, ≥ 0; the paper says only "randomly").
  double weightInitStd = 0.01;
  /// The eligibility rule (trace_rule).
  AseTraceRule traceRule = AseTraceRule::Oja;
  /// Probability of a uniformly random action instead of the argmax (random_action_prob, in [0, 1];
  /// the original code uses 0.05).
  double randomActionProb = 0.0;
  /// Feed 2·x − 1 instead of x, so 0/1 inputs become ±1 as in the original code (bipolar_inputs).
  bool bipolarInputs = false;
  /// Env steps (observe() calls) summarized in one train.csv row; learning still happens every step
  /// (log_interval, ≥ 1).
  int logInterval = 100;

  template <class Binder>
  void describe(Binder& b);
};

/// One linear layer of action neurons, y = W·x + ξ, acting by argmax y. The chosen neuron's
/// eligibility trace accumulates y·x − y²·W (Oja); W moves by α·R·e. With the adaptive critic,
/// r = W_ACE·x estimates value, and R is replaced by r̂ = R + γ·r(t+1) − r(t). Learning happens in
/// observe(); update() reports the means of the last log_interval steps.
class AseAlgorithm final : public OnlineAlgorithm {
 public:
  /// Draws the initial weights for a Discrete-action behaviour; `seed` drives them and the noise.
  AseAlgorithm(const AseConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  /// argmax W·x without noise.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  /// With the adaptive critic: the ACE's r = W_ACE·x per column; without it there is no estimate.
  bool estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) override;

  /// W_ASE (actions × inputs).
  const Eigen::MatrixXf& weights() const { return m_weights; }
  Eigen::MatrixXf& weights() { return m_weights; }
  /// W_ACE (1 × inputs).
  const Eigen::RowVectorXf& criticWeights() const { return m_criticWeights; }
  Eigen::RowVectorXf& criticWeights() { return m_criticWeights; }
  /// Agent i's eligibility trace (actions × inputs).
  const Eigen::MatrixXf& eligibility(int agent) const { return m_eligibility[static_cast<std::size_t>(agent)]; }
  /// Agent i's input trace x̄.
  const Eigen::VectorXf& inputTrace(int agent) const { return m_inputTraces[static_cast<std::size_t>(agent)]; }

 protected:
  /// The trace, critic and weight updates of the observed step.
  void learn(const Transition& step, const TrainingProgress& progress) override;
  int logInterval() const override { return m_config.logInterval; }
  void completeReport(StatReport& report) override;
  void saveLearner(core::BinaryWriter& out) const override;
  void loadLearner(core::BinaryReader& in) override;

 private:
  /// The inputs the elements see: the observations, or 2x − 1 with bipolar_inputs.
  void encode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& inputs) const;

  AseConfig m_config;
  ParamSet m_params;
  int m_actionCount;
  Eigen::MatrixXf m_weights;
  Eigen::RowVectorXf m_criticWeights;
  std::vector<Eigen::MatrixXf> m_eligibility;
  std::vector<Eigen::VectorXf> m_inputTraces;

  // The pending step: x(t), the chosen neuron and its output; x(t+1) as the elements see it.
  Eigen::MatrixXf m_outputs;  // y (actions × agents)
  Eigen::MatrixXf m_observations;
  Eigen::MatrixXf m_nextInputs;
  Eigen::VectorXi m_actions;
  Eigen::VectorXf m_chosenOutputs;
  // Statistics: reinforcement and value per step (means over agents), weight norm, steps.
  int m_statReinforcement, m_statValue, m_statWeightNorm, m_statUpdates;
};

/// Registers "ase" (env reward) and "ase_ace" (the same learner with adaptive_critic on).
void registerAse(AlgorithmRegistry& registry);

template <class Binder>
void AseConfig::describe(Binder& b) {
  using core::ApplyWhen;
  b.field(learningRate, {.key = "learning_rate",
                         .label = "Learning rate α",
                         .help = "Hebbian learning rate of the ASE weights (and of the ACE weights).",
                         .min = 0.0,
                         .max = 10.0,
                         .logScale = true,
                         .group = "Learning",
                         .when = ApplyWhen::Live});
  b.field(eligibilityDecay, {.key = "eligibility_decay",
                             .label = "Eligibility trace δ",
                             .help = "Per-step decay of the ASE's eligibility trace.",
                             .min = 0.0,
                             .max = 0.9999,
                             .group = "Learning",
                             .when = ApplyWhen::Live});
  b.field(noiseStd, {.key = "noise_std",
                     .label = "Neural noise σ",
                     .help = "Standard deviation of the Gaussian noise added to each action neuron's output.",
                     .min = 0.0,
                     .max = 100.0,
                     .group = "Exploration",
                     .when = ApplyWhen::Live});
  b.field(adaptiveCritic, {.key = "adaptive_critic",
                           .label = "Adaptive critic (ACE)",
                           .help = "Drive the ASE with the ACE's internal reward R + γ·r(t+1) − r(t) instead of R.",
                           .group = "Critic"});
  b.field(gamma, {.key = "gamma",
                  .label = "Discount γ",
                  .help = "Discount of the ACE's temporal difference.",
                  .min = 0.0,
                  .max = 1.0,
                  .group = "Critic",
                  .when = ApplyWhen::Live});
  b.field(inputTraceDecay, {.key = "input_trace_decay",
                            .label = "Input trace λ",
                            .help = "Per-step decay of the ACE's running average of the input.",
                            .min = 0.0,
                            .max = 0.9999,
                            .group = "Critic",
                            .when = ApplyWhen::Live});
  b.field(weightInitStd, {.key = "weight_init_std",
                          .label = "Initial weight σ",
                          .help = "Standard deviation of the normally distributed initial weights.",
                          .min = 0.0,
                          .max = 10.0,
                          .group = "Learning"});
  b.enumField(traceRule,
              {.key = "trace_rule",
               .label = "Trace rule",
               .help = "oja: the chosen neuron's trace gains y·x − y²·W (the paper); action: it gains x "
                       "(the original code's one-hot action outer product).",
               .group = "Learning"},
              {{"oja", AseTraceRule::Oja}, {"action", AseTraceRule::Action}});
  b.field(randomActionProb, {.key = "random_action_prob",
                             .label = "Random action probability",
                             .help = "Probability of a uniformly random action instead of the argmax of the outputs.",
                             .min = 0.0,
                             .max = 1.0,
                             .group = "Exploration",
                             .when = ApplyWhen::Live});
  b.field(bipolarInputs, {.key = "bipolar_inputs",
                          .label = "Bipolar inputs",
                          .help = "Map each input x to 2x − 1 (0/1 readings become ±1) before both elements.",
                          .group = "Learning"});
  describeLogInterval(b, logInterval);
}

}  // namespace dojo::rl
