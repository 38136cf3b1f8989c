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
//  4. One AdamW step on L = −Σ_t G_t log π(a_t|s_t), summed over the episode (loss_reduction: mean
//     divides by its length, as the seed's gym-study code does), with the whole episode as one batch, taken in
//     observe() as the episode ends (the online base); update() reports the means over the episodes learned since the
//     last report.
#include "core/rl/reinforce/reinforce_algorithm.h"

#include <cmath>

#include "core/rl/common/algorithm_entry_helpers.h"

namespace dojo::rl {
namespace {
constexpr std::uint32_t kReinforceStateVersion = 2;  // 2: the online base's header, counters and StatReport
constexpr int kInitialCapacity = 2048;

SoftmaxNetworkSpec policySpec(const ReinforceConfig& config, const BehaviourInfo& behaviour) {
  return config.networkSpec(behaviour.observationSpace, behaviour.actionSpace.nvec.at(0));
}
}  // namespace

ReinforceAlgorithm::ReinforceAlgorithm(const ReinforceConfig& config, const BehaviourInfo& behaviour,
                                       std::uint64_t seed)
    : OnlineAlgorithm(behaviour, seed, "reinforce", kReinforceStateVersion),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_policy(policySpec(config, behaviour), rng()),
      m_episodes(behaviour.numAgents, behaviour.observationSpace.flatSize(), behaviour.actionSpace.nvec.at(0)) {
  m_returns.resize(kInitialCapacity);
  // Means over the episodes learned since the last report.
  m_statPolicyLoss = report().declare("train/policy_loss");
  m_statEntropy = report().declare("train/entropy");
  m_statEpisodeReturn = report().declare("train/episode_return");
  m_statLearningRate = report().declare("train/learning_rate", StatReduction::Last);
  m_statUpdates = report().declare("train/n_updates", StatReduction::Last);
}

void ReinforceAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_policy.sample(observations, rng(), actions);
  for (Eigen::Index i = 0; i < observations.cols(); ++i)
    m_episodes.append(static_cast<int>(i), observations, static_cast<int>(actions(0, i)));
}

void ReinforceAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_policy.greedy(observations, actions);
}

void ReinforceAlgorithm::learn(const Transition& step, const TrainingProgress&) {
  // The reward belongs to the step just taken; an ended episode (or a full window) is learned.
  for (int i = 0; i < numAgents(); ++i) {
    const int length = m_episodes.length(i);
    if (length == 0) continue;
    m_episodes.lastValue(i) = step.rewards[i];
    const bool ended =
        m_config.episodeSteps > 0 ? length >= m_config.episodeSteps : step.ended[static_cast<std::size_t>(i)] != 0;
    if (ended) learnEpisode(i);
  }
}

void ReinforceAlgorithm::learnEpisode(int agent) {
  // Discounted returns, backwards through the episode.
  m_policy.setLearningRate(m_config.learningRate);
  const int n = m_episodes.length(agent);
  const auto rewards = m_episodes.values(agent);
  if (m_returns.size() < n) m_returns.resize(m_episodes.capacity(agent));
  float g = 0.0f;
  for (int k = n - 1; k >= 0; --k) {
    g = rewards[k] + static_cast<float>(m_config.gamma) * g;
    m_returns[k] = g;
  }
  if (m_config.normalizeReturns && n > 1) {
    const float mean = m_returns.head(n).mean();
    const float variance = (m_returns.head(n).array() - mean).square().mean();
    // Sample standard deviation (n − 1), as torch.std.
    const float std = std::sqrt(variance * static_cast<float>(n) / static_cast<float>(n - 1));
    m_returns.head(n) = (m_returns.head(n).array() - mean) / (std + 1e-8f);
  }
  // The mean reduction is the sum with every weight divided by the episode's length.
  if (m_config.lossReduction == EpisodeLossReduction::Mean) m_returns.head(n) /= static_cast<float>(n);
  // One step on −Σ G_t log π(a_t|s_t).
  double entropy = 0.0;
  const double loss =
      m_policy.step(m_episodes.observations(agent), m_episodes.actions(agent), m_returns.head(n), entropy);
  report().add(m_statPolicyLoss, loss);
  report().add(m_statEntropy, entropy);
  report().add(m_statEpisodeReturn, rewards.sum());
  ++m_updates;
  m_episodes.clear(agent);
}

void ReinforceAlgorithm::completeReport(StatReport& report) {
  report.add(m_statLearningRate, m_config.learningRate);
  report.add(m_statUpdates, static_cast<double>(m_updates));
}

void ReinforceAlgorithm::setParams(const ParamSet& params) {
  // The Live keys change; each policy step reads them from m_config.
  core::applyLiveEdits(m_config, params);
  m_params = core::paramSetOf(m_config);
}

void ReinforceAlgorithm::saveLearner(core::BinaryWriter& out) const {
  m_policy.save(out);
  out.write<std::int64_t>(m_updates);
  m_episodes.save(out);
}

void ReinforceAlgorithm::loadLearner(core::BinaryReader& in) {
  m_policy.load(in);
  const auto updates = in.read<std::int64_t>();
  if (updates < 0) in.corrupt("REINFORCE counters");
  m_episodes.load(in, "REINFORCE");
  m_updates = updates;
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
