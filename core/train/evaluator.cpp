#include "core/train/evaluator.h"

#include <cmath>
#include <stdexcept>

#include "core/env/vec_normalize.h"

namespace dojo::core {

bool isBetterEvaluation(const EvalResult& candidate, const std::optional<EvalResult>& best) {
  if (!best) return true;
  if (candidate.definesSuccess && best->definesSuccess && candidate.successRate != best->successRate)
    return candidate.successRate > best->successRate;
  return candidate.meanReturn > best->meanReturn;
}

Evaluator::Evaluator(EnvMaker makeEnv) : m_makeEnv(std::move(makeEnv)) {
  if (!m_makeEnv) throw std::invalid_argument("Evaluator: no env maker");
}

EvalResult Evaluator::evaluate(const std::vector<rl::Algorithm*>& learners, int episodes, std::uint64_t seed,
                               AgentBatchEnv* training, const std::function<bool()>& abort) {
  // A fresh env, so the seeded reset below fixes every episode start.
  const std::unique_ptr<AgentBatchEnv> env = m_makeEnv();
  const int behaviours = env->numBehaviours();
  if (static_cast<int>(learners.size()) != behaviours)
    throw std::invalid_argument("Evaluator: one learner per behaviour");

  // Use the training normalizer's statistics, frozen, so inputs look as the learners know them.
  if (VecNormalize* normalizer = findNormalizer(*env)) {
    normalizer->setTraining(false);
    if (VecNormalize* source = training ? findNormalizer(*training) : nullptr)
      for (int b = 0; b < behaviours; ++b) normalizer->setStatistics(b, source->statistics(b));
  }

  // Spread the wanted episodes over each behaviour's agents.
  m_wanted.assign(static_cast<std::size_t>(behaviours), {});
  long long remaining = 0;
  for (int b = 0; b < behaviours; ++b) {
    const int agents = env->behaviour(b).numAgents;
    for (int i = 0; i < agents; ++i) {
      m_wanted[static_cast<std::size_t>(b)].push_back((episodes + i) / agents);
      remaining += (episodes + i) / agents;
    }
  }
  m_returns.clear();
  m_lengths.clear();
  int successes = 0;
  bool definesSuccess = false;
  for (int b = 0; b < behaviours; ++b) definesSuccess = definesSuccess || env->behaviour(b).definesSuccess;

  // Step every behaviour with its deterministic policy; keep the first wanted episodes of each agent.
  env->reset(seed);
  while (remaining > 0) {
    if (abort && abort()) break;
    for (int b = 0; b < behaviours; ++b) {
      AgentBatch& batch = env->batch(b);
      learners[static_cast<std::size_t>(b)]->predict(batch.observations, batch.actions);
    }
    env->step();
    for (int b = 0; b < behaviours; ++b)
      for (const EpisodeSummary& episode : env->batch(b).finishedEpisodes) {
        int& wanted = m_wanted[static_cast<std::size_t>(b)][static_cast<std::size_t>(episode.agent)];
        if (wanted <= 0) continue;
        --wanted;
        --remaining;
        m_returns.push_back(episode.episodeReturn);
        m_lengths.push_back(static_cast<double>(episode.length));
        successes += episode.success ? 1 : 0;
      }
  }

  // Mean and population standard deviation, as numpy computes them.
  EvalResult result;
  result.episodes = static_cast<int>(m_returns.size());
  result.definesSuccess = definesSuccess;
  if (result.episodes == 0) return result;
  const double n = static_cast<double>(result.episodes);
  double sum = 0.0, sumLength = 0.0;
  for (std::size_t i = 0; i < m_returns.size(); ++i) {
    sum += m_returns[i];
    sumLength += m_lengths[i];
  }
  result.meanReturn = sum / n;
  double squares = 0.0;
  for (double r : m_returns) squares += (r - result.meanReturn) * (r - result.meanReturn);
  result.stdReturn = std::sqrt(squares / n);
  result.meanLength = sumLength / n;
  result.successRate = successes / n;
  return result;
}

}  // namespace dojo::core
