#pragma once
// The shared loop of off-policy learners (SB3's OffPolicyAlgorithm): a replay buffer filled from
// every agent's steps, random actions until learning starts, and an update every train_freq steps.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/base/rng.h"
#include "core/nn/network.h"
#include "core/params/param_binding.h"
#include "core/rl/common/algorithm.h"
#include "core/rl/common/replay_buffer.h"
#include "core/rl/common/stat_report.h"

namespace dojo::rl {

/// The replay-loop settings every off-policy config has (SB3 key names), declared once. A learner's
/// config derives from it and calls describeReplay() and describeSchedule() where the keys belong
/// in its own list.
struct OffPolicySettings {
  /// Replay capacity in transitions (buffer_size, ≥ 1).
  int bufferSize = 1000000;
  /// Env steps (summed over agents) of uniformly random actions before learning starts (learning_starts, ≥ 0).
  int learningStarts = 100;
  /// Transitions per gradient step (batch_size, ≥ 1).
  int batchSize = 256;
  /// Vector steps (one per observe() call) between update phases (train_freq, ≥ 1).
  int trainFreq = 1;
  /// Gradient steps per update phase (gradient_steps); −1 means as many as env steps were collected.
  int gradientSteps = 1;
  /// Update phases averaged into one report (one train.csv row), log_interval ≥ 1; 1 reports every phase.
  int logInterval = 1;

  /// buffer_size, learning_starts and batch_size (group "Replay").
  template <class Binder>
  void describeReplay(Binder& b);
  /// train_freq, gradient_steps and log_interval (group "Schedule").
  template <class Binder>
  void describeSchedule(Binder& b);
  /// All six, as the loop applies its own live edits.
  template <class Binder>
  void describe(Binder& b) {
    describeReplay(b);
    describeSchedule(b);
  }
};

/// Base of replay-based learners. It records (s, a, r, s′, terminated) for every agent on each
/// observe(), where s′ is the final observation for agents whose episode just ended and a
/// truncated episode is stored as not terminated so its value is bootstrapped (SB3's
/// handle_timeout_termination). Box actions travel through the buffer scaled to [−1, 1] and are
/// rescaled to the space's bounds for the env; Discrete and MultiDiscrete actions are indices.
class OffPolicyAlgorithm : public Algorithm {
 public:
  /// Random actions until learning_starts, then explore(); stores what the buffer needs.
  void act(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) final;
  /// Stores one transition per agent, advances the counters and calls onStep().
  void observe(const AgentBatch& batch, const TrainingProgress& progress) final;
  /// True once train_freq vector steps have passed since the last phase and learning has started.
  bool wantsUpdate() const final { return m_updateDue; }
  /// Runs train() for the due number of gradient steps. With log_interval N > 1 it returns the
  /// mean of the last N phases' statistics on every N-th phase and nothing in between.
  UpdateStats update(const TrainingProgress& progress) final;
  /// The statistics the derived class declared, in order.
  std::vector<std::string> updateStatKeys() const final { return m_report.keys(); }

  /// Writes the loop state (counters, random stream, replay buffer), then saveModel().
  void save(core::BinaryWriter& out) const final;
  /// Reads save() output of a learner with the same spaces, agent count and buffer size.
  void load(core::BinaryReader& in) final;

  /// Env steps (summed over agents) recorded so far.
  long long numTimesteps() const { return m_numTimesteps; }
  /// The replay buffer.
  const ReplayBuffer& replayBuffer() const { return *m_buffer; }

 protected:
  /// Sets up the loop for a behaviour; `buffer` holds transitions with this behaviour's sizes.
  OffPolicyAlgorithm(const BehaviourInfo& behaviour, const OffPolicySettings& settings, std::uint64_t seed,
                     std::unique_ptr<ReplayBuffer> buffer);

