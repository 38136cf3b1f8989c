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
//  5. Learning happens in observe() (the online base); update() only reports the means over the
//     last log_interval steps (critic loss and δ per step, policy loss and entropy per actor step),
//     so train.csv gets one row per interval.
#include "core/rl/a2c/a2c_algorithm.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/rl/common/algorithm_entry_helpers.h"

namespace dojo::rl {
namespace {
constexpr std::uint32_t kA2cStateVersion = 3;  // 3: the online base's header, counters and StatReport

SoftmaxNetworkSpec networkSpec(const A2cConfig& config, const BehaviourInfo& behaviour, int outputs) {
  return config.networkSpec(behaviour.observationSpace, outputs);
}
}  // namespace

A2cAlgorithm::A2cAlgorithm(const A2cConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OnlineAlgorithm(behaviour, seed, "a2c", kA2cStateVersion),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_actor(networkSpec(config, behaviour, behaviour.actionSpace.nvec.at(0)), rng()),
      m_critic(makeSoftmaxNetwork(networkSpec(config, behaviour, 1), rng())),
      m_criticOptimizer(adamWOf(networkSpec(config, behaviour, 1)), static_cast<int>(m_critic.parameters().size())),
      m_episodes(behaviour.numAgents, behaviour.observationSpace.flatSize(), behaviour.actionSpace.nvec.at(0)) {
  m_observations.setZero(behaviour.observationSpace.flatSize(), behaviour.numAgents);
  m_nextValues.setZero(behaviour.numAgents);
  m_valueGrad.setZero(1, behaviour.numAgents);
  // Means over the interval's steps; the actor's over its steps, or the last ones when it had none.
  m_statValueLoss = report().declare("train/value_loss");
  m_statTdError = report().declare("train/td_error");
  m_statPolicyLoss = report().declare("train/policy_loss", StatReduction::MeanOrLast);
  m_statEntropy = report().declare("train/entropy", StatReduction::MeanOrLast);
  m_statUpdates = report().declare("train/n_updates", StatReduction::Last);
  m_statActorUpdates = report().declare("train/actor_updates", StatReduction::Last);
}

void A2cAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  // Sample, and remember s and a for the critic and the episode.
  m_actor.sample(observations, rng(), actions);
  m_observations = observations;
  for (Eigen::Index i = 0; i < observations.cols(); ++i)
    m_episodes.append(static_cast<int>(i), observations, static_cast<int>(actions(0, i)));
}

void A2cAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_actor.greedy(observations, actions);
}

bool A2cAlgorithm::estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  // The critic in inference mode.
  values = m_critic.forward(observations, false).row(0).transpose();
  return true;
}

void A2cAlgorithm::learn(const Transition& step, const TrainingProgress&) {
  m_actor.setLearningRate(m_config.learningRate);
  m_criticOptimizer.setLearningRate(m_config.learningRate);
  const auto gamma = static_cast<float>(m_config.gamma);
  const Eigen::Index agents = m_observations.cols();

  // TD errors with V(s′) from the critic as it is before this step.
  m_nextValues = m_critic.forward(step.nextObservations, false).row(0).transpose();
  const Eigen::MatrixXf& values = m_critic.forward(m_observations, true);
  double lossSum = 0.0, deltaSum = 0.0;
  for (Eigen::Index i = 0; i < agents; ++i) {
    const float notTerminated = step.terminated[static_cast<std::size_t>(i)] ? 0.0f : 1.0f;
    const float delta = step.rewards[i] + gamma * notTerminated * m_nextValues[i] - values(0, i);
    if (m_episodes.length(static_cast<int>(i)) > 0) m_episodes.lastValue(static_cast<int>(i)) = delta;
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

  // One actor step per ended episode, on its stored TD errors.
  for (int i = 0; i < static_cast<int>(agents); ++i) {
    const int length = m_episodes.length(i);
    if (!step.ended[static_cast<std::size_t>(i)] || length == 0) continue;
    double entropy = 0.0;
    const double policyLoss =
        m_actor.step(m_episodes.observations(i), m_episodes.actions(i), m_episodes.values(i), entropy);
    ++m_actorUpdates;
    report().add(m_statPolicyLoss, policyLoss);
    report().add(m_statEntropy, entropy);
    m_episodes.clear(i);
  }

  // This step's means over agents.
  report().add(m_statValueLoss, lossSum / static_cast<double>(agents));
  report().add(m_statTdError, deltaSum / static_cast<double>(agents));
}

void A2cAlgorithm::completeReport(StatReport& report) {
  // Critic steps are env steps.
  report.add(m_statUpdates, static_cast<double>(steps()));
  report.add(m_statActorUpdates, static_cast<double>(m_actorUpdates));
}

void A2cAlgorithm::setParams(const ParamSet& params) {
  // The Live keys change; the rule reads them from m_config on every step.
  core::applyLiveEdits(m_config, params);
  m_params = core::paramSetOf(m_config);
}

void A2cAlgorithm::saveLearner(core::BinaryWriter& out) const {
  m_actor.save(out);
  m_critic.save(out);
  m_criticOptimizer.save(out);
  out.write<std::int64_t>(m_actorUpdates);
  out.writeMatrix(m_observations);
  m_episodes.save(out);
}

void A2cAlgorithm::loadLearner(core::BinaryReader& in) {
  m_actor.load(in);
  m_critic.load(in);
  m_criticOptimizer.load(in);
  const auto actorUpdates = in.read<std::int64_t>();
  if (actorUpdates < 0) in.corrupt("A2C counters");
  Eigen::MatrixXf observations = in.readMatrix<Eigen::MatrixXf>(m_observations.rows(), m_observations.cols());
  m_episodes.load(in, "A2C");
  m_actorUpdates = actorUpdates;
  m_observations = std::move(observations);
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
