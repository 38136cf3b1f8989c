// Continuous Actor-Critic Learning Automaton.
// van Hasselt & Wiering (2007), "Reinforcement Learning in Continuous Action Spaces", IEEE ADPRL;
// van Hasselt (2012), "Reinforcement Learning in Continuous State and Action Spaces"; with the
// reward-rule modification of the bimanual-grasping thesis this project reproduces (see README.md).
//  1. Actor and critic are MLPs with one hidden layer of hidden_units tanh units and a tanh output
//     (PyTorch's default uniform initialization); the actor's output is the action.
//  2. Exploration: a = Ac(s) + σ·ε per element, ε standard normal from the learner's Rng (Marsaglia
//     polar method), then clipped to the Box bounds. The clipped a is what the env performs and what
//     the actor is moved towards.
//  3. TD error δ = r + γ·V(s′) − V(s), with V(s′) = 0 where the episode terminated; where it was
//     truncated (time limit), V is taken at the final observation (bootstrap), since s′ is not terminal.
//  4. Critic: one plain SGD step of rate α on ½·(r + γ·V(s′) − V(s))², the target held fixed:
//     θ ← θ + α·δ·∇θ V(s).
//  5. Actor: one plain SGD step of rate β on ½·‖Ac(s) − a‖², i.e. ψ ← ψ + β·(a − Ac(s))·∇ψ Ac(s),
//     when δ > 0. During the first reward_rule_episodes episodes the condition is r(t+1) > r(t)
//     instead; each agent keeps its own previous reward, and an episode's first step (which has no
//     previous reward) leaves the actor alone under that rule.
//  6. Var-CACLA: var ← (1 − var_beta)·var + var_beta·δ² on every transition (var starts at 1); when
//     δ > 0 the actor step is repeated ⌈δ / √var⌉ times (at most max_actor_updates), each on a fresh
//     forward pass. The reward rule always makes a single step.
//  7. Several agents learn from one batch per step: δ of all agents comes from the weights before the
//     step, and their gradients are summed into one SGD step (rate α or β per transition), which is
//     the thesis's single-agent rule when there is one agent.
//  8. σ ← max(σ·sigma_decay, sigma_min) after every finished episode of any agent; episodes are counted
//     over all agents and decide when the reward rule ends. The transition that ends an episode still
//     belongs to it.
//  9. Learning happens in observe() (the online base); update() only reports the mean statistics of the last
//  log_interval
//     steps (one train.csv row), so the online rule does not flood the log.
#include "core/rl/cacla/cacla_algorithm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/env/rng_state_io.h"
#include "core/rl/common/algorithm_entry_helpers.h"

