#include "core/rl/common/replay_buffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dojo::rl {
namespace {

// A float observation as bytes: rounded to the nearest integer and clamped to 0..255.
template <class Column>
void storeBytes(const Eigen::Ref<const Eigen::VectorXf>& values, Column&& column) {
  column = values.array().round().max(0.0f).min(255.0f).cast<std::uint8_t>().matrix();
}

}  // namespace

ObservationStorage observationStorageFor(const core::Space& observationSpace) {
  const bool pixels = observationSpace.kind == core::Space::Kind::Box && observationSpace.low.size() > 0 &&
                      (observationSpace.low.array() == 0.0f).all() && (observationSpace.high.array() == 255.0f).all();
  return pixels ? ObservationStorage::Byte : ObservationStorage::Float32;
}

void ReplayBatch::resize(int observationSize, int actionSize, int batchSize) {
  observations.resize(observationSize, batchSize);
  actions.resize(actionSize, batchSize);
  rewards.resize(batchSize);
  nextObservations.resize(observationSize, batchSize);
  terminated.resize(batchSize);
  weights.resize(batchSize);
  indices.resize(static_cast<std::size_t>(batchSize));
}

ReplayBuffer::ReplayBuffer(int capacity, int observationSize, int actionSize, ObservationStorage storage)
    : m_capacity(capacity), m_observationSize(observationSize), m_storage(storage) {
  if (capacity < 1 || observationSize < 1 || actionSize < 1)
    throw std::invalid_argument("ReplayBuffer sizes must be positive");
  if (storage == ObservationStorage::Byte) {
    m_observationBytes.setZero(observationSize, capacity);
    m_nextObservationBytes.setZero(observationSize, capacity);
  } else {
    m_observations.setZero(observationSize, capacity);
    m_nextObservations.setZero(observationSize, capacity);
  }
  m_actions.setZero(actionSize, capacity);
  m_rewards.setZero(capacity);
  m_terminated.setZero(capacity);
}

void ReplayBuffer::add(const Eigen::Ref<const Eigen::VectorXf>& observation,
                       const Eigen::Ref<const Eigen::VectorXf>& action, float reward,
                       const Eigen::Ref<const Eigen::VectorXf>& nextObservation, bool terminated) {
  store(observation, action, reward, nextObservation, terminated);
}

int ReplayBuffer::store(const Eigen::Ref<const Eigen::VectorXf>& observation,
                        const Eigen::Ref<const Eigen::VectorXf>& action, float reward,
                        const Eigen::Ref<const Eigen::VectorXf>& nextObservation, bool terminated) {
  // Write the slot at the ring position, then advance it, wrapping to 0 when the end is reached.
  const int slot = m_position;
  if (m_storage == ObservationStorage::Byte) {
    storeBytes(observation, m_observationBytes.col(slot));
    storeBytes(nextObservation, m_nextObservationBytes.col(slot));
  } else {
    m_observations.col(slot) = observation;
    m_nextObservations.col(slot) = nextObservation;
  }
  m_actions.col(slot) = action;
  m_rewards[slot] = reward;
  m_terminated[slot] = terminated ? 1.0f : 0.0f;
  if (++m_position == m_capacity) {
    m_position = 0;
    m_full = true;
  }
  return slot;
}

void ReplayBuffer::sample(int batchSize, core::Rng& rng, ReplayBatch& out) {
  // Uniform slots with replacement among the filled ones; every weight is 1.
  out.resize(observationSize(), actionSize(), batchSize);
  const auto filled = static_cast<std::uint64_t>(size());
  for (int i = 0; i < batchSize; ++i) out.indices[static_cast<std::size_t>(i)] = static_cast<int>(rng.integer(filled));
  out.weights.setOnes();
  gather(out);
}

void ReplayBuffer::gather(ReplayBatch& out) const {
  for (int i = 0; i < static_cast<int>(out.indices.size()); ++i) {
    const int slot = out.indices[static_cast<std::size_t>(i)];
    if (m_storage == ObservationStorage::Byte) {
      out.observations.col(i) = m_observationBytes.col(slot).cast<float>();
      out.nextObservations.col(i) = m_nextObservationBytes.col(slot).cast<float>();
    } else {
      out.observations.col(i) = m_observations.col(slot);
      out.nextObservations.col(i) = m_nextObservations.col(slot);
    }
    out.actions.col(i) = m_actions.col(slot);
    out.rewards[i] = m_rewards[slot];
    out.terminated[i] = m_terminated[slot];
  }
}

