// Associative search element and adaptive critic element: Barto, Sutton & Anderson, "Neuronlike
// adaptive elements that can solve difficult learning control problems", IEEE SMC 1983, in the
// form of Belton, "The Limits of Classical Conditioning" (section 3.2, equations 24-32,
// Algorithms 1-2, Appendix D), with Oja's normalization (Oja 1982).
//  1. y(t) = W·x(t) + ξ, ξ ~ N(0, σ²) per neuron; a(t) = argmax y(t) (eqs. 24-25). No bias.
//  2. Trace (eq. 27): every agent's e decays by δ; only the chosen neuron's row a gets the new
//     term (1 − δ)(y_a·x − y_a²·W_a) ("only the neuron whose action is chosen has its eligibility
//     trace updated"). The paper writes the masked vector form; we read it as decay-all.
//  3. W ← W + α·R(t)·e, with the trace already updated for step t (Algorithm 1 updates the trace
//     before the weights, so the action that earned R is credited).
//  4. ACE (eqs. 28-31): r(t) = W_ACE·x(t), r(t+1) = W_ACE·x(t+1) from the same weights (0 after a
//     terminal step), r̂ = R + γ·r(t+1) − r(t). The input trace x̄ ← λ·x̄ + (1 − λ)·x(t) is updated
//     first, so it includes the input being evaluated (Barto et al.'s timing).
//  5. ACE update (eq. 29): W_ACE ← W_ACE + α(r̂·x̄ − y²·W_ACE) where, for the critic neuron, Oja's
//     y is its own output r(t) (eq. 29's y²; the ASE's y would not match W_ACE's shape).
//  6. The ASE then uses r̂ in place of R (eq. 32, which the paper labels ΔW_ACE but means ΔW_ASE).
//  7. After a terminal step (a goal reach; the robot is moved back to a start) the agent's traces
//     are cleared. The same α drives both elements, as in the paper.
//  8. Options for the original code's variant (off by default): trace_rule = action (the trace
//     gains x for the chosen neuron, no Oja term), random_action_prob (ε-random actions) and
//     bipolar_inputs (x → 2x − 1).
//  9. Learning happens in observe() (the online base); update() only reports the means over the last log_interval
//     steps, so train.csv gets one row per interval.
#include "core/rl/ase/ase_algorithm.h"

#include <algorithm>
#include <cmath>

#include "core/rl/common/algorithm_entry_helpers.h"

namespace dojo::rl {
namespace {
constexpr std::uint32_t kAseStateVersion = 3;  // 3: the online base's header, counters and StatReport
}

AseAlgorithm::AseAlgorithm(const AseConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OnlineAlgorithm(behaviour, seed, "ase", kAseStateVersion),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_actionCount(behaviour.actionSpace.nvec.at(0)) {
  const int inputs = behaviour.observationSpace.flatSize();
  const int agents = behaviour.numAgents;
  // Random initial weights (ASE first, then ACE, from the learner's stream).
  m_weights.resize(m_actionCount, inputs);
  for (Eigen::Index k = 0; k < m_weights.size(); ++k)
    m_weights.data()[k] = static_cast<float>(rng().normal(0.0, config.weightInitStd));
  m_criticWeights.resize(inputs);
  for (Eigen::Index k = 0; k < inputs; ++k)
    m_criticWeights[k] = static_cast<float>(rng().normal(0.0, config.weightInitStd));
  m_eligibility.assign(static_cast<std::size_t>(agents), Eigen::MatrixXf::Zero(m_actionCount, inputs));
  m_inputTraces.assign(static_cast<std::size_t>(agents), Eigen::VectorXf::Zero(inputs));
  m_outputs.setZero(m_actionCount, agents);
  m_observations.setZero(inputs, agents);
  m_nextInputs.setZero(inputs, agents);
  m_actions.setZero(agents);
  m_chosenOutputs.setZero(agents);
  // Means over the interval's steps; the weight norm and step count as they are at the report.
  m_statReinforcement = report().declare("train/reinforcement");
  m_statValue = report().declare("train/value");
  m_statWeightNorm = report().declare("train/weight_norm", StatReduction::Last);
  m_statUpdates = report().declare("train/n_updates", StatReduction::Last);
}

void AseAlgorithm::encode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& inputs) const {
  if (m_config.bipolarInputs)
    inputs = (2.0f * observations.array() - 1.0f).matrix();
  else
    inputs = observations;
}

void AseAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  // Noisy outputs, argmax action (or an ε-random one); remember x, a and y_a for the trace.
  encode(observations, m_observations);
  m_outputs.noalias() = m_weights * m_observations;
  actions.resize(1, observations.cols());
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    for (int k = 0; k < m_actionCount; ++k) m_outputs(k, i) += static_cast<float>(m_config.noiseStd * rng().normal());
    Eigen::Index best = 0;
    m_outputs.col(i).maxCoeff(&best);
    if (m_config.randomActionProb > 0.0 && rng().uniform() < m_config.randomActionProb)
      best = static_cast<Eigen::Index>(rng().integer(static_cast<std::uint64_t>(m_actionCount)));
    actions(0, i) = static_cast<float>(best);
    m_actions[i] = static_cast<int>(best);
    m_chosenOutputs[i] = m_outputs(best, i);
  }
}

void AseAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  Eigen::MatrixXf inputs;
  encode(observations, inputs);
  actions.resize(1, observations.cols());
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    Eigen::Index best = 0;
    (m_weights * inputs.col(i)).maxCoeff(&best);
    actions(0, i) = static_cast<float>(best);
  }
}

bool AseAlgorithm::estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  // Only the ACE estimates value: r = W_ACE·x on the inputs the elements see.
  if (!m_config.adaptiveCritic) return false;
  Eigen::MatrixXf inputs;
  encode(observations, inputs);
  values = (m_criticWeights * inputs).transpose();
  return true;
}

void AseAlgorithm::learn(const Transition& step, const TrainingProgress&) {
  // x(t+1) as the elements see it.
  encode(step.nextObservations, m_nextInputs);
  const auto alpha = static_cast<float>(m_config.learningRate);
  const auto delta = static_cast<float>(m_config.eligibilityDecay);
  const auto lambda = static_cast<float>(m_config.inputTraceDecay);
  const auto gamma = static_cast<float>(m_config.gamma);
  double reinforcementSum = 0.0, valueSum = 0.0;
  for (std::size_t i = 0; i < m_eligibility.size(); ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    const auto x = m_observations.col(col);
    const int a = m_actions[col];
    const float y = m_chosenOutputs[col];

    // Eligibility: decay everywhere, Hebbian term with Oja's normalization on the chosen row.
    Eigen::MatrixXf& e = m_eligibility[i];
    e *= delta;
    if (m_config.traceRule == AseTraceRule::Oja)
      e.row(a).noalias() += (1.0f - delta) * (y * x.transpose() - (y * y) * m_weights.row(a));
    else
      e.row(a).noalias() += (1.0f - delta) * x.transpose();

    // Reinforcement: the env's reward, or the critic's temporal difference.
    float reinforcement = step.rewards[col];
    if (m_config.adaptiveCritic) {
      const float value = m_criticWeights.dot(x);
      const float nextValue = step.terminated[i] ? 0.0f : m_criticWeights.dot(m_nextInputs.col(col));
      Eigen::VectorXf& trace = m_inputTraces[i];
      trace = lambda * trace + (1.0f - lambda) * x;
      reinforcement = step.rewards[col] + gamma * nextValue - value;
      m_criticWeights += alpha * (reinforcement * trace.transpose() - (value * value) * m_criticWeights);
      valueSum += value;
    }

    // ΔW = α·R·e (nothing to do without reinforcement).
    if (reinforcement != 0.0f) m_weights.noalias() += (alpha * reinforcement) * e;
    reinforcementSum += reinforcement;

    // A goal reach moves the robot: the traces start over.
    if (step.terminated[i]) {
      e.setZero();
      m_inputTraces[i].setZero();
    }
  }
  // This step's means over agents.
  const double agents = static_cast<double>(m_eligibility.size());
  report().add(m_statReinforcement, reinforcementSum / agents);
  report().add(m_statValue, valueSum / agents);
}

