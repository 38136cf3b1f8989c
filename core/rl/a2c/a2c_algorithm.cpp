// Advantage actor-critic as described in Belton, "The Limits of Classical Conditioning" (section
// 3.3.3, Algorithm 5, Appendix D), after Mnih et al., "Asynchronous Methods for Deep Reinforcement
// Learning", ICML 2016.
//  1. Actor π = softmax(MLP(s)) and critic V = MLP(s) are separate networks with their own AdamW.
//  2. Every step, per agent: δ = r + γ(1 − terminated)·V(s′) − V(s), with V(s′) from the critic
//     before this step's update (s′ is the final observation where an episode was truncated).
//  3. The critic takes one step per env step on the mean over agents of its loss on δ, |δ| by
//     default (equation 36); the target r + γV(s′) is held fixed.
//  4. δ_t is stored with the step; when the env ends an agent's episode (goal or time limit) the
//     actor takes one step on L = −Σ_t δ_t log π(a_t|s_t) over that episode (equation 37).
//  5. Learning happens in observe(); update() only reports the means over the last log_interval
//     steps (critic loss and δ per step, policy loss and entropy per actor step), so train.csv
//     gets one row per interval.
#include "core/rl/a2c/a2c_algorithm.h"

#include <algorithm>
#include <cmath>

#include "core/env/rng_state_io.h"
#include "core/rl/common/algorithm_entry_helpers.h"

namespace dojo::rl {
namespace {
constexpr int kInitialCapacity = 2048;

SoftmaxNetworkSpec networkSpec(const A2cConfig& config, const BehaviourInfo& behaviour, int outputs) {
  return {.inputs = behaviour.observationSpace.flatSize(),
          .outputs = outputs,
          .hidden = config.netArch,
          .normalization = config.normalization,
          .activation = config.activationFn,
          .learningRate = config.learningRate,
          .weightDecay = config.weightDecay};
}
}  // namespace

A2cAlgorithm::A2cAlgorithm(const A2cConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : m_config(config),
      m_params(core::paramSetOf(config)),
      m_behaviour(behaviour),
      m_rng(seed),
      m_actor(networkSpec(config, behaviour, behaviour.actionSpace.nvec.at(0)), m_rng),
      m_critic(mlpSpecOf(networkSpec(config, behaviour, 1)), m_rng),
      m_criticOptimizer(adamWOf(networkSpec(config, behaviour, 1)), static_cast<int>(m_critic.parameters().size())) {
  const int features = behaviour.observationSpace.flatSize();
  const int agents = behaviour.numAgents;
  m_trajectories.resize(static_cast<std::size_t>(agents));
  for (Trajectory& t : m_trajectories) {
    t.observations.resize(features, kInitialCapacity);
    t.actions.resize(kInitialCapacity);
    t.deltas.resize(kInitialCapacity);
  }
  m_observations.setZero(features, agents);
  m_nextObservations.setZero(features, agents);
  m_rewards.setZero(agents);
  m_notTerminated.setOnes(agents);
  m_ended.assign(static_cast<std::size_t>(agents), 0);
  m_nextValues.setZero(agents);
  m_valueGrad.setZero(1, agents);
}

void A2cAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  // Sample, and remember s and a for the critic and the episode.
  m_actor.sample(observations, m_rng, actions);
  m_observations = observations;
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    Trajectory& t = m_trajectories[static_cast<std::size_t>(i)];
    if (t.length == t.observations.cols()) {
      const Eigen::Index capacity = 2 * t.observations.cols();
      t.observations.conservativeResize(Eigen::NoChange, capacity);
      t.actions.conservativeResize(capacity);
      t.deltas.conservativeResize(capacity);
    }
    t.observations.col(t.length) = observations.col(i);
    t.actions[t.length] = static_cast<int>(actions(0, i));
    t.deltas[t.length] = 0.0f;
    ++t.length;
  }
}

void A2cAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_actor.greedy(observations, actions);
}

bool A2cAlgorithm::estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  // The critic in inference mode.
  values = m_critic.forward(observations, false).row(0).transpose();
  return true;
}

void A2cAlgorithm::observe(const AgentBatch& batch, const TrainingProgress&) {
  // s′ is the final observation of an ended episode, else the current one.
  for (std::size_t i = 0; i < m_ended.size(); ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    const bool ended = batch.terminated[i] || batch.truncated[i];
    m_nextObservations.col(col) = ended ? batch.finalObservations.col(col) : batch.observations.col(col);
    m_rewards[col] = batch.rewards[col];
    m_notTerminated[col] = batch.terminated[i] ? 0.0f : 1.0f;
    m_ended[i] = ended ? 1 : 0;
  }
  learn();
}

