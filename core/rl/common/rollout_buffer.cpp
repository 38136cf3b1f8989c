#include "core/rl/common/rollout_buffer.h"

#include <stdexcept>

#include "core/rl/common/gae.h"

namespace dojo::rl {

RolloutBuffer::RolloutBuffer(int nSteps, int nAgents, int observationSize, int actionSize)
    : m_nSteps(nSteps), m_nAgents(nAgents) {
  if (nSteps < 1 || nAgents < 1 || observationSize < 1 || actionSize < 1)
    throw std::invalid_argument("rollout buffer needs positive sizes");
  const Eigen::Index samples = static_cast<Eigen::Index>(nSteps) * nAgents;
  m_observations.setZero(observationSize, samples);
  m_actions.setZero(actionSize, samples);
  for (Eigen::MatrixXf* series : {&m_rewards, &m_episodeStarts, &m_values, &m_logProbs, &m_advantages, &m_returns})
    series->setZero(nAgents, nSteps);
}

void RolloutBuffer::commit() {
  if (full()) throw std::logic_error("rollout buffer is full; call reset() after the update");
  ++m_position;
}

void RolloutBuffer::computeReturnsAndAdvantages(const Eigen::VectorXf& lastValues, const Eigen::VectorXf& lastDones,
                                                float gamma, float gaeLambda) {
  computeGae(m_rewards, m_values, m_episodeStarts, lastValues, lastDones, gamma, gaeLambda, m_advantages, m_returns);
}

void RolloutBuffer::save(core::BinaryWriter& out) const {
  out.write<std::int32_t>(m_nSteps);
  out.write<std::int32_t>(m_nAgents);
  out.write<std::int32_t>(m_position);
  for (const Eigen::MatrixXf* m :
       {&m_observations, &m_actions, &m_rewards, &m_episodeStarts, &m_values, &m_logProbs, &m_advantages, &m_returns})
    out.writeMatrix(*m);
}

void RolloutBuffer::load(core::BinaryReader& in) {
  const auto nSteps = in.read<std::int32_t>();
  const auto nAgents = in.read<std::int32_t>();
  const auto position = in.read<std::int32_t>();
  if (nSteps != m_nSteps || nAgents != m_nAgents) in.corrupt("rollout buffer shape differs from the configuration");
  if (position < 0 || position > m_nSteps) in.corrupt("rollout buffer position");
  // Read into temporaries first so a truncated payload leaves this buffer unchanged.
  Eigen::MatrixXf observations = in.readMatrix<Eigen::MatrixXf>(m_observations.rows(), m_observations.cols());
  Eigen::MatrixXf actions = in.readMatrix<Eigen::MatrixXf>(m_actions.rows(), m_actions.cols());
  Eigen::MatrixXf series[6];
  for (auto& s : series) s = in.readMatrix<Eigen::MatrixXf>(m_nAgents, m_nSteps);
  m_observations = std::move(observations);
  m_actions = std::move(actions);
  m_rewards = std::move(series[0]);
  m_episodeStarts = std::move(series[1]);
  m_values = std::move(series[2]);
  m_logProbs = std::move(series[3]);
  m_advantages = std::move(series[4]);
  m_returns = std::move(series[5]);
  m_position = position;
}

}  // namespace dojo::rl
