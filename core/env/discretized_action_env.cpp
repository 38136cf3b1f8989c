// DiscretizedActionEnv: the learner's discrete actions become the inner env's Box actions.
//  1. The behaviour keeps everything but its action space, which becomes the discretized one.
//  2. Before each inner step every agent's indices are mapped by the ActionDiscretizer; all else
//     is copied back from the inner batch (same sizes, so stepping allocates nothing).
#include "core/env/discretized_action_env.h"

#include <stdexcept>
#include <utility>

namespace dojo::core {

DiscretizedActionEnv::DiscretizedActionEnv(std::unique_ptr<AgentBatchEnv> inner, const ActionDiscretization& options)
    : m_inner(std::move(inner)) {
  if (!m_inner) throw std::invalid_argument("DiscretizedActionEnv needs an env to wrap");
  m_behaviours.reserve(static_cast<std::size_t>(m_inner->numBehaviours()));
  for (int b = 0; b < m_inner->numBehaviours(); ++b) {
    const BehaviourInfo& source = m_inner->behaviour(b);
    Behaviour behaviour{ActionDiscretizer(source.actionSpace, options), source, m_inner->batch(b)};
    behaviour.info.actionSpace = behaviour.map.space();
    behaviour.batch.actions.setZero(behaviour.map.space().flatSize(), source.numAgents);
    m_behaviours.push_back(std::move(behaviour));
  }
}

void DiscretizedActionEnv::reset(std::uint64_t seed) {
  m_inner->reset(seed);
  for (int b = 0; b < numBehaviours(); ++b)
    copyBatch(m_behaviours[static_cast<std::size_t>(b)].batch, m_inner->batch(b));
}

void DiscretizedActionEnv::step() {
  // Indices → Box values per agent, then the inner step.
  for (int b = 0; b < numBehaviours(); ++b) {
    const Behaviour& behaviour = m_behaviours[static_cast<std::size_t>(b)];
    AgentBatch& inner = m_inner->batch(b);
    for (Eigen::Index i = 0; i < behaviour.batch.actions.cols(); ++i)
      behaviour.map.toBox(behaviour.batch.actions.col(i), inner.actions.col(i));
  }
  m_inner->step();
  for (int b = 0; b < numBehaviours(); ++b)
    copyBatch(m_behaviours[static_cast<std::size_t>(b)].batch, m_inner->batch(b));
}

void DiscretizedActionEnv::copyBatch(AgentBatch& outer, const AgentBatch& inner) const {
  // Everything but the actions the learner writes.
  outer.observations = inner.observations;
  outer.rewards = inner.rewards;
  outer.terminated = inner.terminated;
  outer.truncated = inner.truncated;
  outer.finalObservations = inner.finalObservations;
  outer.rewardTerms = inner.rewardTerms;
  outer.rawRewards = inner.rawRewards;
  outer.finishedEpisodes = inner.finishedEpisodes;
}

}  // namespace dojo::core
