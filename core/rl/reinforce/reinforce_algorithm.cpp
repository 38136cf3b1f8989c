// REINFORCE: Williams, "Simple statistical gradient-following algorithms for connectionist
// reinforcement learning", Machine Learning 1992; as configured in Belton, "The Limits of Classical
// Conditioning" (section 3.3.2, Algorithm 4, Appendix D: LayerNorm, AdamW, episode length 1500 / 1000).
//  1. Acting samples a ~ softmax(MLP(s)); each agent keeps its episode's observations, actions and
//     rewards (buffers grow by doubling, so steady state allocates nothing).
//  2. When the env ends an agent's episode (goal reached or time limit), G_t = Σ_k γ^k r_{t+k} is
//     computed backwards over that episode only; truncated episodes are not bootstrapped. With
//     episode_steps > 0 the episode is instead a fixed window of steps in which several goal
//     reaches may occur (the original maze code's episode_length).
//  3. The returns are standardized, (G − mean) / (std + ε), as in the original maze code (the
//     paper's equation 34 leaves this out; normalize_returns: false gives the bare equation).
//  4. One AdamW step on L = −Σ_t G_t log π(a_t|s_t), summed (not averaged) over the episode, with
//     the whole episode as one batch.
#include "core/rl/reinforce/reinforce_algorithm.h"

#include <cmath>

#include "core/env/rng_state_io.h"
#include "core/rl/common/algorithm_entry_helpers.h"

namespace dojo::rl {
namespace {
constexpr int kInitialCapacity = 2048;

SoftmaxNetworkSpec policySpec(const ReinforceConfig& config, const BehaviourInfo& behaviour) {
  return {.inputs = behaviour.observationSpace.flatSize(),
          .outputs = behaviour.actionSpace.nvec.at(0),
          .hidden = config.netArch,
          .normalization = config.normalization,
          .activation = config.activationFn,
          .learningRate = config.learningRate,
          .weightDecay = config.weightDecay};
}
}  // namespace

ReinforceAlgorithm::ReinforceAlgorithm(const ReinforceConfig& config, const BehaviourInfo& behaviour,
                                       std::uint64_t seed)
    : m_config(config),
      m_params(core::paramSetOf(config)),
      m_behaviour(behaviour),
      m_rng(seed),
      m_policy(policySpec(config, behaviour), m_rng) {
  const int features = behaviour.observationSpace.flatSize();
  m_trajectories.resize(static_cast<std::size_t>(behaviour.numAgents));
  for (Trajectory& t : m_trajectories) {
    t.observations.resize(features, kInitialCapacity);
    t.actions.resize(kInitialCapacity);
    t.rewards.resize(kInitialCapacity);
  }
  m_returns.resize(kInitialCapacity);
}

void ReinforceAlgorithm::append(Trajectory& t, const Eigen::MatrixXf& observations, Eigen::Index agent, int action) {
  // Double the capacity when full (rare: amortized over the episode).
  if (t.length == t.observations.cols()) {
    const Eigen::Index capacity = 2 * t.observations.cols();
    t.observations.conservativeResize(Eigen::NoChange, capacity);
    t.actions.conservativeResize(capacity);
    t.rewards.conservativeResize(capacity);
  }
  t.observations.col(t.length) = observations.col(agent);
  t.actions[t.length] = action;
  t.rewards[t.length] = 0.0f;
  ++t.length;
}

void ReinforceAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_policy.sample(observations, m_rng, actions);
  for (Eigen::Index i = 0; i < observations.cols(); ++i)
    append(m_trajectories[static_cast<std::size_t>(i)], observations, i, static_cast<int>(actions(0, i)));
}

void ReinforceAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_policy.greedy(observations, actions);
}

void ReinforceAlgorithm::observe(const AgentBatch& batch, const TrainingProgress&) {
  // The reward belongs to the step just taken; an ended episode is ready for its update.
  for (std::size_t i = 0; i < m_trajectories.size(); ++i) {
    Trajectory& t = m_trajectories[i];
    if (t.length == 0) continue;
    t.rewards[t.length - 1] = batch.rewards[static_cast<Eigen::Index>(i)];
    const bool ended =
        m_config.episodeSteps > 0 ? t.length >= m_config.episodeSteps : (batch.terminated[i] || batch.truncated[i]);
    if (ended && !t.ready) {
      t.ready = true;
      ++m_readyCount;
    }
  }
}

