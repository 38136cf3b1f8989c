// VecNormalize: running normalization of observations and rewards, after Stable-Baselines3's
// VecNormalize (itself after OpenAI Baselines).
//
// 1. Per behaviour: RunningMeanStd of observations (dim = observation size) and of the discounted
//    return (dim 1), both starting with pseudo-count 1e-4.
// 2. After each inner step (training only): observation statistics absorb the batch of new
//    observations (for finished agents: the next episode's first observation, as SB3);
//    returns ← γ·returns + reward and the return statistics absorb them.
// 3. Observations, and finalObservations of finished agents, become
//    clip((x − mean) / sqrt(var + ε), ±clip_obs); rewards become clip(r / sqrt(var_ret + ε), ±clip_reward).
// 4. The return of an agent whose episode ended restarts at 0.
// 5. rawRewards, rewardTerms and EpisodeSummary pass through unchanged; the episode summaries are
//    handed back and forth with the inner env (swap) so their pooled buffers are never reallocated.
// 6. With training off nothing is updated, so evaluation sees frozen statistics.
#include "core/env/vec_normalize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/base/binary_io.h"

namespace dojo::core {
namespace {
constexpr std::uint32_t kSaveVersion = 1;
}

VecNormalize::VecNormalize(std::unique_ptr<AgentBatchEnv> inner, NormalizeOptions options)
    : m_inner(std::move(inner)), m_options(options) {
  if (!m_inner) throw std::invalid_argument("VecNormalize needs an env to wrap");
  if (!(options.clipObs > 0.0)) throw InputError({.key = "clip_obs"}, "must be positive");
  if (!(options.clipReward > 0.0)) throw InputError({.key = "clip_reward"}, "must be positive");
  if (!(options.gamma >= 0.0 && options.gamma <= 1.0)) throw InputError({.key = "gamma"}, "must lie in [0, 1]");
  if (!(options.epsilon > 0.0)) throw InputError({.key = "epsilon"}, "must be positive");

  // Each behaviour: its own statistics and a batch shaped like the inner one.
  for (int b = 0; b < m_inner->numBehaviours(); ++b) {
    const BehaviourInfo& inner = m_inner->behaviour(b);
    if (options.observation && inner.observationSpace.kind != Space::Kind::Box)
      throw InputError({.key = "trainer.normalize_observation"},
                       "behaviour '" + inner.name + "' has a " + inner.observationSpace.describe() +
                           " observation space; only Box observations can be normalized");
    const int dim = inner.observationSpace.flatSize();
    Behaviour behaviour{inner,
                        m_inner->batch(b),
                        RunningMeanStd(std::max(dim, 1)),
                        RunningMeanStd(1),
                        Eigen::MatrixXd::Zero(1, inner.numAgents),
                        Eigen::VectorXd()};
    if (options.observation)
      behaviour.info.observationSpace =
          Space::box(Eigen::VectorXf::Constant(dim, static_cast<float>(-options.clipObs)),
                     Eigen::VectorXf::Constant(dim, static_cast<float>(options.clipObs)), inner.observationSpace.shape);
    behaviour.batch.finishedEpisodes.clear();
    behaviour.batch.finishedEpisodes.reserve(static_cast<std::size_t>(inner.numAgents));
    refreshStd(behaviour);
    m_behaviours.push_back(std::move(behaviour));
  }
}

void VecNormalize::refreshStd(Behaviour& behaviour) const {
  behaviour.obsStd = (behaviour.obsRms.var().array() + m_options.epsilon).sqrt().matrix();
}

void VecNormalize::normalizeColumn(const Behaviour& behaviour, const Eigen::MatrixXf& raw, Eigen::MatrixXf& out,
                                   Eigen::Index column) const {
  // (x − mean) / sqrt(var + ε) in double, clipped, stored as float.
  if (!m_options.observation) {
    out.col(column) = raw.col(column);
    return;
  }
  const double clip = m_options.clipObs;
  for (Eigen::Index k = 0; k < raw.rows(); ++k) {
    const double z = (static_cast<double>(raw(k, column)) - behaviour.obsRms.mean()[k]) / behaviour.obsStd[k];
    out(k, column) = static_cast<float>(std::clamp(z, -clip, clip));
  }
}

void VecNormalize::normalizeAll(const Behaviour& behaviour, const Eigen::MatrixXf& raw, Eigen::MatrixXf& out) const {
  for (Eigen::Index j = 0; j < raw.cols(); ++j) normalizeColumn(behaviour, raw, out, j);
}

void VecNormalize::reset(std::uint64_t seed) {
  // Give the inner env its summary list back so it recycles the pooled buffers.
  for (int b = 0; b < numBehaviours(); ++b)
    std::swap(m_behaviours[static_cast<std::size_t>(b)].batch.finishedEpisodes, m_inner->batch(b).finishedEpisodes);
  m_inner->reset(seed);

  // Fresh returns; the first observations count as a batch of samples (training only).
  for (int b = 0; b < numBehaviours(); ++b) {
    Behaviour& behaviour = m_behaviours[static_cast<std::size_t>(b)];
    AgentBatch& inner = m_inner->batch(b);
    AgentBatch& outer = behaviour.batch;
    behaviour.returns.setZero();
    if (m_training && m_options.observation) {
      behaviour.obsRms.update(inner.observations);
      refreshStd(behaviour);
    }
    normalizeAll(behaviour, inner.observations, outer.observations);
    outer.finalObservations.setZero();
    outer.rewards.setZero();
    outer.rawRewards.setZero();
    outer.rewardTerms.setZero();
    std::fill(outer.terminated.begin(), outer.terminated.end(), 0);
    std::fill(outer.truncated.begin(), outer.truncated.end(), 0);
  }
}

void VecNormalize::step() {
  // Hand actions (and the summary list to recycle) to the inner env, step it, then translate.
  for (int b = 0; b < numBehaviours(); ++b) {
    AgentBatch& outer = m_behaviours[static_cast<std::size_t>(b)].batch;
    AgentBatch& inner = m_inner->batch(b);
    inner.actions = outer.actions;
    std::swap(outer.finishedEpisodes, inner.finishedEpisodes);
  }
  m_inner->step();
  for (int b = 0; b < numBehaviours(); ++b) takeStep(m_behaviours[static_cast<std::size_t>(b)], m_inner->batch(b));
}

void VecNormalize::takeStep(Behaviour& behaviour, AgentBatch& inner) {
  AgentBatch& outer = behaviour.batch;
  // Unnormalized facts pass through (same sizes, so no allocation).
  std::swap(outer.finishedEpisodes, inner.finishedEpisodes);
  outer.terminated = inner.terminated;
  outer.truncated = inner.truncated;
  outer.rewardTerms = inner.rewardTerms;
  outer.rawRewards = inner.rawRewards;

  // Observation statistics first, then normalize with the updated ones.
  if (m_training && m_options.observation) {
    behaviour.obsRms.update(inner.observations);
    refreshStd(behaviour);
  }
  normalizeAll(behaviour, inner.observations, outer.observations);

  // Discounted returns feed the return statistics; rewards are scaled by their std.
  if (m_training) {
    behaviour.returns = behaviour.returns * m_options.gamma + inner.rewards.cast<double>().transpose();
    behaviour.returnRms.update(behaviour.returns);
  }
  const double returnStd = std::sqrt(behaviour.returnRms.var()[0] + m_options.epsilon);
  const double clip = m_options.clipReward;
  for (Eigen::Index i = 0; i < inner.rewards.size(); ++i)
    outer.rewards[i] =
        m_options.reward ? static_cast<float>(std::clamp(inner.rewards[i] / returnStd, -clip, clip)) : inner.rewards[i];

  // Finished agents: normalized final observation, return restarts.
  for (Eigen::Index i = 0; i < inner.rewards.size(); ++i) {
    const auto agent = static_cast<std::size_t>(i);
    if (!inner.terminated[agent] && !inner.truncated[agent]) continue;
    normalizeColumn(behaviour, inner.finalObservations, outer.finalObservations, i);
    behaviour.returns(0, i) = 0.0;
  }
}

NormalizerStatistics VecNormalize::statistics(int b) const {
  const Behaviour& behaviour = m_behaviours.at(static_cast<std::size_t>(b));
  NormalizerStatistics stats;
  stats.normalizeObservation = m_options.observation;
  stats.obsMean = behaviour.obsRms.mean();
  stats.obsVar = behaviour.obsRms.var();
  stats.obsCount = behaviour.obsRms.count();
  stats.clipObs = m_options.clipObs;
  stats.normalizeReward = m_options.reward;
  stats.returnMean = behaviour.returnRms.mean()[0];
  stats.returnVar = behaviour.returnRms.var()[0];
  stats.returnCount = behaviour.returnRms.count();
  stats.clipReward = m_options.clipReward;
  stats.gamma = m_options.gamma;
  stats.epsilon = m_options.epsilon;
  return stats;
}

void VecNormalize::setStatistics(int b, const NormalizerStatistics& stats) {
  Behaviour& behaviour = m_behaviours.at(static_cast<std::size_t>(b));
  behaviour.obsRms.set(stats.obsMean, stats.obsVar, stats.obsCount);
  behaviour.returnRms.set(Eigen::VectorXd::Constant(1, stats.returnMean), Eigen::VectorXd::Constant(1, stats.returnVar),
                          stats.returnCount);
  refreshStd(behaviour);
}

void VecNormalize::save(BinaryWriter& out) const {
  // Inner state first, then per behaviour: statistics, returns, current normalized observations.
  m_inner->save(out);
  out.write<std::uint32_t>(kSaveVersion);
  out.write<std::int32_t>(static_cast<std::int32_t>(m_behaviours.size()));
  for (const Behaviour& behaviour : m_behaviours) {
    behaviour.obsRms.save(out);
    behaviour.returnRms.save(out);
    out.writeMatrix(behaviour.returns);
    out.writeMatrix(behaviour.batch.observations);
  }
}

void VecNormalize::load(BinaryReader& in) {
  for (int b = 0; b < numBehaviours(); ++b)
    std::swap(m_behaviours[static_cast<std::size_t>(b)].batch.finishedEpisodes, m_inner->batch(b).finishedEpisodes);
  m_inner->load(in);
  if (in.read<std::uint32_t>() != kSaveVersion) in.corrupt("normalizer version");
  if (in.read<std::int32_t>() != static_cast<std::int32_t>(m_behaviours.size())) in.corrupt("normalizer behaviours");
  for (Behaviour& behaviour : m_behaviours) {
    behaviour.obsRms.load(in);
    behaviour.returnRms.load(in);
    behaviour.returns = in.readMatrix<Eigen::MatrixXd>(1, behaviour.returns.cols());
    behaviour.batch.observations =
        in.readMatrix<Eigen::MatrixXf>(behaviour.batch.observations.rows(), behaviour.batch.observations.cols());
    refreshStd(behaviour);
    std::fill(behaviour.batch.terminated.begin(), behaviour.batch.terminated.end(), 0);
    std::fill(behaviour.batch.truncated.begin(), behaviour.batch.truncated.end(), 0);
  }
}

VecNormalize* findNormalizer(AgentBatchEnv& env) { return dynamic_cast<VecNormalize*>(&env); }

}  // namespace dojo::core
