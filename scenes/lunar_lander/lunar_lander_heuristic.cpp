// The heuristic controller of gymnasium/envs/box2d/lunar_lander.py: aim the hull towards the pad
// centre, hover at a height proportional to the horizontal offset, and after touchdown only damp
// the fall. Arithmetic in double from the float32 observation.
#include "scenes/lunar_lander/lunar_lander_heuristic.h"

#include <algorithm>
#include <cmath>

namespace dojo::scenes::lunar {

void heuristicAction(const Eigen::VectorXf& o, bool continuous, Eigen::VectorXf& action) {
  const double s[8] = {o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7]};
  // Angle target points towards the centre, at most ±0.4 rad; hover target grows with the offset.
  double angleTarget = s[0] * 0.5 + s[2] * 1.0;
  angleTarget = std::clamp(angleTarget, -0.4, 0.4);
  const double hoverTarget = 0.55 * std::abs(s[0]);
  double angleTodo = (angleTarget - s[4]) * 0.5 - s[5] * 1.0;
  double hoverTodo = (hoverTarget - s[1]) * 0.5 - s[3] * 0.5;
  // With a leg down, only slow the fall.
  if (s[6] != 0.0 || s[7] != 0.0) {
    angleTodo = 0;
    hoverTodo = -s[3] * 0.5;
  }
  if (continuous) {
    action.resize(2);
    action[0] = static_cast<float>(std::clamp(hoverTodo * 20 - 1, -1.0, 1.0));
    action[1] = static_cast<float>(std::clamp(-angleTodo * 20, -1.0, 1.0));
    return;
  }
  int a = 0;
  if (hoverTodo > std::abs(angleTodo) && hoverTodo > 0.05)
    a = 2;
  else if (angleTodo < -0.05)
    a = 3;
  else if (angleTodo > +0.05)
    a = 1;
  action.resize(1);
  action[0] = static_cast<float>(a);
}

HeuristicEpisode runHeuristicEpisode(LunarLanderEnv& env, std::uint64_t seed, int maxSteps) {
  HeuristicEpisode episode;
  Eigen::VectorXf observation, action;
  core::StepResult result;
  env.reset(seed, observation);
  const bool continuous = env.config().continuous;
  for (int t = 0; t < maxSteps; ++t) {
    heuristicAction(observation, continuous, action);
    env.step(action, result);
    episode.episodeReturn += result.reward;
    ++episode.length;
    observation = result.observation;
    if (result.terminated) {
      episode.end = result.rewardTerms[LunarLanderEnv::kRest] > 0.0 ? EpisodeEnd::Rest : EpisodeEnd::Crash;
      return episode;
    }
  }
  episode.end = EpisodeEnd::Timeout;
  return episode;
}

HeuristicGateStats runHeuristicGate(bool continuous, std::uint64_t first, int count) {
  LunarLanderConfig config;
  config.continuous = continuous;
  LunarLanderEnv env(config);
  HeuristicGateStats stats;
  double sum = 0.0, sumSquares = 0.0, lengths = 0.0;
  int solved = 0;
  for (int k = 0; k < count; ++k) {
    const HeuristicEpisode e = runHeuristicEpisode(env, first + static_cast<std::uint64_t>(k), config.maxEpisodeSteps);
    sum += e.episodeReturn;
    sumSquares += e.episodeReturn * e.episodeReturn;
    lengths += e.length;
    solved += e.episodeReturn >= 200.0;
    stats.rests += e.end == EpisodeEnd::Rest;
    stats.crashes += e.end == EpisodeEnd::Crash;
    stats.timeouts += e.end == EpisodeEnd::Timeout;
  }
  stats.episodes = count;
  if (count > 0) {
    stats.meanReturn = sum / count;
    stats.stdReturn = std::sqrt(std::max(0.0, sumSquares / count - stats.meanReturn * stats.meanReturn));
    stats.rateAtLeast200 = static_cast<double>(solved) / count;
    stats.meanLength = lengths / count;
  }
  return stats;
}

}  // namespace dojo::scenes::lunar