void ReplayBuffer::save(core::BinaryWriter& out) const {
  // Shape first, then only the filled columns (a young buffer stays small on disk). Byte storage writes
  // its observations as bytes; the buffer reading them back has the same storage (the same config).
  out.write<std::int64_t>(m_capacity);
  out.write<std::int64_t>(observationSize());
  out.write<std::int64_t>(actionSize());
  out.write<std::int64_t>(m_position);
  out.write<std::uint8_t>(m_full ? 1 : 0);
  const int n = size();
  if (m_storage == ObservationStorage::Byte)
    out.writeMatrix(ByteMatrix(m_observationBytes.leftCols(n)));
  else
    out.writeMatrix(Eigen::MatrixXf(m_observations.leftCols(n)));
  out.writeMatrix(Eigen::MatrixXf(m_actions.leftCols(n)));
  out.writeMatrix(Eigen::VectorXf(m_rewards.head(n)));
  if (m_storage == ObservationStorage::Byte)
    out.writeMatrix(ByteMatrix(m_nextObservationBytes.leftCols(n)));
  else
    out.writeMatrix(Eigen::MatrixXf(m_nextObservations.leftCols(n)));
  out.writeMatrix(Eigen::VectorXf(m_terminated.head(n)));
}

void ReplayBuffer::load(core::BinaryReader& in) {
  // Validate the shape against this buffer before touching its contents.
  const auto capacity = in.read<std::int64_t>();
  const auto observation = in.read<std::int64_t>();
  const auto action = in.read<std::int64_t>();
  const auto position = in.read<std::int64_t>();
  const auto fullFlag = in.read<std::uint8_t>();
  if (capacity != m_capacity || observation != observationSize() || action != actionSize())
    in.corrupt("replay buffer shape " + std::to_string(capacity) + "/" + std::to_string(observation) + "/" +
               std::to_string(action));
  if (position < 0 || position >= capacity || fullFlag > 1) in.corrupt("replay buffer position");
  const bool full = fullFlag == 1;
  const int n = full ? m_capacity : static_cast<int>(position);
  // Read everything before writing anything, so a truncated file leaves the buffer as it was.
  const bool bytes = m_storage == ObservationStorage::Byte;
  const auto observations = bytes ? Eigen::MatrixXf() : in.readMatrix<Eigen::MatrixXf>(observationSize(), n);
  const auto observationBytes = bytes ? in.readMatrix<ByteMatrix>(observationSize(), n) : ByteMatrix();
  const auto actions = in.readMatrix<Eigen::MatrixXf>(actionSize(), n);
  const auto rewards = in.readMatrix<Eigen::VectorXf>(n, 1);
  const auto nextObservations = bytes ? Eigen::MatrixXf() : in.readMatrix<Eigen::MatrixXf>(observationSize(), n);
  const auto nextObservationBytes = bytes ? in.readMatrix<ByteMatrix>(observationSize(), n) : ByteMatrix();
  const auto terminated = in.readMatrix<Eigen::VectorXf>(n, 1);
  if (!m_actionChoices.empty()) {
    for (Eigen::Index j = 0; j < std::min<Eigen::Index>(actions.rows(), m_actionChoices.size()); ++j) {
      const auto row = actions.row(j).array();
      const auto choices = static_cast<float>(m_actionChoices[static_cast<std::size_t>(j)]);
      if ((row < 0.0f).any() || (row >= choices).any() || (row != row.floor()).any())
        in.corrupt("replay action outside the action space");
    }
  }
  if (bytes) {
    m_observationBytes.leftCols(n) = observationBytes;
    m_nextObservationBytes.leftCols(n) = nextObservationBytes;
  } else {
    m_observations.leftCols(n) = observations;
    m_nextObservations.leftCols(n) = nextObservations;
  }
  m_actions.leftCols(n) = actions;
  m_rewards.head(n) = rewards;
  m_terminated.head(n) = terminated;
  m_position = static_cast<int>(position);
  m_full = full;
}

}  // namespace dojo::rl
