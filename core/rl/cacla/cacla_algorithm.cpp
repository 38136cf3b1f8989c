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
//  9. Learning happens in observe(); update() only reports the mean statistics of the last log_interval
//     steps (one train.csv row), so the online rule does not flood the log.
#include "core/rl/cacla/cacla_algorithm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/env/rng_state_io.h"

namespace dojo::rl {

namespace {

constexpr std::uint32_t kCaclaStateVersion = 1;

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
    : m_config(config),
      m_params(core::paramSetOf(config)),
      m_behaviour(requireBoxSpaces(behaviour)),
      m_observationSize(behaviour.observationSpace.flatSize()),
      m_actionSize(behaviour.actionSpace.flatSize()),
      m_nAgents(behaviour.numAgents),
      m_actionLow(behaviour.actionSpace.low),
      m_actionHigh(behaviour.actionSpace.high),
      m_rng(seed),
      m_actor(mlpOf(m_observationSize, config.hiddenUnits, m_actionSize), m_rng),
      m_critic(mlpOf(m_observationSize, config.hiddenUnits, 1), m_rng),
      m_sigma(config.sigma) {
  // Every per-step buffer is sized here, once.
  m_previousRewards.setZero(m_nAgents);
  m_hasPreviousReward.assign(static_cast<std::size_t>(m_nAgents), 0);
  m_stepObservations.setZero(m_observationSize, m_nAgents);
  m_stepActions.setZero(m_actionSize, m_nAgents);
  m_rawActions.setZero(m_actionSize, m_nAgents);
  m_nextObservations.setZero(m_observationSize, m_nAgents);
  m_nextValues.setZero(1, m_nAgents);
  m_values.setZero(1, m_nAgents);
  m_criticGradient.setZero(1, m_nAgents);
  m_actorGradient.setZero(m_actionSize, m_nAgents);
  m_tdErrors.setZero(m_nAgents);
  m_actorUpdates.assign(static_cast<std::size_t>(m_nAgents), 0);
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
    m_rawActions.data()[k] += static_cast<float>(m_sigma * m_rng.normal());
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

void CaclaAlgorithm::observe(const AgentBatch& batch, const TrainingProgress&) {
  if (!m_pendingStep) throw std::logic_error("observe() without a preceding act()");
  if (batch.rewards.size() != m_nAgents || static_cast<int>(batch.terminated.size()) != m_nAgents ||
      static_cast<int>(batch.truncated.size()) != m_nAgents)
    throw std::invalid_argument("observe(): batch does not have one entry per agent");
  m_pendingStep = false;
  const float gamma = static_cast<float>(m_config.gamma);

  // V(s′): the final observation where an episode just ended, 0 where it terminated.
  for (int i = 0; i < m_nAgents; ++i)
    m_nextObservations.col(i) =
        batch.terminated[i] || batch.truncated[i] ? batch.finalObservations.col(i) : batch.observations.col(i);
  m_nextValues = m_critic.forward(m_nextObservations);
  for (int i = 0; i < m_nAgents; ++i)
    if (batch.terminated[i]) m_nextValues(0, i) = 0.0f;

  // δ = r + γ·V(s′) − V(s) from the weights before this step.
  m_values = m_critic.forward(m_stepObservations);
  for (int i = 0; i < m_nAgents; ++i) {
    m_tdErrors(i) = batch.rewards(i) + gamma * m_nextValues(0, i) - m_values(0, i);
    m_tdSum += m_tdErrors(i);
    m_criticLossSum += 0.5 * static_cast<double>(m_tdErrors(i)) * m_tdErrors(i);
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
    m_actorUpdates[static_cast<std::size_t>(i)] = actorUpdatesFor(i, m_tdErrors(i), batch.rewards(i));
    mostUpdates = std::max(mostUpdates, m_actorUpdates[static_cast<std::size_t>(i)]);
  }

  // Actor: SGD steps on ½‖Ac(s) − a‖² for the transitions that still have steps to make.
  for (int step = 0; step < mostUpdates; ++step) {
    const Eigen::MatrixXf& output = m_actor.forward(m_stepObservations);
    for (int i = 0; i < m_nAgents; ++i) {
      const int updates = m_actorUpdates[static_cast<std::size_t>(i)];
      if (updates > step) {
        m_actorGradient.col(i) = output.col(i) - m_stepActions.col(i);
        if (step == 0) {
          m_actorLossSum += 0.5 * static_cast<double>(m_actorGradient.col(i).squaredNorm());
          ++m_actorTransitionsSinceReport;
        }
        ++m_actorUpdatesSinceReport;
      } else {
        m_actorGradient.col(i).setZero();
      }
    }
    m_actor.zeroGradients();
    m_actor.backward(m_actorGradient);
    m_actor.parameters().noalias() -= static_cast<float>(m_config.beta) * m_actor.gradients();
  }

  // Per agent: remember the reward for the next step's reward rule; an ended episode forgets it,
  // counts, and degrades σ.
  for (int i = 0; i < m_nAgents; ++i) {
    const bool ended = batch.terminated[i] || batch.truncated[i];
    m_previousRewards(i) = batch.rewards(i);
    m_hasPreviousReward[static_cast<std::size_t>(i)] = ended ? 0 : 1;
    if (ended) {
      ++m_episodes;
      m_sigma = std::max(m_sigma * m_config.sigmaDecay, m_config.sigmaMin);
    }
  }
  ++m_steps;
  ++m_stepsSinceReport;
  m_transitionsSinceReport += m_nAgents;
}

std::vector<std::string> CaclaAlgorithm::updateStatKeys() const {
  return {
      "train/critic_loss",   "train/td_error", "train/td_variance", "train/actor_loss", "train/actor_update_fraction",
      "train/actor_updates", "train/sigma",    "train/reward_rule", "train/episodes",   "train/n_updates"};
}

UpdateStats CaclaAlgorithm::update(const TrainingProgress&) {
  // Means over the transitions since the last report; the actor loss over those that moved it.
  const double transitions = static_cast<double>(std::max<long long>(1, m_transitionsSinceReport));
  const double moved = static_cast<double>(std::max<long long>(1, m_actorTransitionsSinceReport));
  UpdateStats stats = {
      {"train/critic_loss", m_criticLossSum / transitions},
      {"train/td_error", m_tdSum / transitions},
      {"train/td_variance", m_tdVariance},
      {"train/actor_loss", m_actorLossSum / moved},
      {"train/actor_update_fraction", static_cast<double>(m_actorTransitionsSinceReport) / transitions},
      {"train/actor_updates", static_cast<double>(m_actorUpdatesSinceReport)},
      {"train/sigma", m_sigma},
      {"train/reward_rule", rewardRuleActive() ? 1.0 : 0.0},
      {"train/episodes", static_cast<double>(m_episodes)},
      {"train/n_updates", static_cast<double>(m_steps)}};
  // Start the next interval.
  m_stepsSinceReport = 0;
  m_transitionsSinceReport = 0;
  m_actorTransitionsSinceReport = 0;
  m_actorUpdatesSinceReport = 0;
  m_tdSum = m_criticLossSum = m_actorLossSum = 0.0;
  return stats;
}

void CaclaAlgorithm::setParams(const ParamSet& params) {
  // Only Live keys change; hidden_units keeps its construction value.
  ParamSet merged = core::paramSetOf(m_config);
  for (const auto& spec : merged.specs())
    if (spec.when == core::ApplyWhen::Live && params.has(spec.key)) merged.set(spec.key, params.value(spec.key));
  const CaclaConfig edited = core::configFrom<CaclaConfig>(merged);
  // A new σ replaces the decayed one; other edits leave the current σ alone.
  if (edited.sigma != m_config.sigma) m_sigma = edited.sigma;
  m_config = edited;
  m_params = std::move(merged);
}

UpdateStats CaclaAlgorithm::scheduleValues() const {
  return {{"train/sigma", m_sigma}, {"train/reward_rule", rewardRuleActive() ? 1.0 : 0.0}};
}

void CaclaAlgorithm::save(core::BinaryWriter& out) const {
  // Shape first so load() can refuse a checkpoint of another configuration.
  out.write<std::uint32_t>(kCaclaStateVersion);
  out.write<std::int32_t>(m_observationSize);
  out.write<std::int32_t>(m_actionSize);
  out.write<std::int32_t>(m_nAgents);
  core::writeRngState(out, m_rng);
  m_actor.save(out);
  m_critic.save(out);
  // Exploration, counters and the rules' memory.
  out.write<double>(m_sigma);
  out.write<std::int64_t>(m_episodes);
  out.write<std::int64_t>(m_steps);
  out.write<double>(m_tdVariance);
  out.writeMatrix(m_previousRewards);
  out.writeVector(m_hasPreviousReward);
  // The step act() chose, if observe() has not seen it yet.
  out.write<std::uint8_t>(m_pendingStep ? 1 : 0);
  out.writeMatrix(m_stepObservations);
  out.writeMatrix(m_stepActions);
  // Statistics of the interval in progress.
  out.write<std::int64_t>(m_stepsSinceReport);
  out.write<std::int64_t>(m_transitionsSinceReport);
  out.write<std::int64_t>(m_actorTransitionsSinceReport);
  out.write<std::int64_t>(m_actorUpdatesSinceReport);
  out.write<double>(m_tdSum);
  out.write<double>(m_criticLossSum);
  out.write<double>(m_actorLossSum);
}

void CaclaAlgorithm::load(core::BinaryReader& in) {
  if (in.read<std::uint32_t>() != kCaclaStateVersion) in.corrupt("unsupported CACLA state version");
  const auto observationSize = in.read<std::int32_t>();
  const auto actionSize = in.read<std::int32_t>();
  const auto nAgents = in.read<std::int32_t>();
  if (observationSize != m_observationSize || actionSize != m_actionSize || nAgents != m_nAgents)
    in.corrupt("checkpoint was made for other observation/action sizes or agent count");
  // Read everything into temporaries so a corrupt checkpoint leaves this learner unchanged.
  core::Rng rng;
  core::readRngState(in, rng);
  nn::Network actor(m_actor), critic(m_critic);
  actor.load(in);
  critic.load(in);
  const double sigma = in.read<double>();
  const auto episodes = in.read<std::int64_t>();
  const auto steps = in.read<std::int64_t>();
  const double tdVariance = in.read<double>();
  Eigen::VectorXf previousRewards = in.readMatrix<Eigen::VectorXf>(m_nAgents, 1);
  std::vector<std::uint8_t> hasPreviousReward = in.readVector<std::uint8_t>(static_cast<std::uint64_t>(m_nAgents));
  const bool pendingStep = in.read<std::uint8_t>() != 0;
  Eigen::MatrixXf stepObservations = in.readMatrix<Eigen::MatrixXf>(m_observationSize, m_nAgents);
  Eigen::MatrixXf stepActions = in.readMatrix<Eigen::MatrixXf>(m_actionSize, m_nAgents);
  const auto stepsSinceReport = in.read<std::int64_t>();
  const auto transitionsSinceReport = in.read<std::int64_t>();
  const auto actorTransitionsSinceReport = in.read<std::int64_t>();
  const auto actorUpdatesSinceReport = in.read<std::int64_t>();
  const double tdSum = in.read<double>();
  const double criticLossSum = in.read<double>();
  const double actorLossSum = in.read<double>();
  if (!(sigma >= 0.0) || episodes < 0 || steps < 0 || !(tdVariance >= 0.0) || stepsSinceReport < 0 ||
      transitionsSinceReport < 0 || actorTransitionsSinceReport < 0 || actorUpdatesSinceReport < 0)
    in.corrupt("CACLA counters out of range");
  if (static_cast<int>(hasPreviousReward.size()) != m_nAgents) in.corrupt("CACLA previous-reward flags");

  m_rng = rng;
  m_actor.copyFrom(actor);
  m_critic.copyFrom(critic);
  m_sigma = sigma;
  m_episodes = episodes;
  m_steps = steps;
  m_tdVariance = tdVariance;
  m_previousRewards = previousRewards;
  m_hasPreviousReward = hasPreviousReward;
  m_pendingStep = pendingStep;
  m_stepObservations = stepObservations;
  m_stepActions = stepActions;
  m_stepsSinceReport = stepsSinceReport;
  m_transitionsSinceReport = transitionsSinceReport;
  m_actorTransitionsSinceReport = actorTransitionsSinceReport;
  m_actorUpdatesSinceReport = actorUpdatesSinceReport;
  m_tdSum = tdSum;
  m_criticLossSum = criticLossSum;
  m_actorLossSum = actorLossSum;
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
      .create = [](const ParamSet& params, const BehaviourInfo& behaviour,
                   std::uint64_t seed) -> std::unique_ptr<Algorithm> {
        return std::make_unique<CaclaAlgorithm>(core::configFrom<CaclaConfig>(params), behaviour, seed);
      }});
}

}  // namespace dojo::rl
