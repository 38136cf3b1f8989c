#include "core/rl/common/episode_buffer.h"

#include <algorithm>
#include <string>
#include <utility>

namespace dojo::rl {
namespace {
constexpr Eigen::Index kInitialCapacity = 2048;
}

EpisodeBuffer::EpisodeBuffer(int agents, int features, int actionCount)
    : m_episodes(static_cast<std::size_t>(agents)), m_features(features), m_actionCount(actionCount) {
  for (Episode& e : m_episodes) {
    e.observations.resize(features, kInitialCapacity);
    e.actions.resize(kInitialCapacity);
    e.values.resize(kInitialCapacity);
  }
}

void EpisodeBuffer::append(int agent, const Eigen::MatrixXf& observations, int action) {
  Episode& e = m_episodes[static_cast<std::size_t>(agent)];
  // Double the capacity when full (rare: amortized over the episode).
  if (e.length == e.observations.cols()) {
    const Eigen::Index capacity = 2 * e.observations.cols();
    e.observations.conservativeResize(Eigen::NoChange, capacity);
    e.actions.conservativeResize(capacity);
    e.values.conservativeResize(capacity);
  }
  e.observations.col(e.length) = observations.col(agent);
  e.actions[e.length] = action;
  e.values[e.length] = 0.0f;
  ++e.length;
}

void EpisodeBuffer::save(core::BinaryWriter& out) const {
  out.write<std::uint64_t>(m_episodes.size());
  for (const Episode& e : m_episodes) {
    out.write<std::int32_t>(e.length);
    out.writeMatrix(Eigen::MatrixXf(e.observations.leftCols(e.length)));
    out.writeMatrix(Eigen::VectorXi(e.actions.head(e.length)));
    out.writeMatrix(Eigen::VectorXf(e.values.head(e.length)));
  }
}

void EpisodeBuffer::load(core::BinaryReader& in, const char* learner) {
  // Parse every episode before replacing any.
  if (in.read<std::uint64_t>() != m_episodes.size()) in.corrupt(std::string(learner) + " agent count");
  std::vector<Episode> episodes(m_episodes.size());
  for (Episode& e : episodes) {
    const auto length = in.read<std::int32_t>();
    if (length < 0) in.corrupt(std::string(learner) + " episode length");
    const Eigen::MatrixXf observations = in.readMatrix<Eigen::MatrixXf>(m_features, length);
    const Eigen::VectorXi actions = in.readMatrix<Eigen::VectorXi>(length, 1);
    const Eigen::VectorXf values = in.readMatrix<Eigen::VectorXf>(length, 1);
    if (length > 0 && (actions.minCoeff() < 0 || actions.maxCoeff() >= m_actionCount))
      in.corrupt(std::string(learner) + " actions");
    const Eigen::Index capacity = std::max<Eigen::Index>(kInitialCapacity, length);
    e.observations.resize(m_features, capacity);
    e.actions.resize(capacity);
    e.values.resize(capacity);
    e.observations.leftCols(length) = observations;
    e.actions.head(length) = actions;
    e.values.head(length) = values;
    e.length = length;
  }
  m_episodes = std::move(episodes);
}

}  // namespace dojo::rl