void AseAlgorithm::completeReport(StatReport& report) {
  report.add(m_statWeightNorm, static_cast<double>(m_weights.norm()));
  report.add(m_statUpdates, static_cast<double>(steps()));
}

void AseAlgorithm::setParams(const ParamSet& params) {
  // The Live keys change; the rule reads them from m_config on every step.
  core::applyLiveEdits(m_config, params);
  m_params = core::paramSetOf(m_config);
}

void AseAlgorithm::saveLearner(core::BinaryWriter& out) const {
  out.writeMatrix(m_weights);
  out.writeMatrix(m_criticWeights);
  for (const auto& e : m_eligibility) out.writeMatrix(e);
  for (const auto& trace : m_inputTraces) out.writeMatrix(trace);
  out.writeMatrix(m_outputs);
  out.writeMatrix(m_observations);
  out.writeMatrix(m_actions);
  out.writeMatrix(m_chosenOutputs);
}

void AseAlgorithm::loadLearner(core::BinaryReader& in) {
  const Eigen::Index inputs = m_weights.cols(), agents = m_observations.cols();
  Eigen::MatrixXf weights = in.readMatrix<Eigen::MatrixXf>(m_actionCount, inputs);
  Eigen::RowVectorXf criticWeights = in.readMatrix<Eigen::RowVectorXf>(1, inputs);
  std::vector<Eigen::MatrixXf> eligibility;
  for (std::size_t i = 0; i < m_eligibility.size(); ++i)
    eligibility.push_back(in.readMatrix<Eigen::MatrixXf>(m_actionCount, inputs));
  std::vector<Eigen::VectorXf> traces;
  for (std::size_t i = 0; i < m_inputTraces.size(); ++i) traces.push_back(in.readMatrix<Eigen::VectorXf>(inputs, 1));
  Eigen::MatrixXf outputs = in.readMatrix<Eigen::MatrixXf>(m_actionCount, agents);
  Eigen::MatrixXf observations = in.readMatrix<Eigen::MatrixXf>(inputs, agents);
  Eigen::VectorXi actions = in.readMatrix<Eigen::VectorXi>(agents, 1);
  Eigen::VectorXf chosen = in.readMatrix<Eigen::VectorXf>(agents, 1);
  if (agents > 0 && (actions.minCoeff() < 0 || actions.maxCoeff() >= m_actionCount)) in.corrupt("ASE actions");
  if (!weights.allFinite() || !criticWeights.allFinite()) in.corrupt("ASE weights");
  m_weights = std::move(weights);
  m_criticWeights = std::move(criticWeights);
  m_eligibility = std::move(eligibility);
  m_inputTraces = std::move(traces);
  m_outputs = std::move(outputs);
  m_observations = std::move(observations);
  m_actions = std::move(actions);
  m_chosenOutputs = std::move(chosen);
}

void registerAse(AlgorithmRegistry& registry) {
  const auto supports = boxObservationDiscreteAction;
  const auto create = createFromConfig<AseAlgorithm, AseConfig>();
  registry.add({.id = "ase",
                .displayName = "ASE (Hebbian)",
                .description =
                    "Associative search element: reward-modulated Hebbian learning with an eligibility trace "
                    "and Oja's normalization, acting by argmax of noisy outputs (Barto et al. 1983).",
                .paramSpecs = [] { return core::paramSpecsOf<AseConfig>(); },
                .supports = supports,
                .create = create});
  registry.add({.id = "ase_ace",
                .displayName = "ASE-ACE (Hebbian actor-critic)",
                .description = "The ASE driven by an adaptive critic element's temporal-difference internal reward, "
                               "with an input trace and Oja's normalization (Barto et al. 1983).",
                .paramSpecs = [] { return core::paramSpecsOf<AseConfig>(AseConfig{.adaptiveCritic = true}); },
                .supports = supports,
                .create = create});
}

}  // namespace dojo::rl
