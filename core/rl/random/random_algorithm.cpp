// The controls of Belton, "The Limits of Classical Conditioning" (section 5.1): "a random policy in
// which the agent takes a random action at each timestep" and "a random action that does not cause
// a collision into a wall".
//  1. random: a uniform sample of the action space per agent and step.
//  2. random_wall_aware: reads each action's blocked flag from the current observation (the maze's
//     frame 0) and draws uniformly among the open actions; if all are blocked, among all.
//  3. predict() draws from a second stream so evaluation never shifts the training stream.
#include "core/rl/random/random_algorithm.h"

#include "core/base/input_error.h"
#include "core/env/rng_state_io.h"
#include "core/rl/common/algorithm_entry_helpers.h"
#include "core/rl/common/learner_state.h"

namespace dojo::rl {

RandomAlgorithm::RandomAlgorithm(const BehaviourInfo& behaviour, std::uint64_t seed)
    : m_actionSpace(behaviour.actionSpace),
      m_params(core::paramSetOf(RandomConfig{})),
      m_rng(seed),
      m_evalRng(seed ^ 0x5DEECE66Dull) {}

void RandomAlgorithm::draw(core::Rng& rng, int agents, Eigen::MatrixXf& actions) const {
  actions.resize(m_actionSpace.flatSize(), agents);
  if (m_actionSpace.kind == core::Space::Kind::Discrete) {
    // The common case without a temporary vector.
    const auto n = static_cast<std::uint64_t>(m_actionSpace.nvec.at(0));
    for (int i = 0; i < agents; ++i) actions(0, i) = static_cast<float>(rng.integer(n));
    return;
  }
  for (int i = 0; i < agents; ++i) actions.col(i) = m_actionSpace.sample(rng);
}

void RandomAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  draw(m_rng, static_cast<int>(observations.cols()), actions);
}

void RandomAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  draw(m_evalRng, static_cast<int>(observations.cols()), actions);
}

void RandomAlgorithm::save(core::BinaryWriter& out) const {
  writeStateHeader(out, "random", 1);
  core::writeRngState(out, m_rng);
  core::writeRngState(out, m_evalRng);
}

void RandomAlgorithm::load(core::BinaryReader& in) {
  readStateHeader(in, "random", {0, 1});  // 0: the bare tag of the same layout
  core::Rng rng, evalRng;
  core::readRngState(in, rng);
  core::readRngState(in, evalRng);
  m_rng = rng;
  m_evalRng = evalRng;
}

RandomWallAwareAlgorithm::RandomWallAwareAlgorithm(const RandomWallAwareConfig& config, const BehaviourInfo& behaviour,
                                                   std::uint64_t seed)
    : m_config(config), m_params(core::paramSetOf(config)), m_rng(seed), m_evalRng(seed ^ 0x5DEECE66Dull) {
  const int actions = behaviour.actionSpace.nvec.at(0);
  const int features = behaviour.observationSpace.flatSize();
  if (static_cast<int>(config.blockedIndex.size()) != actions)
    throw core::InputError({.key = "algorithm.blocked_index"}, "needs one index per action (" +
                                                                   std::to_string(actions) + "), got " +
                                                                   std::to_string(config.blockedIndex.size()));
  for (int index : config.blockedIndex)
    if (index < 0 || index >= features)
      throw core::InputError(
          {.key = "algorithm.blocked_index"},
          "index " + std::to_string(index) + " is outside the observation (size " + std::to_string(features) + ")");
  m_open.reserve(static_cast<std::size_t>(actions));
}

void RandomWallAwareAlgorithm::draw(core::Rng& rng, const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  const int n = static_cast<int>(m_config.blockedIndex.size());
  actions.resize(1, observations.cols());
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    // Collect the open actions, then draw one.
    m_open.clear();
    for (int a = 0; a < n; ++a)
      if (observations(m_config.blockedIndex[static_cast<std::size_t>(a)], i) < m_config.blockedThreshold)
        m_open.push_back(a);
    const int choice = m_open.empty() ? static_cast<int>(rng.integer(static_cast<std::uint64_t>(n)))
                                      : m_open[static_cast<std::size_t>(rng.integer(m_open.size()))];
    actions(0, i) = static_cast<float>(choice);
  }
}

void RandomWallAwareAlgorithm::act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  draw(m_rng, observations, actions);
}

void RandomWallAwareAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  draw(m_evalRng, observations, actions);
}

void RandomWallAwareAlgorithm::setParams(const ParamSet& params) {
  core::applyLiveEdits(m_config, params);
  m_params = core::paramSetOf(m_config);
}

void RandomWallAwareAlgorithm::save(core::BinaryWriter& out) const {
  writeStateHeader(out, "random_wall_aware", 1);
  core::writeRngState(out, m_rng);
  core::writeRngState(out, m_evalRng);
}

void RandomWallAwareAlgorithm::load(core::BinaryReader& in) {
  readStateHeader(in, "random_wall_aware", {0, 1});  // 0: the bare tag of the same layout
  core::Rng rng, evalRng;
  core::readRngState(in, rng);
  core::readRngState(in, evalRng);
  m_rng = rng;
  m_evalRng = evalRng;
}

void registerRandom(AlgorithmRegistry& registry) {
  registry.add(
      {.id = "random",
       .displayName = "Random actions",
       .description = "Control: a uniformly random action every step; learns nothing.",
       .paramSpecs = [] { return core::paramSpecsOf<RandomConfig>(); },
       .supports = [](const core::Space&, const core::Space&) { return true; },
       .create = [](const ParamSet&, const BehaviourInfo& behaviour, std::uint64_t seed) -> std::unique_ptr<Algorithm> {
         return std::make_unique<RandomAlgorithm>(behaviour, seed);
       }});
  registry.add({.id = "random_wall_aware",
                .displayName = "Random actions (wall heuristic)",
                .description = "Control: a random action that never walks into a wall, read from the observation's "
                               "blocked flags (the maze's 8-neighbourhood); learns nothing.",
                .paramSpecs = [] { return core::paramSpecsOf<RandomWallAwareConfig>(); },
                .supports = boxObservationDiscreteAction,
                .create = createFromConfig<RandomWallAwareAlgorithm, RandomWallAwareConfig>()});
}

}  // namespace dojo::rl
