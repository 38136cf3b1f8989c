#include "core/train/episode_tally.h"

#include "core/env/agent_batch_env.h"

namespace dojo::core {

void EpisodeTally::onStep(const AgentBatchEnv& env, long long step) {
  // AgentBatchEnv hands out its batches only non-const; this reads the step's rewards and ends.
  auto& batch = const_cast<AgentBatchEnv&>(env).batch(m_behaviour);
  std::lock_guard lock(m_mutex);
  m_state.steps = step;
  ++m_state.episodeSteps;
  m_state.episodeReturn += static_cast<double>(batch.rawRewards(m_agent));

  // An episode of the followed agent that ended at this step closes with its logged return.
  for (const EpisodeSummary& episode : batch.finishedEpisodes) {
    if (episode.agent != m_agent) continue;
    ++m_state.finishedEpisodes;
    m_state.lastReturn = episode.episodeReturn;
    if (env.behaviour(m_behaviour).definesSuccess) m_state.lastSuccess = episode.success;
    m_returnSum += episode.episodeReturn;
    m_state.meanReturn = m_returnSum / static_cast<double>(m_state.finishedEpisodes);
    m_state.episodeSteps = 0;
    m_state.episodeReturn = 0.0;
  }
}

EpisodeTallyState EpisodeTally::state() const {
  std::lock_guard lock(m_mutex);
  return m_state;
}

}  // namespace dojo::core
