#pragma once
// Proportional prioritized experience replay (Schaul et al. 2016, "Prioritized Experience Replay").

#include "core/rl/common/replay_buffer.h"
#include "core/rl/common/sum_tree.h"

namespace dojo::rl {

/// Settings of prioritized replay.
struct PrioritizedReplayOptions {
  /// Prioritization exponent α in [0, 1]: P(i) ∝ p_iᵅ; 0 is uniform replay.
  double alpha = 0.6;
  /// Importance-sampling exponent β in [0, 1] at the start of training; the owner anneals it to 1.
  double beta0 = 0.4;
  /// Added to |TD error| so no transition gets priority 0 (> 0).
  double epsilon = 1e-6;
};

/// A replay buffer that samples transition i with probability P(i) = p_iᵅ / Σ_k p_kᵅ, where p_i is
/// the last |TD error| + ε seen for it (new transitions get the largest priority so far), and
/// returns importance weights w_i = (N·P(i))^−β / max_k w_k, the maximum taken over the whole buffer.
class PrioritizedReplayBuffer : public ReplayBuffer {
 public:
  /// Creates an empty buffer; see ReplayBuffer for the sizes.
  PrioritizedReplayBuffer(int capacity, int observationSize, int actionSize, const PrioritizedReplayOptions& options,
                          ObservationStorage storage = ObservationStorage::Float32);

  /// Stores a transition with the maximum priority seen so far (1 for the first).
  void add(const Eigen::Ref<const Eigen::VectorXf>& observation, const Eigen::Ref<const Eigen::VectorXf>& action,
           float reward, const Eigen::Ref<const Eigen::VectorXf>& nextObservation, bool terminated) override;
  /// Draws one transition from each of `batchSize` equal slices of the total priority mass
  /// (stratified, as the paper) and fills out.weights with the current β.
  void sample(int batchSize, core::Rng& rng, ReplayBatch& out) override;
  /// Sets p_i = |tdErrors[k]| + ε for i = indices[k] (non-finite errors count as the maximum).
  void updatePriorities(const std::vector<int>& indices, const Eigen::VectorXf& tdErrors);

  /// Sets β in [0, 1] for the following samples.
  void setBeta(double beta) { m_beta = beta; }
  double beta() const { return m_beta; }
  const PrioritizedReplayOptions& options() const { return m_options; }
  /// The sampling probability P(i) of slot i.
  double probability(int index) const { return m_tree.get(index) / m_tree.total(); }

  void save(core::BinaryWriter& out) const override;
  void load(core::BinaryReader& in) override;

 private:
  PrioritizedReplayOptions m_options;
  SumTree m_tree;              // leaves hold p_iᵅ
  double m_maxPriority = 1.0;  // largest p_i so far (before the exponent)
  double m_beta;
};

}  // namespace dojo::rl
