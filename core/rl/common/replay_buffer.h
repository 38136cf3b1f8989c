#pragma once
// Uniform experience replay: a fixed-capacity ring of transitions stored as columns, observations as
// floats or, for 8-bit pixel observations, as bytes (a quarter of the memory).

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/base/binary_io.h"
#include "core/base/rng.h"
#include "core/env/space.h"

namespace dojo::rl {

/// One sampled minibatch, one transition per column. Sized once per batch size, then reused.
struct ReplayBatch {
  /// Observations s (observation size × batch).
  Eigen::MatrixXf observations;
  /// Actions a as stored (action size × batch): Box actions scaled to [−1, 1], discrete indices.
  Eigen::MatrixXf actions;
  /// Rewards r (batch).
  Eigen::VectorXf rewards;
  /// Next observations s′ (observation size × batch); the final observation where an episode ended.
  Eigen::MatrixXf nextObservations;
  /// 1 where s′ is terminal (no bootstrapping), 0 otherwise, truncations included (batch).
  Eigen::VectorXf terminated;
  /// Importance-sampling weights (batch): all 1 for uniform replay.
  Eigen::VectorXf weights;
  /// The buffer slots sampled, for priority updates (batch).
  std::vector<int> indices;

  /// Sizes every member; allocates only when a size changes.
  void resize(int observationSize, int actionSize, int batchSize);
};

/// How observations are kept: floats, or bytes for 8-bit pixel images (values 0..255, stored exactly).
enum class ObservationStorage { Float32, Byte };

/// Bytes for a Box whose every bound is [0, 255] (a pixel scene's frames hold integers there), else
/// floats.
ObservationStorage observationStorageFor(const core::Space& observationSpace);

/// A ring buffer of (s, a, r, s′, terminated) transitions; when full the oldest one is overwritten.
/// Storage is allocated once, in the constructor.
class ReplayBuffer {
 public:
  /// Creates an empty buffer of `capacity` ≥ 1 transitions with the given flat sizes ≥ 1. Byte storage
  /// rounds each observation value to the nearest integer in 0..255.
  ReplayBuffer(int capacity, int observationSize, int actionSize,
               ObservationStorage storage = ObservationStorage::Float32);
  virtual ~ReplayBuffer() = default;

  /// Stores one transition in the next slot, overwriting the oldest when full.
  virtual void add(const Eigen::Ref<const Eigen::VectorXf>& observation,
                   const Eigen::Ref<const Eigen::VectorXf>& action, float reward,
                   const Eigen::Ref<const Eigen::VectorXf>& nextObservation, bool terminated);
  /// Draws `batchSize` ≥ 1 transitions uniformly with replacement (as SB3) into `out`; needs size() > 0.
  virtual void sample(int batchSize, core::Rng& rng, ReplayBatch& out);

  /// Transitions currently stored (≤ capacity).
  int size() const { return m_full ? m_capacity : m_position; }
  /// Maximum number of transitions.
  int capacity() const { return m_capacity; }
  /// The slot the next add() writes.
  int position() const { return m_position; }
  /// Flat observation size.
  int observationSize() const { return m_observationSize; }
  /// How observations are stored.
  ObservationStorage observationStorage() const { return m_storage; }
  /// Flat action size.
  int actionSize() const { return static_cast<int>(m_actions.rows()); }
  /// Declares actions as indices: row j must hold an integer in 0..choices[j]−1, checked by load()
  /// (so a crafted file cannot index past a Q-table). Empty: any float is accepted.
  void requireActionIndices(std::vector<int> choices) { m_actionChoices = std::move(choices); }

  /// Writes the stored transitions and the ring position.
  virtual void save(core::BinaryWriter& out) const;
  /// Reads save() output of a buffer with the same capacity and sizes; mismatches throw core::InputError.
  virtual void load(core::BinaryReader& in);

 protected:
  /// Stores a transition and returns the slot it went to.
  int store(const Eigen::Ref<const Eigen::VectorXf>& observation, const Eigen::Ref<const Eigen::VectorXf>& action,
            float reward, const Eigen::Ref<const Eigen::VectorXf>& nextObservation, bool terminated);
  /// Copies the transitions at out.indices into out's matrices.
  void gather(ReplayBatch& out) const;

 private:
  using ByteMatrix = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

  int m_capacity;
  int m_observationSize;
  ObservationStorage m_storage;
  int m_position = 0;
  bool m_full = false;
  // Observations live in the float pair or in the byte pair, as m_storage says; the other is empty.
  Eigen::MatrixXf m_observations;
  Eigen::MatrixXf m_nextObservations;
  ByteMatrix m_observationBytes;
  ByteMatrix m_nextObservationBytes;
  Eigen::MatrixXf m_actions;
  Eigen::VectorXf m_rewards;
  Eigen::VectorXf m_terminated;
  std::vector<int> m_actionChoices;  // per action row, the number of valid indices (empty: Box actions)
};

}  // namespace dojo::rl
