// Proportional prioritized replay, Schaul, Quan, Antonoglou & Silver, "Prioritized Experience
// Replay", ICLR 2016.
//  1. Priorities p_i = |δ_i| + ε live in a sum tree as p_iᵅ, so sampling and updates are O(log N).
//  2. A new transition gets the largest priority seen so far, so it is replayed at least once soon.
//  3. Sampling is stratified: the total mass is cut into `batch` equal segments, one draw in each.
//  4. Importance weights w_i = (N·P(i))^−β are divided by the largest possible weight, that of the
//     smallest priority in the buffer, which simplifies to w_i = (p_iᵅ / min_k p_kᵅ)^−β ≤ 1.
#include "core/rl/common/prioritized_replay_buffer.h"

#include <algorithm>
#include <cmath>

namespace dojo::rl {

PrioritizedReplayBuffer::PrioritizedReplayBuffer(int capacity, int observationSize, int actionSize,
                                                 const PrioritizedReplayOptions& options, ObservationStorage storage)
    : ReplayBuffer(capacity, observationSize, actionSize, storage),
      m_options(options),
      m_tree(capacity),
      m_beta(options.beta0) {}

void PrioritizedReplayBuffer::add(const Eigen::Ref<const Eigen::VectorXf>& observation,
                                  const Eigen::Ref<const Eigen::VectorXf>& action, float reward,
                                  const Eigen::Ref<const Eigen::VectorXf>& nextObservation, bool terminated) {
  const int slot = store(observation, action, reward, nextObservation, terminated);
  m_tree.set(slot, std::pow(m_maxPriority, m_options.alpha));
}

void PrioritizedReplayBuffer::sample(int batchSize, core::Rng& rng, ReplayBatch& out) {
  out.resize(observationSize(), actionSize(), batchSize);
  // One uniform draw inside each of the equal slices of the priority mass.
  const double total = m_tree.total();
  const double segment = total / batchSize;
  for (int i = 0; i < batchSize; ++i) {
    const double mass = std::min((i + rng.uniform()) * segment, total);
    out.indices[static_cast<std::size_t>(i)] = m_tree.find(mass);
  }
  // Weights relative to the largest one, that of the minimum priority.
  const double minPriority = m_tree.minPositive();
  for (int i = 0; i < batchSize; ++i) {
    const double priority = m_tree.get(out.indices[static_cast<std::size_t>(i)]);
    out.weights[i] = static_cast<float>(std::pow(priority / minPriority, -m_beta));
  }
  gather(out);
}

void PrioritizedReplayBuffer::updatePriorities(const std::vector<int>& indices, const Eigen::VectorXf& tdErrors) {
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const double error = std::abs(static_cast<double>(tdErrors[static_cast<Eigen::Index>(k)]));
    const double priority = std::isfinite(error) ? error + m_options.epsilon : m_maxPriority;
    m_maxPriority = std::max(m_maxPriority, priority);
    m_tree.set(indices[k], std::pow(priority, m_options.alpha));
  }
}

void PrioritizedReplayBuffer::save(core::BinaryWriter& out) const {
  ReplayBuffer::save(out);
  m_tree.save(out);
  out.write<double>(m_maxPriority);
  out.write<double>(m_beta);
}

void PrioritizedReplayBuffer::load(core::BinaryReader& in) {
  ReplayBuffer::load(in);
  m_tree.load(in);
  const double maxPriority = in.read<double>();
  const double beta = in.read<double>();
  if (!(maxPriority > 0.0) || !std::isfinite(maxPriority) || !(beta >= 0.0 && beta <= 1.0))
    in.corrupt("prioritized replay state");
  m_maxPriority = maxPriority;
  m_beta = beta;
}

}  // namespace dojo::rl
