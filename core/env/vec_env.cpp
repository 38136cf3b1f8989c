// VecEnv: N copies of one Env as one behaviour of N agents.
//
// 1. step() feeds copy i the i-th column of the action matrix and writes its results into column i.
// 2. A copy whose step terminated or truncated keeps that step's observation in finalObservations,
//    reports an EpisodeSummary (unnormalized return, length, success, term sums) and is reset at
//    once without a seed, so its random stream continues (SB3's auto-reset).
// 3. The first reset(seed) seeds copy i with seed + i, as Gymnasium's vector envs do; later resets
//    continue every copy's stream.
// 4. Scene parameter edits wait per copy until that copy's next episode starts (NextEpisode).
// 5. No allocation while stepping: every buffer is sized in the constructor, and summaries borrow
//    pre-sized term-sum vectors that return to a pool on the next step.
#include "core/env/vec_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/base/binary_io.h"

namespace dojo::core {
namespace {
constexpr std::uint32_t kSaveVersion = 1;
}

VecEnv::VecEnv(std::vector<std::unique_ptr<Env>> envs, std::string name) : m_envs(std::move(envs)) {
  // Every copy must exist and agree with the first on spaces and reward terms.
  if (m_envs.empty()) throw InputError({.key = "n_envs"}, "a VecEnv needs at least one env");
  for (const auto& env : m_envs)
    if (!env) throw std::invalid_argument("VecEnv: null env");
  const Env& first = *m_envs.front();
  for (const auto& env : m_envs)
    if (env->observationSpace().flatSize() != first.observationSpace().flatSize() ||
        env->actionSpace().flatSize() != first.actionSpace().flatSize() ||
        env->rewardTerms().size() != first.rewardTerms().size())
      throw std::invalid_argument("VecEnv: copies differ in spaces or reward terms");

  m_info.name = std::move(name);
  m_info.observationSpace = first.observationSpace();
  m_info.actionSpace = first.actionSpace();
  m_info.numAgents = static_cast<int>(m_envs.size());
  m_info.rewardTerms = first.rewardTerms();
  m_info.definesSuccess = first.definesSuccess();

  const Eigen::Index agents = m_info.numAgents;
  const Eigen::Index obsDim = m_info.observationSpace.flatSize();
  const Eigen::Index actDim = m_info.actionSpace.flatSize();
  const Eigen::Index terms = static_cast<Eigen::Index>(m_info.rewardTerms.size());

  // Copies that were never given weights get the scene's reference weights.
  Eigen::VectorXd defaults(terms);
  for (Eigen::Index k = 0; k < terms; ++k) defaults[k] = m_info.rewardTerms[static_cast<std::size_t>(k)].defaultWeight;
  for (auto& env : m_envs)
    if (env->rewardWeights().size() != terms) env->setRewardWeights(defaults);

  // The batch and the scratch buffers, sized once.
  m_batch.observations = Eigen::MatrixXf::Zero(obsDim, agents);
  m_batch.actions = Eigen::MatrixXf::Zero(actDim, agents);
  m_batch.rewards = Eigen::VectorXf::Zero(agents);
  m_batch.rawRewards = Eigen::VectorXf::Zero(agents);
  m_batch.terminated.assign(static_cast<std::size_t>(agents), 0);
  m_batch.truncated.assign(static_cast<std::size_t>(agents), 0);
  m_batch.finalObservations = Eigen::MatrixXf::Zero(obsDim, agents);
  m_batch.rewardTerms = Eigen::MatrixXd::Zero(terms, agents);
  m_batch.finishedEpisodes.reserve(static_cast<std::size_t>(agents));
  m_action = Eigen::VectorXf::Zero(actDim);
  m_resetObservation = Eigen::VectorXf::Zero(obsDim);
  m_result.observation = Eigen::VectorXf::Zero(obsDim);
  m_result.rewardTerms = Eigen::VectorXd::Zero(terms);

  m_episodeReturn = Eigen::VectorXd::Zero(agents);
  m_episodeLength.assign(static_cast<std::size_t>(agents), 0);
  m_episodeSuccess.assign(static_cast<std::size_t>(agents), 0);
  m_termSums = Eigen::MatrixXd::Zero(terms, agents);
  m_spareTermSums.reserve(static_cast<std::size_t>(agents));
  for (Eigen::Index i = 0; i < agents; ++i) m_spareTermSums.push_back(Eigen::VectorXd::Zero(terms));
  m_paramsPending.assign(static_cast<std::size_t>(agents), 0);
}

const BehaviourInfo& VecEnv::behaviour(int b) const {
  if (b != 0) throw std::out_of_range("VecEnv has a single behaviour");
  return m_info;
}

AgentBatch& VecEnv::batch(int b) {
  if (b != 0) throw std::out_of_range("VecEnv has a single behaviour");
  return m_batch;
}

void VecEnv::applyPendingParams(std::size_t agent) {
  if (!m_paramsPending[agent]) return;
  m_envs[agent]->setParams(m_pendingParams);
  m_paramsPending[agent] = 0;
}

void VecEnv::recycleSummaries() {
  // Last step's summaries hand their term-sum vectors back to the pool (moves, no allocation).
  for (auto& summary : m_batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
  m_batch.finishedEpisodes.clear();
}

void VecEnv::finishEpisode(std::size_t agent, bool truncated) {
  // Report the episode with a borrowed vector, then start the accumulators afresh.
  EpisodeSummary summary;
  if (!m_spareTermSums.empty()) {
    summary.termSums = std::move(m_spareTermSums.back());
    m_spareTermSums.pop_back();
  }
  const auto column = static_cast<Eigen::Index>(agent);
  summary.agent = static_cast<int>(agent);
  summary.episodeReturn = m_episodeReturn[column];
  summary.length = m_episodeLength[agent];
  summary.success = m_episodeSuccess[agent] != 0;
  summary.truncated = truncated;
  summary.termSums = m_termSums.col(column);
  m_batch.finishedEpisodes.push_back(std::move(summary));

  m_episodeReturn[column] = 0.0;
  m_episodeLength[agent] = 0;
  m_episodeSuccess[agent] = 0;
  m_termSums.col(column).setZero();
}

void VecEnv::reset(std::uint64_t seed) {
  // Seed copy i with seed + i the first time, then continue; clear every per-episode record.
  recycleSummaries();
  for (std::size_t i = 0; i < m_envs.size(); ++i) {
    applyPendingParams(i);
    m_envs[i]->reset(m_hasReset ? std::nullopt : std::optional<std::uint64_t>(seed + i), m_resetObservation);
    m_batch.observations.col(static_cast<Eigen::Index>(i)) = m_resetObservation;
  }
  m_batch.rewards.setZero();
  m_batch.rawRewards.setZero();
  std::fill(m_batch.terminated.begin(), m_batch.terminated.end(), 0);
  std::fill(m_batch.truncated.begin(), m_batch.truncated.end(), 0);
  m_batch.finalObservations.setZero();
  m_batch.rewardTerms.setZero();
  m_episodeReturn.setZero();
  std::fill(m_episodeLength.begin(), m_episodeLength.end(), 0);
  std::fill(m_episodeSuccess.begin(), m_episodeSuccess.end(), 0);
  m_termSums.setZero();
  m_hasReset = true;
}

void VecEnv::step() {
  if (!m_hasReset) throw std::logic_error("VecEnv::step() before reset()");
  recycleSummaries();
  const Eigen::Index terms = m_termSums.rows();
  for (std::size_t i = 0; i < m_envs.size(); ++i) {
    const auto column = static_cast<Eigen::Index>(i);
    // Step copy i with its action column; the scene fills every field it knows of.
    m_action = m_batch.actions.col(column);
    m_result.terminated = false;
    m_result.truncated = false;
    m_result.success = false;
    m_result.instability.clear();
    m_envs[i]->step(m_action, m_result);
    if (m_result.rewardTerms.size() != terms) throw std::logic_error("scene reported the wrong number of reward terms");
    // A world that blew up: its step's non-finite numbers count as 0, its last stable observation is final.
    const bool unstable = !m_result.instability.empty();
    if (unstable) {
      if (!std::isfinite(m_result.reward)) m_result.reward = 0.0;
      m_result.rewardTerms = m_result.rewardTerms.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
      m_result.observation = m_batch.observations.col(column);
      m_result.truncated = true;
    }

    // Record the outcome and add it to the episode.
    const auto reward = static_cast<float>(m_result.reward);
    m_batch.rewards[column] = reward;
    m_batch.rawRewards[column] = reward;
    m_batch.terminated[i] = m_result.terminated;
    m_batch.truncated[i] = m_result.truncated;
    m_batch.rewardTerms.col(column) = m_result.rewardTerms;
    m_episodeReturn[column] += m_result.reward;
    ++m_episodeLength[i];
    m_episodeSuccess[i] |= static_cast<std::uint8_t>(m_result.success);
    m_termSums.col(column) += m_result.rewardTerms;

    // An ended episode is reported and the copy starts its next one straight away.
    if (m_result.terminated || m_result.truncated) {
      m_batch.finalObservations.col(column) = m_result.observation;
      finishEpisode(i, m_result.truncated && !m_result.terminated);
      if (unstable) m_batch.finishedEpisodes.back().simUnstable = m_result.instability;
      applyPendingParams(i);
      m_envs[i]->reset(std::nullopt, m_resetObservation);
      m_batch.observations.col(column) = m_resetObservation;
    } else {
      m_batch.observations.col(column) = m_result.observation;
    }
  }
}

void VecEnv::setRewardWeights(int b, const Eigen::VectorXd& weights) {
  behaviour(b);
  if (weights.size() != static_cast<Eigen::Index>(m_info.rewardTerms.size()))
    throw InputError({.key = "reward.weights"}, "expected " + std::to_string(m_info.rewardTerms.size()) +
                                                    " weights, got " + std::to_string(weights.size()));
  for (auto& env : m_envs) env->setRewardWeights(weights);
}

void VecEnv::setSceneParams(const ParamSet& params) {
  m_pendingParams = params;
  std::fill(m_paramsPending.begin(), m_paramsPending.end(), 1);
}

void VecEnv::save(BinaryWriter& out) const {
  // Layout: version, shape, every copy's snapshot, then observations and accumulators.
  out.write<std::uint32_t>(kSaveVersion);
  out.write<std::int64_t>(static_cast<std::int64_t>(m_envs.size()));
  out.write<std::uint8_t>(m_hasReset);
  for (const auto& env : m_envs) out.writeBlob(env->snapshot());
  out.writeMatrix(m_batch.observations);
  out.writeMatrix(m_episodeReturn);
  out.writeVector(m_episodeLength);
  out.writeVector(m_episodeSuccess);
  out.writeMatrix(m_termSums);
}

void VecEnv::load(BinaryReader& in) {
  // Read and check everything before touching the copies.
  if (in.read<std::uint32_t>() != kSaveVersion) in.corrupt("vec env version");
  const auto count = in.read<std::int64_t>();
  if (count != static_cast<std::int64_t>(m_envs.size()))
    in.corrupt("vec env has " + std::to_string(count) + " copies, expected " + std::to_string(m_envs.size()));
  const bool hasReset = in.read<std::uint8_t>() != 0;
  std::vector<std::string> snapshots;
  for (std::size_t i = 0; i < m_envs.size(); ++i) snapshots.push_back(in.readString());
  auto observations = in.readMatrix<Eigen::MatrixXf>(m_batch.observations.rows(), m_batch.observations.cols());
  auto episodeReturn = in.readMatrix<Eigen::VectorXd>(m_episodeReturn.size(), 1);
  auto episodeLength = in.readVector<long long>(m_envs.size());
  auto episodeSuccess = in.readVector<std::uint8_t>(m_envs.size());
  auto termSums = in.readMatrix<Eigen::MatrixXd>(m_termSums.rows(), m_termSums.cols());
  if (episodeLength.size() != m_envs.size() || episodeSuccess.size() != m_envs.size()) in.corrupt("accumulators");

  // Commit: copies first (they validate their own snapshots), then our records.
  for (std::size_t i = 0; i < m_envs.size(); ++i) m_envs[i]->restore(snapshots[i]);
  recycleSummaries();
  m_batch.observations = observations;
  m_episodeReturn = episodeReturn;
  m_episodeLength = std::move(episodeLength);
  m_episodeSuccess = std::move(episodeSuccess);
  m_termSums = termSums;
  std::fill(m_batch.terminated.begin(), m_batch.terminated.end(), 0);
  std::fill(m_batch.truncated.begin(), m_batch.truncated.end(), 0);
  m_hasReset = hasReset;
}

}  // namespace dojo::core