void A2cAlgorithm::learn() {
  m_actor.setLearningRate(m_config.learningRate);
  m_criticOptimizer.setLearningRate(m_config.learningRate);
  const auto gamma = static_cast<float>(m_config.gamma);
  const Eigen::Index agents = m_observations.cols();

  // TD errors with V(s′) from the critic as it is before this step.
  m_nextValues = m_critic.forward(m_nextObservations, false).row(0).transpose();
  const Eigen::MatrixXf& values = m_critic.forward(m_observations, true);
  double lossSum = 0.0, deltaSum = 0.0;
  for (Eigen::Index i = 0; i < agents; ++i) {
    const float delta = m_rewards[i] + gamma * m_notTerminated[i] * m_nextValues[i] - values(0, i);
    Trajectory& t = m_trajectories[static_cast<std::size_t>(i)];
    if (t.length > 0) t.deltas[t.length - 1] = delta;
    // ∂loss/∂V(s) for the chosen loss, averaged over agents.
    float grad = 0.0f;
    switch (m_config.valueLoss) {
      case ValueLoss::L1:
        lossSum += std::abs(delta);
        grad = delta > 0.0f ? -1.0f : (delta < 0.0f ? 1.0f : 0.0f);
        break;
      case ValueLoss::Huber:
        lossSum += std::abs(delta) <= 1.0f ? 0.5 * delta * delta : std::abs(delta) - 0.5;
        grad = -std::clamp(delta, -1.0f, 1.0f);
        break;
      case ValueLoss::Mse:
        lossSum += 0.5 * delta * delta;
        grad = -delta;
        break;
    }
    m_valueGrad(0, i) = grad / static_cast<float>(agents);
    deltaSum += delta;
  }

  // One critic step.
  m_critic.zeroGradients();
  m_critic.backward(m_valueGrad);
  m_criticOptimizer.step(m_critic.parameters(), m_critic.gradients());
  ++m_criticUpdates;

  // One actor step per ended episode, on its stored TD errors.
  for (std::size_t i = 0; i < m_trajectories.size(); ++i) {
    Trajectory& t = m_trajectories[i];
    if (!m_ended[i] || t.length == 0) continue;
    m_lastPolicyLoss = m_actor.step(t.observations.leftCols(t.length), t.actions.head(t.length),
                                    t.deltas.head(t.length), m_lastEntropy);
    ++m_actorUpdates;
    ++m_actorUpdatesSinceReport;
    m_policyLossSum += m_lastPolicyLoss;
    m_entropySum += m_lastEntropy;
    t.length = 0;
  }

  // Add this step to the interval's sums.
  m_valueLossSum += lossSum / static_cast<double>(agents);
  m_deltaSum += deltaSum / static_cast<double>(agents);
  ++m_stepsSinceReport;
}

UpdateStats A2cAlgorithm::update(const TrainingProgress&) {
  // Means over the interval; policy loss and entropy over its actor steps (the last ones when it had none).
  const double steps = static_cast<double>(std::max<long long>(1, m_stepsSinceReport));
  const bool actorMoved = m_actorUpdatesSinceReport > 0;
  const double actorSteps = static_cast<double>(std::max<long long>(1, m_actorUpdatesSinceReport));
  UpdateStats stats = {{"train/value_loss", m_valueLossSum / steps},
                       {"train/td_error", m_deltaSum / steps},
                       {"train/policy_loss", actorMoved ? m_policyLossSum / actorSteps : m_lastPolicyLoss},
                       {"train/entropy", actorMoved ? m_entropySum / actorSteps : m_lastEntropy},
                       {"train/n_updates", static_cast<double>(m_criticUpdates)},
                       {"train/actor_updates", static_cast<double>(m_actorUpdates)}};
  // Start the next interval.
  m_stepsSinceReport = 0;
  m_actorUpdatesSinceReport = 0;
  m_valueLossSum = m_deltaSum = m_policyLossSum = m_entropySum = 0.0;
  return stats;
}

std::vector<std::string> A2cAlgorithm::updateStatKeys() const {
  return {"train/value_loss", "train/td_error",  "train/policy_loss",
          "train/entropy",    "train/n_updates", "train/actor_updates"};
}

void A2cAlgorithm::setParams(const ParamSet& params) {
  // Only Live keys change.
  const A2cConfig edited = core::configFrom<A2cConfig>(params);
  m_config.learningRate = edited.learningRate;
  m_config.gamma = edited.gamma;
  m_config.valueLoss = edited.valueLoss;
  m_config.logInterval = edited.logInterval;
  m_params = core::paramSetOf(m_config);
}

