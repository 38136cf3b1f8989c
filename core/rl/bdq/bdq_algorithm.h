#pragma once
// Branching Dueling Q-Network (BDQ) for MultiDiscrete action spaces (or a Box through the run's
// action discretization, trainer.discretize_pads).

#include <cstdint>
#include <vector>

#include "core/nn/optimizer.h"
#include "core/rl/bdq/bdq_config.h"
#include "core/rl/common/branching_q_network.h"
#include "core/rl/common/off_policy_algorithm.h"
#include "core/rl/common/prioritized_replay_buffer.h"

namespace dojo::rl {

/// BDQ (Tavakoli et al. 2018): one Q_d per action branch from a shared trunk, a mean-over-branches
/// Double-Q target, per-branch ε-greedy exploration, uniform or prioritized replay and a hard target
/// copy every target_update_interval env steps. A Discrete space is one branch (a dueling DQN).
class BdqAlgorithm final : public OffPolicyAlgorithm {
 public:
  BdqAlgorithm(const BdqConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  /// argmax_a Q_d(s, a) per branch; uses no randomness.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  UpdateStats scheduleValues() const override;
  /// (1/N)·Σ_d max_a Q_d(s, a) of the acting network per column.
  bool estimateValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) override;

  /// The current ε.
  double explorationRate() const { return m_exploration.explorationRate; }
  /// The online network, for tests.
  BranchingQNetwork& network() { return m_q; }
  const BranchingQNetwork& targetNetwork() const { return m_qTarget; }

 protected:
  void explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) override;
  void onStep(const TrainingProgress& progress) override;
  void train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) override;
  void saveModel(core::BinaryWriter& out) const override;
  void loadModel(core::BinaryReader& in) override;

 private:
  BdqConfig m_config;
  ParamSet m_params;
  std::vector<int> m_branchSizes;
  PrioritizedReplayBuffer* m_prioritized = nullptr;  // the buffer, when prioritized

  nn::SharedWorkerPool m_workers;
  BranchingQNetwork m_q;                    // trained
  BranchingQNetwork m_actingQ;              // copy for act() and predict(), refreshed after each phase
  BranchingQNetwork m_qTarget;              // hard copy every target_update_interval env steps
  std::vector<nn::Optimizer> m_optimizers;  // one Adam per part of m_q
  QExplorationState m_exploration;          // ε and the target clock
  int m_statLoss, m_statQMean, m_statExplorationRate, m_statLearningRate, m_statUpdates;

  // Per-update buffers.
  ReplayBatch m_batch;
  std::vector<Eigen::MatrixXf> m_nextQOnline, m_nextQTarget, m_gradQ;
  Eigen::MatrixXf m_targets;
  Eigen::VectorXf m_tdErrors;
};

/// Registers "bdq".
void registerBdq(AlgorithmRegistry& registry);

}  // namespace dojo::rl
