#pragma once
// Gymnasium's hand-written LunarLander controller (`heuristic` in lunar_lander.py), and the
// statistical gate that runs it over many seeds.

#include <cstdint>

#include <Eigen/Core>

#include "scenes/lunar_lander/lunar_lander_env.h"

namespace dojo::scenes::lunar {

/// The heuristic's action for an observation: Discrete index 0…3 in [0], or the two continuous
/// throttles. `observation` is the env's float32 observation.
void heuristicAction(const Eigen::VectorXf& observation, bool continuous, Eigen::VectorXf& action);

/// How an episode ended.
enum class EpisodeEnd { Rest, Crash, Timeout };

/// One heuristic episode: its return, length and ending.
struct HeuristicEpisode {
  double episodeReturn = 0.0;
  int length = 0;
  EpisodeEnd end = EpisodeEnd::Timeout;
};

/// Runs the heuristic on `env` from reset(seed) for at most `maxSteps` steps.
HeuristicEpisode runHeuristicEpisode(LunarLanderEnv& env, std::uint64_t seed, int maxSteps = 1000);

/// Summary of the heuristic over seeds first … first + count − 1.
struct HeuristicGateStats {
  int episodes = 0;
  double meanReturn = 0.0, stdReturn = 0.0;  // population SD, as numpy's std
  double rateAtLeast200 = 0.0;
  double meanLength = 0.0;
  int rests = 0, crashes = 0, timeouts = 0;
};

/// The heuristic over `count` seeds from `first`, in the given mode (default physics, no wind).
HeuristicGateStats runHeuristicGate(bool continuous, std::uint64_t first, int count);

}  // namespace dojo::scenes::lunar
