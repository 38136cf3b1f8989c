// RewardEditEnv: the run's reward edits over another AgentBatchEnv.
//  1. A terminal reward is a reward term: `terminal` is 1 where the inner step set `terminated`
//     (Gymnasium's terminal state; a time-limit truncation alone does not count, a crash on the
//     limit's step does), weighted like any term, so rewards, rawRewards, episode returns and term
//     sums all carry it.
//  2. The learner's reward is then scaled by reward_scale and clipped to ±reward_bound (when > 0);
//     rawRewards and the episode summaries keep the unscaled values, as VecNormalize leaves them.
//  3. Everything else passes through; buffers keep their sizes, so stepping allocates nothing.
#include "core/env/reward_edit_env.h"

#include <algorithm>
#include <utility>

#include "core/base/input_error.h"

namespace dojo::core {

RewardEditEnv::RewardEditEnv(std::unique_ptr<AgentBatchEnv> inner, const RewardEdits& edits)
    : m_inner(std::move(inner)), m_edits(edits), m_addsTerm(edits.terminalReward != 0.0) {
  if (!(edits.rewardScale > 0.0))
    throw InputError({.key = "trainer.reward_scale"},
                     "must be greater than 0, got " + std::to_string(edits.rewardScale));
  if (!(edits.rewardBound >= 0.0))
    throw InputError({.key = "trainer.reward_bound"}, "must be 0 or more, got " + std::to_string(edits.rewardBound));
  m_behaviours.resize(static_cast<std::size_t>(m_inner->numBehaviours()));
  for (int b = 0; b < m_inner->numBehaviours(); ++b) {
    Behaviour& behaviour = m_behaviours[static_cast<std::size_t>(b)];
    behaviour.info = m_inner->behaviour(b);
    behaviour.terminalWeight = edits.terminalReward;
    if (m_addsTerm) {
      // The terminal term joins the behaviour's declared terms.
      for (const auto& term : behaviour.info.rewardTerms)
        if (term.key == kTerminalTermKey)
          throw InputError({.key = "trainer.terminal_reward"},
                           "behaviour '" + behaviour.info.name + "' already has a reward term named 'terminal'");
      behaviour.info.rewardTerms.push_back(
          {.key = kTerminalTermKey,
           .label = "Terminal",
           .help = "1 on a step that ends the episode in a terminal state (not a time-limit truncation).",
           .defaultWeight = edits.terminalReward});
    }
    AgentBatch& outer = behaviour.batch;
    const AgentBatch& source = m_inner->batch(b);
    outer = source;
    outer.rewardTerms.setZero(static_cast<Eigen::Index>(behaviour.info.rewardTerms.size()), source.rewardTerms.cols());
  }
}

void RewardEditEnv::reset(std::uint64_t seed) {
  m_inner->reset(seed);
  for (int b = 0; b < numBehaviours(); ++b) {
    Behaviour& behaviour = m_behaviours[static_cast<std::size_t>(b)];
    copyBatch(behaviour, m_inner->batch(b));
  }
}

void RewardEditEnv::step() {
  // Hand the actions (and the summary list to recycle) to the inner env, step it, then edit.
  for (int b = 0; b < numBehaviours(); ++b) {
    AgentBatch& outer = m_behaviours[static_cast<std::size_t>(b)].batch;
    AgentBatch& inner = m_inner->batch(b);
    inner.actions = outer.actions;
  }
  m_inner->step();
  for (int b = 0; b < numBehaviours(); ++b) copyBatch(m_behaviours[static_cast<std::size_t>(b)], m_inner->batch(b));
}

void RewardEditEnv::copyBatch(Behaviour& behaviour, AgentBatch& inner) const {
  AgentBatch& outer = behaviour.batch;
  // Facts the edits do not touch pass through (same sizes, so no allocation).
  outer.observations = inner.observations;
  outer.finalObservations = inner.finalObservations;
  outer.terminated = inner.terminated;
  outer.truncated = inner.truncated;
  outer.rawRewards = inner.rawRewards;
  outer.rewardTerms.topRows(inner.rewardTerms.rows()) = inner.rewardTerms;

  // The terminal term and its weighted value, in rewards, rawRewards and the term matrix.
  outer.rewards = inner.rewards;
  if (m_addsTerm) {
    const Eigen::Index row = inner.rewardTerms.rows();
    for (Eigen::Index i = 0; i < outer.rewards.size(); ++i) {
      const bool terminal = inner.terminated[static_cast<std::size_t>(i)] != 0;
      outer.rewardTerms(row, i) = terminal ? 1.0 : 0.0;
      if (!terminal) continue;
      outer.rewards[i] += static_cast<float>(behaviour.terminalWeight);
      outer.rawRewards[i] += static_cast<float>(behaviour.terminalWeight);
    }
  }

  // Episode summaries: the terminal term's sum and its share of the return.
  outer.finishedEpisodes.resize(inner.finishedEpisodes.size());
  for (std::size_t k = 0; k < inner.finishedEpisodes.size(); ++k) {
    const EpisodeSummary& source = inner.finishedEpisodes[k];
    EpisodeSummary& summary = outer.finishedEpisodes[k];
    summary.agent = source.agent;
    summary.episodeReturn = source.episodeReturn;
    summary.length = source.length;
    summary.success = source.success;
    summary.truncated = source.truncated;
    summary.termSums.resize(static_cast<Eigen::Index>(behaviour.info.rewardTerms.size()));
    summary.termSums.head(source.termSums.size()) = source.termSums;
    if (m_addsTerm) {
      const bool terminal = inner.terminated[static_cast<std::size_t>(source.agent)] != 0;
      summary.termSums[source.termSums.size()] = terminal ? 1.0 : 0.0;
      if (terminal) summary.episodeReturn += behaviour.terminalWeight;
    }
  }

  // The learner's view: scaled, then bounded.
  const auto scale = static_cast<float>(m_edits.rewardScale);
  const auto bound = static_cast<float>(m_edits.rewardBound);
  for (Eigen::Index i = 0; i < outer.rewards.size(); ++i) {
    outer.rewards[i] *= scale;
    if (bound > 0.0f) outer.rewards[i] = std::clamp(outer.rewards[i], -bound, bound);
  }
}

void RewardEditEnv::setRewardWeights(int b, const Eigen::VectorXd& weights) {
  // The inner env's weights, and the terminal weight when this behaviour's vector carries it.
  Behaviour& behaviour = m_behaviours.at(static_cast<std::size_t>(b));
  const auto innerTerms = static_cast<Eigen::Index>(m_inner->behaviour(b).rewardTerms.size());
  if (m_addsTerm && weights.size() == innerTerms + 1) {
    behaviour.terminalWeight = weights[innerTerms];
    m_inner->setRewardWeights(b, weights.head(innerTerms));
  } else {
    m_inner->setRewardWeights(b, weights);
  }
}

}  // namespace dojo::core
