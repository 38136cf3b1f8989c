#pragma once
// The learner contract. A learner serves one behaviour: it picks actions for that behaviour's
// agents, is shown what happened, and updates itself when it has enough experience. The
// session owns the loop, so pausing or single-stepping the learner needs nothing from it.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/base/binary_io.h"
#include "core/base/registry.h"
#include "core/env/agent_batch_env.h"
#include "core/nn/network.h"
#include "core/params/param_set.h"

namespace dojo::rl {

using core::AgentBatch;
using core::BehaviourInfo;
using core::ParamSet;

/// Named statistics of one update, in a fixed order per algorithm ("train/policy_loss", ...).
using UpdateStats = std::vector<std::pair<std::string, double>>;

/// Where training stands; schedules (learning rate, ε) are functions of it.
struct TrainingProgress {
  /// Environment steps taken so far by this behaviour (summed over its agents).
  long long steps = 0;
  /// Steps the run is configured for.
  long long totalSteps = 1;
  /// 1 at the start, 0 at the end: SB3's progress_remaining.
  double remaining() const { return 1.0 - static_cast<double>(steps) / static_cast<double>(totalSteps); }
};

/// What a deployable policy is made of, for model export: the network that maps (normalized)
/// observations to action outputs and the rule that turns those outputs into an action.
struct PolicyExport {
  /// "argmax": the action is the index of the largest output (logits or Q-values);
  /// "multi_argmax": one argmax per MultiDiscrete branch over consecutive output slices;
  /// "clip": the outputs are the action, clipped to the Box bounds;
  /// "tanh_rescale": the first A outputs u give low + (tanh(u) + 1) / 2 · (high − low).
  std::string actionRule;
  /// The policy network (not owned; valid while the algorithm lives).
  const nn::Network* network = nullptr;
};

/// One named block of a learner's trained parameters (a network's flat vector, a log σ vector), read
/// by the session's divergence guard (core/train/divergence_guard.h) for NaN and infinities.
struct ParameterBlock {
  /// What the block is ("policy", "critic", "q1"), named in the guard's error event.
  std::string name;
  /// The values (not owned; valid while the algorithm lives and is not updated).
  const float* values = nullptr;
  /// Number of values.
  std::size_t size = 0;
};

/// The block of a network's flat parameter vector.
inline ParameterBlock networkBlock(std::string name, const nn::Network& network) {
  return {std::move(name), network.parameters().data(), static_cast<std::size_t>(network.parameters().size())};
}

/// A reinforcement-learning algorithm instance bound to one behaviour's spaces and agent count.
class Algorithm {
 public:
  virtual ~Algorithm() = default;

  /// Exploring actions for training: obs is obsDim × agents, actions is written actDim × agents.
  /// The algorithm may remember what it needs for learning (log-probs, values) until observe().
  virtual void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) = 0;
  /// Deterministic actions for evaluation and export; changes no learning state or random stream.
  virtual void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) = 0;
  /// The outcome of the last step for the agents act() was called for (rewards, ends, next obs).
  virtual void observe(const AgentBatch& batch, const TrainingProgress& progress) = 0;
  /// True when an update is due (a full rollout, train_freq reached, every step for online rules).
  virtual bool wantsUpdate() const = 0;
  /// Runs one update phase; returns its statistics with keys from updateStatKeys(), in that order.
  virtual UpdateStats update(const TrainingProgress& progress) = 0;
  /// The keys update() reports, known before the first update (the train.csv header).
  virtual std::vector<std::string> updateStatKeys() const = 0;

  /// Applies edited hyperparameters. Only Live keys change during training; the session refuses
  /// Restart keys, so an implementation may ignore them.
  virtual void setParams(const ParamSet& params) = 0;
  /// The current hyperparameters.
  virtual const ParamSet& params() const = 0;
  /// Values worth plotting beside the curves (current ε, learning rate, σ, entropy coefficient).
  virtual UpdateStats scheduleValues() const { return {}; }

  /// The deterministic policy as a network and an action rule (what predict() computes); an
  /// empty rule means the algorithm cannot be exported.
  virtual PolicyExport exportPolicy() const { return {}; }

  /// The trained parameters, for the divergence guard. The default is the exported policy network
  /// (nothing when the learner does not export); learners with critics or extra vectors add them.
  virtual std::vector<ParameterBlock> parameterBlocks() const {
    const PolicyExport policy = exportPolicy();
    if (!policy.network) return {};
    return {networkBlock("policy", *policy.network)};
  }

  /// The learner's state-value estimate for each observation column (DQN: max over its Q-values;
  /// actor-critics: the critic's V), written as one value per column, for value maps. Returns false,
  /// leaving `values` untouched, when the learner has no estimate. Like predict(), it changes no
  /// learning state or random stream (it is not const because network forwards reuse buffers).
  virtual bool estimateValues(const Eigen::MatrixXf& /*observations*/, Eigen::VectorXf& /*values*/) { return false; }

  /// The complete learning state for an exact resume: weights, optimizer moments, buffers,
  /// random streams, counters. load() throws core::InputError on malformed data.
  virtual void save(core::BinaryWriter& out) const = 0;
  virtual void load(core::BinaryReader& in) = 0;
};

/// One registered algorithm.
struct AlgorithmEntry {
  /// Stable id, as in `--algo ppo`.
  std::string id;
  std::string displayName;
  /// One or two sentences and the paper reference.
  std::string description;
  /// Hyperparameter specs with SB3 / ML-Agents key names where they exist.
  std::function<std::vector<core::ParamSpec>()> paramSpecs;
  /// Whether the algorithm can act in these spaces (e.g. DQN needs a Discrete action space).
  std::function<bool(const core::Space& observation, const core::Space& action)> supports;
  /// Creates an instance for a behaviour; `seed` seeds its initialization and exploration.
  std::function<std::unique_ptr<Algorithm>(const ParamSet& params, const BehaviourInfo& behaviour, std::uint64_t seed)>
      create;
};

/// The algorithms a program offers; filled by rl::registerAll (core/rl/register_algorithms.h).
using AlgorithmRegistry = core::Registry<AlgorithmEntry>;

}  // namespace dojo::rl
