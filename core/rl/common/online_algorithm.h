#pragma once
// The shared loop of online learners (A2C, ASE, CACLA, REINFORCE): they learn inside observe(),
// from each step as it arrives, and update() only hands over the statistics of the interval.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/rng.h"
#include "core/params/param_binding.h"
#include "core/rl/common/algorithm.h"
#include "core/rl/common/stat_report.h"

namespace dojo::rl {

/// Declares an online learner's log_interval field (key, range, help), the same for every one.
template <class Binder>
void describeLogInterval(Binder& b, int& logInterval) {
  b.field(logInterval, {.key = "log_interval",
                        .label = "Log interval",
                        .help = "Steps summarized in one train.csv row (means over the interval); learning itself "
                                "happens every step.",
                        .min = 1,
                        .max = 1e7,
                        .unit = "steps",
                        .group = "Logging",
                        .when = core::ApplyWhen::Live});
}

/// Base of the learners that learn from every step inside observe(). It owns the random stream,
/// the step and episode counters and the StatReport; observe() hands the derived rule each agent's
/// outcome (s′ is the final observation where an episode ended), wantsUpdate() is true once the
/// report interval is complete, and update() returns the interval's statistics. save()/load()
/// write the versioned header, the shared state and then the derived rule's state.
class OnlineAlgorithm : public Algorithm {
 public:
  /// Checks the batch, fills the step's outcome, calls learn(), then counts the step and the
  /// episodes that ended.
  void observe(const AgentBatch& batch, const TrainingProgress& progress) final;
  /// True when reportDue() says the interval is complete.
  bool wantsUpdate() const final { return reportDue(); }
  /// Lets the rule add its current values (completeReport()), then returns the interval's reduced
  /// statistics and starts the next interval; learns nothing itself.
  UpdateStats update(const TrainingProgress& progress) final;
  /// The keys declared in the report, in order.
  std::vector<std::string> updateStatKeys() const final { return m_report.keys(); }

  /// Writes the header "<tag>/<version>", the random stream, the counters, the report in progress,
  /// then saveLearner().
  void save(core::BinaryWriter& out) const final;
  /// Reads save() of the same learner and state version; throws InputError otherwise.
  void load(core::BinaryReader& in) final;

  /// observe() calls so far.
  long long steps() const { return m_steps; }
  /// Episodes ended so far, over all agents.
  long long episodes() const { return m_episodes; }

 protected:
  /// The outcome of the step being learned: one column or entry per agent.
  struct Transition {
    /// s′: the final observation where the agent's episode ended, else the current observation.
    Eigen::MatrixXf nextObservations;
    /// r of the step.
    Eigen::VectorXf rewards;
    /// 1 where the episode terminated (no bootstrap from s′).
    std::vector<std::uint8_t> terminated;
    /// 1 where the episode ended, terminated or truncated.
    std::vector<std::uint8_t> ended;
  };

  /// Sets up the loop for `behaviour` with a random stream seeded by `seed`; `stateTag` and
  /// `stateVersion` open the saved state (e.g. "a2c", 3).
  OnlineAlgorithm(const BehaviourInfo& behaviour, std::uint64_t seed, std::string stateTag, std::uint32_t stateVersion);

  /// The learning rule for one step (the one act() chose); records its samples in report().
  virtual void learn(const Transition& step, const TrainingProgress& progress) = 0;
  /// Steps per report; the default reportDue() compares the interval's ticks with it.
  virtual int logInterval() const { return 1; }
  /// True when update() should be called: by default once logInterval() steps have been observed.
  virtual bool reportDue() const { return m_report.ticks() >= logInterval(); }
  /// Adds the values reported as they are at report time (counters, σ, weight norms).
  virtual void completeReport(StatReport& report) { static_cast<void>(report); }
  /// Reads a state written before the online base (it opens with the number 1, not a header) into
  /// this learner and returns true; the default returns false and load() refuses the state.
  virtual bool loadUnversioned(core::BinaryReader& in) { return false; }
  /// Sets the shared state converted from such an older layout.
  void restoreShared(const core::Rng& rng, long long steps, long long episodes, const StatReport& report) {
    m_rng = rng;
    m_steps = steps;
    m_episodes = episodes;
    m_report = report;
  }
  /// Writes and reads the rule's own state (weights, traces, pending step).
  virtual void saveLearner(core::BinaryWriter& out) const = 0;
  virtual void loadLearner(core::BinaryReader& in) = 0;

  /// The behaviour this learner serves.
  const BehaviourInfo& behaviour() const { return m_behaviour; }
  /// Agents of the behaviour.
  int numAgents() const { return m_behaviour.numAgents; }
  /// The learner's only random stream (initialization, exploration), saved in checkpoints.
  core::Rng& rng() { return m_rng; }
  /// The statistics: declare keys in the constructor, add samples in learn().
  StatReport& report() { return m_report; }
  const StatReport& report() const { return m_report; }

 private:
  BehaviourInfo m_behaviour;
  std::string m_stateTag;
  std::uint32_t m_stateVersion;
  core::Rng m_rng;
  StatReport m_report;
  Transition m_step;
  long long m_steps = 0;
  long long m_episodes = 0;
};

}  // namespace dojo::rl