namespace dojo::rl {

namespace {

constexpr std::uint32_t kCaclaStateVersion = 2;  // 2: the online base's header, counters and StatReport

nn::MlpSpec mlpOf(int inputs, int hidden, int outputs) {
  nn::MlpSpec spec;
  spec.inputSize = inputs;
  spec.hidden = {hidden};
  spec.outputSize = outputs;
  spec.activation = nn::Activation::Tanh;
  spec.outputActivation = nn::Activation::Tanh;
  spec.init = nn::Init::TorchDefault;
  return spec;
}

const BehaviourInfo& requireBoxSpaces(const BehaviourInfo& behaviour) {
  if (behaviour.observationSpace.kind != core::Space::Kind::Box || behaviour.actionSpace.kind != core::Space::Kind::Box)
    throw std::invalid_argument("CACLA needs Box observation and action spaces");
  if (behaviour.numAgents < 1) throw std::invalid_argument("CACLA needs at least one agent");
  return behaviour;
}

}  // namespace

CaclaAlgorithm::CaclaAlgorithm(const CaclaConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OnlineAlgorithm(requireBoxSpaces(behaviour), seed, "cacla", kCaclaStateVersion),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_behaviour(behaviour),
      m_observationSize(behaviour.observationSpace.flatSize()),
      m_actionSize(behaviour.actionSpace.flatSize()),
      m_nAgents(behaviour.numAgents),
      m_actionLow(behaviour.actionSpace.low),
      m_actionHigh(behaviour.actionSpace.high),
      m_actor(mlpOf(m_observationSize, config.hiddenUnits, m_actionSize), rng()),
      m_critic(mlpOf(m_observationSize, config.hiddenUnits, 1), rng()),
      m_sigma(config.sigma) {
  // Every per-step buffer is sized here, once.
  m_previousRewards.setZero(m_nAgents);
  m_hasPreviousReward.assign(static_cast<std::size_t>(m_nAgents), 0);
  m_stepObservations.setZero(m_observationSize, m_nAgents);
  m_stepActions.setZero(m_actionSize, m_nAgents);
  m_rawActions.setZero(m_actionSize, m_nAgents);
  m_nextValues.setZero(1, m_nAgents);
  m_values.setZero(1, m_nAgents);
  m_criticGradient.setZero(1, m_nAgents);
  m_actorGradient.setZero(m_actionSize, m_nAgents);
  m_tdErrors.setZero(m_nAgents);
  m_actorUpdates.assign(static_cast<std::size_t>(m_nAgents), 0);
  // Means per transition (the actor loss per transition that moved it), the interval's actor
  // updates, then the values as they are at the report.
  m_statCriticLoss = report().declare("train/critic_loss");
  m_statTdError = report().declare("train/td_error");
  m_statTdVariance = report().declare("train/td_variance", StatReduction::Last);
  m_statActorLoss = report().declare("train/actor_loss");
  m_statActorFraction = report().declare("train/actor_update_fraction");
  m_statActorUpdates = report().declare("train/actor_updates", StatReduction::Sum);
  m_statSigma = report().declare("train/sigma", StatReduction::Last);
  m_statRewardRule = report().declare("train/reward_rule", StatReduction::Last);
  m_statEpisodes = report().declare("train/episodes", StatReduction::Last);
  m_statUpdates = report().declare("train/n_updates", StatReduction::Last);
}

void CaclaAlgorithm::clipToBox(const Eigen::MatrixXf& raw, Eigen::MatrixXf& actions) const {
  if (actions.rows() != raw.rows() || actions.cols() != raw.cols()) actions.resize(raw.rows(), raw.cols());
  for (Eigen::Index j = 0; j < raw.cols(); ++j)
    actions.col(j) = raw.col(j).cwiseMax(m_actionLow).cwiseMin(m_actionHigh);
}

void CaclaAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  if (observations.rows() != m_observationSize || observations.cols() != m_nAgents)
    throw std::invalid_argument("act(): observations must be " + std::to_string(m_observationSize) + " x " +
                                std::to_string(m_nAgents));
  // Actor output plus Gaussian noise of the current σ, element by element.
  m_rawActions = m_actor.forward(observations);
  for (Eigen::Index k = 0; k < m_rawActions.size(); ++k)
    m_rawActions.data()[k] += static_cast<float>(m_sigma * rng().normal());
  // The env performs the clipped action; the actor will be moved towards the same action.
  clipToBox(m_rawActions, m_stepActions);
  m_stepObservations = observations;
  m_pendingStep = true;
  clipToBox(m_stepActions, actions);
}

void CaclaAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  if (observations.rows() != m_observationSize)
    throw std::invalid_argument("predict(): observations must have " + std::to_string(m_observationSize) + " rows");
  m_predictRaw = m_actor.forward(observations);
  clipToBox(m_predictRaw, actions);
}

int CaclaAlgorithm::actorUpdatesFor(int agent, float tdError, float reward) const {
  // Reward rule: the reward rose since the previous step of the same episode.
  if (rewardRuleActive())
    return m_hasPreviousReward[static_cast<std::size_t>(agent)] && reward > m_previousRewards(agent) ? 1 : 0;
  if (tdError <= 0.0f) return 0;
  if (m_config.variant == CaclaVariant::Cacla) return 1;
  // Var-CACLA: as many steps as standard deviations of δ the TD error amounts to.
  const double deviations = m_tdVariance > 0.0 ? tdError / std::sqrt(m_tdVariance) : m_config.maxActorUpdates;
  const double count = std::ceil(std::min(deviations, static_cast<double>(m_config.maxActorUpdates)));
  return std::max(1, static_cast<int>(count));
}

