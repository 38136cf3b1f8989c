// The online learners' loop: each observe() hands one step to the rule, counts it in the report
// interval and counts the episodes that ended; update() reports and starts the next interval.
#include "core/rl/common/online_algorithm.h"

#include <stdexcept>
#include <utility>

#include "core/env/rng_state_io.h"
#include "core/rl/common/learner_state.h"

namespace dojo::rl {

OnlineAlgorithm::OnlineAlgorithm(const BehaviourInfo& behaviour, std::uint64_t seed, std::string stateTag,
                                 std::uint32_t stateVersion)
    : m_behaviour(behaviour), m_stateTag(std::move(stateTag)), m_stateVersion(stateVersion), m_rng(seed) {
  const int agents = behaviour.numAgents;
  m_step.nextObservations.setZero(behaviour.observationSpace.flatSize(), agents);
  m_step.rewards.setZero(agents);
  m_step.terminated.assign(static_cast<std::size_t>(agents), 0);
  m_step.ended.assign(static_cast<std::size_t>(agents), 0);
}

void OnlineAlgorithm::observe(const AgentBatch& batch, const TrainingProgress& progress) {
  const int agents = numAgents();
  if (batch.rewards.size() != agents || static_cast<int>(batch.terminated.size()) != agents ||
      static_cast<int>(batch.truncated.size()) != agents)
    throw std::invalid_argument("observe(): batch does not have one entry per agent");
  // s′ is the final observation of an ended episode, else the current one.
  for (int i = 0; i < agents; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool ended = batch.terminated[k] || batch.truncated[k];
    m_step.nextObservations.col(i) = ended ? batch.finalObservations.col(i) : batch.observations.col(i);
    m_step.rewards[i] = batch.rewards[i];
    m_step.terminated[k] = batch.terminated[k] ? 1 : 0;
    m_step.ended[k] = ended ? 1 : 0;
  }
  learn(m_step, progress);

  // The step belongs to the interval; ended episodes are counted after the rule saw them.
  ++m_steps;
  m_report.tick();
  for (std::uint8_t ended : m_step.ended) m_episodes += ended;
}

UpdateStats OnlineAlgorithm::update(const TrainingProgress&) {
  completeReport(m_report);
  return m_report.take();
}

void OnlineAlgorithm::save(core::BinaryWriter& out) const {
  writeStateHeader(out, m_stateTag, m_stateVersion);
  core::writeRngState(out, m_rng);
  out.write<std::int64_t>(m_steps);
  out.write<std::int64_t>(m_episodes);
  m_report.save(out);
  saveLearner(out);
}

void OnlineAlgorithm::load(core::BinaryReader& in) {
  // A header's first word is its tag length, never 1: an older layout the rule may convert.
  if (in.peek<std::uint32_t>() == 1 && loadUnversioned(in)) return;
  readStateHeader(in, m_stateTag, {m_stateVersion});
  // The shared state is committed only after the rule's state parsed.
  core::Rng rng;
  core::readRngState(in, rng);
  const auto steps = in.read<std::int64_t>();
  const auto episodes = in.read<std::int64_t>();
  if (steps < 0 || episodes < 0) in.corrupt(m_stateTag + " counters");
  StatReport report = m_report;
  report.load(in);
  loadLearner(in);
  m_rng = rng;
  m_steps = steps;
  m_episodes = episodes;
  m_report = std::move(report);
}

}  // namespace dojo::rl