void A2cAlgorithm::save(core::BinaryWriter& out) const {
  out.writeString("a2c/2");
  core::writeRngState(out, m_rng);
  m_actor.save(out);
  m_critic.save(out);
  m_criticOptimizer.save(out);
  out.write<std::int64_t>(m_criticUpdates);
  out.write<std::int64_t>(m_actorUpdates);
  out.write<double>(m_lastPolicyLoss);
  out.write<double>(m_lastEntropy);
  out.write<std::int64_t>(m_stepsSinceReport);
  out.write<std::int64_t>(m_actorUpdatesSinceReport);
  out.write<double>(m_valueLossSum);
  out.write<double>(m_deltaSum);
  out.write<double>(m_policyLossSum);
  out.write<double>(m_entropySum);
  out.writeMatrix(m_observations);
  out.writeMatrix(m_nextObservations);
  out.writeMatrix(m_rewards);
  out.writeMatrix(m_notTerminated);
  out.writeVector(m_ended);
  for (const Trajectory& t : m_trajectories) {
    out.write<std::int32_t>(t.length);
    out.writeMatrix(Eigen::MatrixXf(t.observations.leftCols(t.length)));
    out.writeMatrix(Eigen::VectorXi(t.actions.head(t.length)));
    out.writeMatrix(Eigen::VectorXf(t.deltas.head(t.length)));
  }
}

void A2cAlgorithm::load(core::BinaryReader& in) {
  if (in.readString() != "a2c/2") in.corrupt("not an A2C learner state");
  core::Rng rng;
  core::readRngState(in, rng);
  m_actor.load(in);
  m_critic.load(in);
  m_criticOptimizer.load(in);
  const auto criticUpdates = in.read<std::int64_t>();
  const auto actorUpdates = in.read<std::int64_t>();
  const double policyLoss = in.read<double>();
  const double entropy = in.read<double>();
  const auto stepsSinceReport = in.read<std::int64_t>();
  const auto actorUpdatesSinceReport = in.read<std::int64_t>();
  const double valueLossSum = in.read<double>();
  const double deltaSum = in.read<double>();
  const double policyLossSum = in.read<double>();
  const double entropySum = in.read<double>();
  const Eigen::Index features = m_observations.rows(), agents = m_observations.cols();
  Eigen::MatrixXf observations = in.readMatrix<Eigen::MatrixXf>(features, agents);
  Eigen::MatrixXf nextObservations = in.readMatrix<Eigen::MatrixXf>(features, agents);
  Eigen::VectorXf rewards = in.readMatrix<Eigen::VectorXf>(agents, 1);
  Eigen::VectorXf notTerminated = in.readMatrix<Eigen::VectorXf>(agents, 1);
  std::vector<std::uint8_t> ended = in.readVector<std::uint8_t>(static_cast<std::uint64_t>(agents));
  if (criticUpdates < 0 || actorUpdates < 0 || stepsSinceReport < 0 || actorUpdatesSinceReport < 0 ||
      ended.size() != m_ended.size())
    in.corrupt("A2C counters");
  const int actionCount = m_behaviour.actionSpace.nvec.at(0);
  for (Trajectory& t : m_trajectories) {
    const auto length = in.read<std::int32_t>();
    if (length < 0) in.corrupt("A2C trajectory");
    const Eigen::MatrixXf obs = in.readMatrix<Eigen::MatrixXf>(features, length);
    const Eigen::VectorXi actions = in.readMatrix<Eigen::VectorXi>(length, 1);
    const Eigen::VectorXf deltas = in.readMatrix<Eigen::VectorXf>(length, 1);
    if (length > 0 && (actions.minCoeff() < 0 || actions.maxCoeff() >= actionCount)) in.corrupt("A2C actions");
    const Eigen::Index capacity = std::max<Eigen::Index>(kInitialCapacity, length);
    t.observations.resize(features, capacity);
    t.actions.resize(capacity);
    t.deltas.resize(capacity);
    t.observations.leftCols(length) = obs;
    t.actions.head(length) = actions;
    t.deltas.head(length) = deltas;
    t.length = length;
  }
  m_rng = rng;
  m_criticUpdates = criticUpdates;
  m_actorUpdates = actorUpdates;
  m_lastPolicyLoss = policyLoss;
  m_lastEntropy = entropy;
  m_stepsSinceReport = stepsSinceReport;
  m_actorUpdatesSinceReport = actorUpdatesSinceReport;
  m_valueLossSum = valueLossSum;
  m_deltaSum = deltaSum;
  m_policyLossSum = policyLossSum;
  m_entropySum = entropySum;
  m_observations = observations;
  m_nextObservations = nextObservations;
  m_rewards = rewards;
  m_notTerminated = notTerminated;
  m_ended = ended;
}

void registerA2c(AlgorithmRegistry& registry) {
  registry.add({
      .id = "a2c",
      .displayName = "A2C (online critic)",
      .description = "Advantage actor-critic with a critic updated every step on the TD error and a softmax actor "
                     "updated per episode with the TD errors as advantages (the maze experiment's A2C).",
      .paramSpecs = [] { return core::paramSpecsOf<A2cConfig>(); },
      .supports = boxObservationDiscreteAction,
      .create = createFromConfig<A2cAlgorithm, A2cConfig>(),
  });
}

}  // namespace dojo::rl