void CaclaAlgorithm::learn(const Transition& step, const TrainingProgress&) {
  if (!m_pendingStep) throw std::logic_error("observe() without a preceding act()");
  m_pendingStep = false;
  const float gamma = static_cast<float>(m_config.gamma);

  // V(s′) at the final observation where an episode just ended, 0 where it terminated.
  m_nextValues = m_critic.forward(step.nextObservations);
  for (int i = 0; i < m_nAgents; ++i)
    if (step.terminated[static_cast<std::size_t>(i)]) m_nextValues(0, i) = 0.0f;

  // δ = r + γ·V(s′) − V(s) from the weights before this step.
  m_values = m_critic.forward(m_stepObservations);
  for (int i = 0; i < m_nAgents; ++i) {
    m_tdErrors(i) = step.rewards(i) + gamma * m_nextValues(0, i) - m_values(0, i);
    report().add(m_statTdError, m_tdErrors(i));
    report().add(m_statCriticLoss, 0.5 * static_cast<double>(m_tdErrors(i)) * m_tdErrors(i));
  }

  // Critic: SGD on ½δ² with the target fixed; d/dV = V − target = −δ.
  m_critic.zeroGradients();
  m_criticGradient.row(0) = -m_tdErrors.transpose();
  m_critic.backward(m_criticGradient);
  m_critic.parameters().noalias() -= static_cast<float>(m_config.alpha) * m_critic.gradients();

  // How many actor steps each transition earns (Var-CACLA's variance first takes in every δ).
  int mostUpdates = 0;
  for (int i = 0; i < m_nAgents; ++i) {
    const double delta = m_tdErrors(i);
    m_tdVariance = (1.0 - m_config.varBeta) * m_tdVariance + m_config.varBeta * delta * delta;
    const int updates = actorUpdatesFor(i, m_tdErrors(i), step.rewards(i));
    m_actorUpdates[static_cast<std::size_t>(i)] = updates;
    mostUpdates = std::max(mostUpdates, updates);
    report().add(m_statActorFraction, updates > 0 ? 1.0 : 0.0);
    report().add(m_statActorUpdates, updates);
  }

  // Actor: SGD steps on ½‖Ac(s) − a‖² for the transitions that still have steps to make.
  for (int pass = 0; pass < mostUpdates; ++pass) {
    const Eigen::MatrixXf& output = m_actor.forward(m_stepObservations);
    for (int i = 0; i < m_nAgents; ++i) {
      const int updates = m_actorUpdates[static_cast<std::size_t>(i)];
      if (updates > pass) {
        m_actorGradient.col(i) = output.col(i) - m_stepActions.col(i);
        if (pass == 0) report().add(m_statActorLoss, 0.5 * static_cast<double>(m_actorGradient.col(i).squaredNorm()));
      } else {
        m_actorGradient.col(i).setZero();
      }
    }
    m_actor.zeroGradients();
    m_actor.backward(m_actorGradient);
    m_actor.parameters().noalias() -= static_cast<float>(m_config.beta) * m_actor.gradients();
  }

  // Per agent: remember the reward for the next step's reward rule; an ended episode forgets it
  // and degrades σ (the base counts it after this step).
  for (int i = 0; i < m_nAgents; ++i) {
    const bool ended = step.ended[static_cast<std::size_t>(i)] != 0;
    m_previousRewards(i) = step.rewards(i);
    m_hasPreviousReward[static_cast<std::size_t>(i)] = ended ? 0 : 1;
    if (ended) m_sigma = std::max(m_sigma * m_config.sigmaDecay, m_config.sigmaMin);
  }
}

void CaclaAlgorithm::completeReport(StatReport& report) {
  report.add(m_statTdVariance, m_tdVariance);
  report.add(m_statSigma, m_sigma);
  report.add(m_statRewardRule, rewardRuleActive() ? 1.0 : 0.0);
  report.add(m_statEpisodes, static_cast<double>(episodes()));
  report.add(m_statUpdates, static_cast<double>(steps()));
}

void CaclaAlgorithm::setParams(const ParamSet& params) {
  // The Live keys change (hidden_units keeps its construction value); a new σ replaces the
  // decayed one, other edits leave the current σ alone.
  const core::LiveEdits edits = core::applyLiveEdits(m_config, params);
  if (edits.changed(m_config.sigma)) m_sigma = m_config.sigma;
  m_params = core::paramSetOf(m_config);
}

UpdateStats CaclaAlgorithm::scheduleValues() const {
  return {{"train/sigma", m_sigma}, {"train/reward_rule", rewardRuleActive() ? 1.0 : 0.0}};
}

void CaclaAlgorithm::saveLearner(core::BinaryWriter& out) const {
  // Shape first so load() can refuse a checkpoint of another configuration.
  out.write<std::int32_t>(m_observationSize);
  out.write<std::int32_t>(m_actionSize);
  out.write<std::int32_t>(m_nAgents);
  m_actor.save(out);
  m_critic.save(out);
  // Exploration and the rules' memory.
  out.write<double>(m_sigma);
  out.write<double>(m_tdVariance);
  out.writeMatrix(m_previousRewards);
  out.writeVector(m_hasPreviousReward);
  // The step act() chose, if observe() has not seen it yet.
  out.write<std::uint8_t>(m_pendingStep ? 1 : 0);
  out.writeMatrix(m_stepObservations);
  out.writeMatrix(m_stepActions);
}

void CaclaAlgorithm::readSizes(core::BinaryReader& in) const {
  const auto observationSize = in.read<std::int32_t>();
  const auto actionSize = in.read<std::int32_t>();
  const auto nAgents = in.read<std::int32_t>();
  if (observationSize != m_observationSize || actionSize != m_actionSize || nAgents != m_nAgents)
    in.corrupt("checkpoint was made for other observation/action sizes or agent count");
}