UpdateStats ReinforceAlgorithm::update(const TrainingProgress&) {
  double lossSum = 0.0, entropySum = 0.0, returnSum = 0.0;
  int episodes = 0;
  m_policy.setLearningRate(m_config.learningRate);
  for (Trajectory& t : m_trajectories) {
    if (!t.ready) continue;
    // Discounted returns, backwards through the episode.
    const int n = t.length;
    if (m_returns.size() < n) m_returns.resize(t.observations.cols());
    float g = 0.0f;
    for (int k = n - 1; k >= 0; --k) {
      g = t.rewards[k] + static_cast<float>(m_config.gamma) * g;
      m_returns[k] = g;
    }
    if (m_config.normalizeReturns && n > 1) {
      const float mean = m_returns.head(n).mean();
      const float variance = (m_returns.head(n).array() - mean).square().mean();
      // Sample standard deviation (n − 1), as torch.std.
      const float std = std::sqrt(variance * static_cast<float>(n) / static_cast<float>(n - 1));
      m_returns.head(n) = (m_returns.head(n).array() - mean) / (std + 1e-8f);
    }
    // One step on −Σ G_t log π(a_t|s_t).
    double entropy = 0.0;
    lossSum += m_policy.step(t.observations.leftCols(n), t.actions.head(n), m_returns.head(n), entropy);
    entropySum += entropy;
    returnSum += t.rewards.head(n).sum();
    ++episodes;
    ++m_updates;
    t.length = 0;
    t.ready = false;
  }
  m_readyCount = 0;
  const double count = std::max(1, episodes);
  return {{"train/policy_loss", lossSum / count},
          {"train/entropy", entropySum / count},
          {"train/episode_return", returnSum / count},
          {"train/learning_rate", m_config.learningRate},
          {"train/n_updates", static_cast<double>(m_updates)}};
}

std::vector<std::string> ReinforceAlgorithm::updateStatKeys() const {
  return {"train/policy_loss", "train/entropy", "train/episode_return", "train/learning_rate", "train/n_updates"};
}

void ReinforceAlgorithm::setParams(const ParamSet& params) {
  // Only Live keys change.
  const ReinforceConfig edited = core::configFrom<ReinforceConfig>(params);
  m_config.learningRate = edited.learningRate;
  m_config.gamma = edited.gamma;
  m_config.normalizeReturns = edited.normalizeReturns;
  m_params = core::paramSetOf(m_config);
}

void ReinforceAlgorithm::save(core::BinaryWriter& out) const {
  out.writeString("reinforce");
  core::writeRngState(out, m_rng);
  m_policy.save(out);
  out.write<std::int64_t>(m_updates);
  out.write<std::uint64_t>(m_trajectories.size());
  for (const Trajectory& t : m_trajectories) {
    out.write<std::int32_t>(t.length);
    out.write<std::uint8_t>(t.ready ? 1 : 0);
    out.writeMatrix(Eigen::MatrixXf(t.observations.leftCols(t.length)));
    out.writeMatrix(Eigen::VectorXi(t.actions.head(t.length)));
    out.writeMatrix(Eigen::VectorXf(t.rewards.head(t.length)));
  }
}

void ReinforceAlgorithm::load(core::BinaryReader& in) {
  if (in.readString() != "reinforce") in.corrupt("not a REINFORCE learner state");
  core::Rng rng;
  core::readRngState(in, rng);
  m_policy.load(in);
  const auto updates = in.read<std::int64_t>();
  if (in.read<std::uint64_t>() != m_trajectories.size()) in.corrupt("REINFORCE agent count");
  const Eigen::Index features = m_behaviour.observationSpace.flatSize();
  const int actionCount = m_behaviour.actionSpace.nvec.at(0);
  int ready = 0;
  for (Trajectory& t : m_trajectories) {
    const auto length = in.read<std::int32_t>();
    const auto isReady = in.read<std::uint8_t>();
    if (length < 0 || isReady > 1) in.corrupt("REINFORCE trajectory");
    const Eigen::MatrixXf observations = in.readMatrix<Eigen::MatrixXf>(features, length);
    const Eigen::VectorXi actions = in.readMatrix<Eigen::VectorXi>(length, 1);
    const Eigen::VectorXf rewards = in.readMatrix<Eigen::VectorXf>(length, 1);
    if (length > 0 && (actions.minCoeff() < 0 || actions.maxCoeff() >= actionCount)) in.corrupt("REINFORCE actions");
    const Eigen::Index capacity = std::max<Eigen::Index>(kInitialCapacity, length);
    t.observations.resize(features, capacity);
    t.actions.resize(capacity);
    t.rewards.resize(capacity);
    t.observations.leftCols(length) = observations;
    t.actions.head(length) = actions;
    t.rewards.head(length) = rewards;
    t.length = length;
    t.ready = isReady == 1;
    ready += t.ready;
  }
  if (updates < 0) in.corrupt("REINFORCE counters");
  m_rng = rng;
  m_updates = updates;
  m_readyCount = ready;
}

void registerReinforce(AlgorithmRegistry& registry) {
  registry.add({
      .id = "reinforce",
      .displayName = "REINFORCE",
      .description = "Monte-Carlo policy gradient with a softmax policy (LayerNorm, AdamW), one step per episode "
                     "(Williams 1992; the maze experiment's 'deep policy gradient').",
      .paramSpecs = [] { return core::paramSpecsOf<ReinforceConfig>(); },
      .supports = boxObservationDiscreteAction,
      .create = createFromConfig<ReinforceAlgorithm, ReinforceConfig>(),
  });
}

}  // namespace dojo::rl