  /// Writes exploring actions in buffer form (actionSize × agents) for observations (obsSize × agents).
  virtual void explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) = 0;
  /// Called after each vector step is stored (schedules, target syncs counted in env steps).
  virtual void onStep(const TrainingProgress& progress) {}
  /// Runs `gradientSteps` ≥ 0 gradient steps and writes the phase's statistics into `phase`, one
  /// value per declareStat() index (the vector arrives sized and zeroed).
  virtual void train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) = 0;
  /// Declares a statistic of the update phases and returns its index into train()'s `phase`;
  /// over log_interval phases it is averaged (Mean) or the last phase's value is kept (Last).
  int declareStat(std::string key, StatReduction reduction = StatReduction::Mean) {
    return m_report.declare(std::move(key), reduction);
  }
  /// Writes and reads the networks, optimizers and algorithm-specific state.
  virtual void saveModel(core::BinaryWriter& out) const = 0;
  virtual void loadModel(core::BinaryReader& in) = 0;

  /// Uniformly random actions in buffer form, drawn from the learner's random stream: Box
  /// elements uniform in [−1, 1], discrete elements uniform indices. A learner with another buffer
  /// form (such as bin indices of a discretized Box) overrides this and toEnvActions together.
  virtual void randomBufferActions(Eigen::MatrixXf& bufferActions);
  /// Maps buffer-form actions to env actions: rescales Box actions from [−1, 1] to the bounds and
  /// copies discrete indices.
  virtual void toEnvActions(const Eigen::MatrixXf& bufferActions, Eigen::MatrixXf& envActions) const;
  /// Applies the Live edits of the loop settings (buffer_size and learning_starts stay as created).
  void applyLoopEdits(const ParamSet& params) { core::applyLiveEdits(m_settings, params); }

  const BehaviourInfo& behaviour() const { return m_behaviour; }
  const OffPolicySettings& loopSettings() const { return m_settings; }
  int observationSize() const { return m_observationSize; }
  int actionSize() const { return m_actionSize; }
  /// The learner's random stream: initialization, exploration and sampling, in call order.
  core::Rng& rng() { return m_rng; }
  ReplayBuffer& buffer() { return *m_buffer; }
  /// Gradient steps taken so far (SB3's n_updates).
  long long numUpdates() const { return m_numUpdates; }
  void addUpdates(long long count) { m_numUpdates += count; }

 private:
  BehaviourInfo m_behaviour;
  OffPolicySettings m_settings;
  int m_observationSize;
  int m_actionSize;
  core::Rng m_rng;
  std::unique_ptr<ReplayBuffer> m_buffer;

  Eigen::MatrixXf m_lastObservations;  // s of the pending step (obsSize × agents)
  Eigen::MatrixXf m_lastActions;       // a of the pending step, buffer form
  bool m_hasPendingStep = false;
  long long m_numTimesteps = 0;
  long long m_numUpdates = 0;
  long long m_stepsSinceTrain = 0;     // vector steps since the last phase
  long long m_envStepsSinceTrain = 0;  // env steps since the last phase (for gradient_steps = −1)
  int m_dueGradientSteps = 0;
  bool m_updateDue = false;
  // The report being averaged over log_interval phases, and the phase being recorded.
  StatReport m_report;
  std::vector<double> m_phase;
};

template <class Binder>
void OffPolicySettings::describeReplay(Binder& b) {
  using core::ApplyWhen;
  b.field(bufferSize, {.key = "buffer_size",
                       .label = "Replay size",
                       .help = "Replay buffer capacity in transitions.",
                       .min = 1,
                       .max = 1e8,
                       .unit = "transitions",
                       .group = "Replay"});
  b.field(learningStarts, {.key = "learning_starts",
                           .label = "Learning starts",
                           .help = "Env steps of uniformly random actions before the first update.",
                           .min = 0,
                           .max = 1e9,
                           .unit = "steps",
                           .group = "Replay"});
  b.field(batchSize, {.key = "batch_size",
                      .label = "Batch size",
                      .help = "Transitions per gradient step.",
                      .min = 1,
                      .max = 1e6,
                      .group = "Replay",
                      .when = ApplyWhen::Live});
}

template <class Binder>
void OffPolicySettings::describeSchedule(Binder& b) {
  using core::ApplyWhen;
  b.field(trainFreq, {.key = "train_freq",
                      .label = "Train frequency",
                      .help = "Vector steps between update phases.",
                      .min = 1,
                      .max = 1e7,
                      .unit = "steps",
                      .group = "Schedule",
                      .when = ApplyWhen::Live});
  b.field(gradientSteps, {.key = "gradient_steps",
                          .label = "Gradient steps",
                          .help = "Gradient steps per update phase; -1 takes one per env step collected.",
                          .min = -1,
                          .max = 1e6,
                          .group = "Schedule",
                          .when = ApplyWhen::Live});
  b.field(logInterval, {.key = "log_interval",
                        .label = "Log interval",
                        .help = "Update phases averaged into one train.csv row (1 writes every phase).",
                        .min = 1,
                        .max = 1e6,
                        .unit = "updates",
                        .group = "Schedule",
                        .when = ApplyWhen::Live});
}

}  // namespace dojo::rl