void CaclaAlgorithm::readMemory(core::BinaryReader& in, RuleState& state) const {
  // The rules' memory and the pending step.
  state.previousRewards = in.readMatrix<Eigen::VectorXf>(m_nAgents, 1);
  state.hasPreviousReward = in.readVector<std::uint8_t>(static_cast<std::uint64_t>(m_nAgents));
  state.pendingStep = in.read<std::uint8_t>() != 0;
  state.stepObservations = in.readMatrix<Eigen::MatrixXf>(m_observationSize, m_nAgents);
  state.stepActions = in.readMatrix<Eigen::MatrixXf>(m_actionSize, m_nAgents);
  if (!(state.sigma >= 0.0) || !(state.tdVariance >= 0.0)) in.corrupt("CACLA counters out of range");
  if (static_cast<int>(state.hasPreviousReward.size()) != m_nAgents) in.corrupt("CACLA previous-reward flags");
}

void CaclaAlgorithm::commit(RuleState& state) {
  m_actor.copyFrom(state.actor);
  m_critic.copyFrom(state.critic);
  m_sigma = state.sigma;
  m_tdVariance = state.tdVariance;
  m_previousRewards = std::move(state.previousRewards);
  m_hasPreviousReward = std::move(state.hasPreviousReward);
  m_pendingStep = state.pendingStep;
  m_stepObservations = std::move(state.stepObservations);
  m_stepActions = std::move(state.stepActions);
}

void CaclaAlgorithm::loadLearner(core::BinaryReader& in) {
  // Read everything into temporaries so a corrupt checkpoint leaves this learner unchanged.
  readSizes(in);
  RuleState state{.actor = m_actor, .critic = m_critic};
  state.actor.load(in);
  state.critic.load(in);
  state.sigma = in.read<double>();
  state.tdVariance = in.read<double>();
  readMemory(in, state);
  commit(state);
}

bool CaclaAlgorithm::loadUnversioned(core::BinaryReader& in) {
  // Version 1: the sizes, the random stream and the networks, then σ and the counters, the rules'
  // memory, the pending step, and the interval's counts and sums.
  in.read<std::uint32_t>();
  readSizes(in);
  core::Rng rng;
  core::readRngState(in, rng);
  RuleState state{.actor = m_actor, .critic = m_critic};
  state.actor.load(in);
  state.critic.load(in);
  state.sigma = in.read<double>();
  const auto episodes = in.read<std::int64_t>();
  const auto steps = in.read<std::int64_t>();
  state.tdVariance = in.read<double>();
  readMemory(in, state);
  const auto stepsSinceReport = in.read<std::int64_t>();
  const auto transitions = in.read<std::int64_t>();
  const auto actorTransitions = in.read<std::int64_t>();
  const auto actorUpdates = in.read<std::int64_t>();
  const double tdSum = in.read<double>();
  const double criticLossSum = in.read<double>();
  const double actorLossSum = in.read<double>();
  if (episodes < 0 || steps < 0 || stepsSinceReport < 0 || transitions < 0 || actorTransitions < 0 || actorUpdates < 0)
    in.corrupt("CACLA counters out of range");

  // The interval's sums become the report's samples: per transition, per moving transition.
  StatReport converted = report();
  converted.reset();
  for (long long k = 0; k < stepsSinceReport; ++k) converted.tick();
  converted.restore(m_statCriticLoss, criticLossSum, transitions);
  converted.restore(m_statTdError, tdSum, transitions);
  converted.restore(m_statActorLoss, actorLossSum, actorTransitions);
  converted.restore(m_statActorFraction, static_cast<double>(actorTransitions), transitions);
  converted.restore(m_statActorUpdates, static_cast<double>(actorUpdates), transitions);
  restoreShared(rng, steps, episodes, converted);
  commit(state);
  return true;
}

void registerCacla(AlgorithmRegistry& registry) {
  registry.add(AlgorithmEntry{
      .id = "cacla",
      .displayName = "CACLA",
      .description = "Continuous Actor-Critic Learning Automaton: an online actor-critic that moves the actor "
                     "towards explored actions with a positive TD error (van Hasselt & Wiering 2007), with the "
                     "bimanual-reaching thesis's reward rule for the first episodes and an optional Var-CACLA.",
      .paramSpecs = [] { return core::paramSpecsOf<CaclaConfig>(); },
      .supports =
          [](const core::Space& observation, const core::Space& action) {
            return observation.kind == core::Space::Kind::Box && action.kind == core::Space::Kind::Box;
          },
      .create = createFromConfig<CaclaAlgorithm, CaclaConfig>()});
}

}  // namespace dojo::rl
