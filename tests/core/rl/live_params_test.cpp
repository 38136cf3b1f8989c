// Every tunable marked Live is applied live, for every registered algorithm: after setParams()
// with a different valid value, params() reports it and the learner behaves differently from one
// left alone (actions, statistics, schedule values or saved state within a short run). Keys that
// are not Live keep their value. The loop body sees only an AlgorithmEntry, so it does not
// depend on how the registry is obtained.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/params/param_set.h"
#include "core/rl/common/algorithm.h"
#include "tests/core/rl/test_algorithms.h"

namespace dojo::rl {
namespace {

using core::ParamSet;
using core::ParamSpec;
using core::ParamType;
using core::ParamValue;

constexpr int kAgents = 2;
constexpr int kFeatures = 8;
constexpr int kSteps = 400;
constexpr int kEpisodeLength = 5;

/// The registered algorithms; the one place that knows where they come from.
const std::vector<AlgorithmEntry>& registeredAlgorithms() { return testAlgorithms().entries(); }

/// Tiny behaviours: 8 observation elements in [0, 1], two agents; four discrete actions or a 2-D Box.
BehaviourInfo tinyBehaviour(bool boxActions) {
  BehaviourInfo info;
  info.observationSpace = core::Space::box(Eigen::VectorXf::Zero(kFeatures), Eigen::VectorXf::Ones(kFeatures));
  info.actionSpace =
      boxActions ? core::Space::box(-Eigen::VectorXf::Ones(2), Eigen::VectorXf::Ones(2)) : core::Space::discrete(4);
  info.numAgents = kAgents;
  return info;
}

/// What a short run shows of a learner, as bytes (so NaN statistics compare equal to themselves):
/// every action, update row (with its step) and schedule value, then the saved state.
using Trace = std::string;

template <class T>
void append(Trace& trace, const T& value) {
  trace.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void append(Trace& trace, const UpdateStats& stats) {
  for (const auto& [key, value] : stats) {
    trace += key;
    append(trace, value);
  }
}

/// Runs `learner` on a synthetic stream (random observations, a reward for repeating the first
/// observation, episodes of five steps that alternately terminate and truncate).
Trace run(Algorithm& learner, const BehaviourInfo& behaviour) {
  Trace trace;
  core::Rng rng(11);
  const bool box = behaviour.actionSpace.kind == core::Space::Kind::Box;
  auto draw = [&](Eigen::MatrixXf& m) {
    m.resize(kFeatures, kAgents);
    for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = static_cast<float>(rng.uniform());
  };
  core::AgentBatch batch;
  draw(batch.observations);
  batch.rewards.setZero(kAgents);
  batch.terminated.assign(kAgents, 0);
  batch.truncated.assign(kAgents, 0);
  for (int t = 0; t < kSteps; ++t) {
    learner.act(batch.observations, batch.actions);
    for (Eigen::Index k = 0; k < batch.actions.size(); ++k) append(trace, batch.actions.data()[k]);
    // Reward, episode ends and the next observations.
    const bool ends = (t + 1) % kEpisodeLength == 0;
    const bool terminates = ends && ((t + 1) / kEpisodeLength) % 2 == 1;
    for (int i = 0; i < kAgents; ++i) {
      const float target = box ? batch.observations(0, i) : std::floor(batch.observations(0, i) * 4.0f);
      const float gap = batch.actions(0, i) - target;
      batch.rewards[i] = box ? -gap * gap : (gap == 0.0f ? 1.0f : 0.0f);
      batch.terminated[static_cast<std::size_t>(i)] = terminates ? 1 : 0;
      batch.truncated[static_cast<std::size_t>(i)] = ends && !terminates ? 1 : 0;
    }
    draw(batch.finalObservations);
    draw(batch.observations);
    const TrainingProgress progress{.steps = (t + 1) * kAgents, .totalSteps = kSteps * kAgents};
    learner.observe(batch, progress);
    if (learner.wantsUpdate()) {
      append(trace, t);
      append(trace, learner.update(progress));
    }
    append(trace, learner.scheduleValues());
  }
  core::BinaryWriter out;
  learner.save(out);
  return trace + out.bytes();
}

/// Settings that keep the probe runs short (applied where the algorithm has the key).
ParamSet quickParams(const AlgorithmEntry& entry) {
  ParamSet params(entry.paramSpecs());
  const std::map<std::string, ParamValue> quick = {{"n_steps", 32LL},
                                                   {"batch_size", 16LL},
                                                   {"learning_starts", 20LL},
                                                   {"buffer_size", 1000LL},
                                                   {"net_arch", std::vector<long long>{8}},
                                                   {"net_arch_pi", std::vector<long long>{8}},
                                                   {"net_arch_vf", std::vector<long long>{8}},
                                                   {"hidden_units", 4LL},
                                                   {"blocked_index", std::vector<long long>{1, 6, 3, 4}}};
  for (const auto& [key, value] : quick)
    if (params.has(key)) params.set(key, value);
  return params;
}

/// Keys that matter only in some configurations: the base settings under which they are probed.
ParamSet probeParams(const AlgorithmEntry& entry, const std::string& key) {
  ParamSet params = quickParams(entry);
  struct Context {
    std::string algo, key;
    std::vector<std::pair<std::string, ParamValue>> settings;
  };
  const std::vector<Context> contexts = {
      // The ACE's discount and input trace exist only with the adaptive critic.
      {"ase", "gamma", {{"adaptive_critic", true}}},
      {"ase", "input_trace_decay", {{"adaptive_critic", true}}},
      // DQN's τ acts when the target follows the network, every target_update_interval steps.
      {"dqn", "tau", {{"target_update_interval", 1LL}}},
      // Var-CACLA differs from CACLA once the TD variance is small enough for several updates.
      {"cacla", "variant", {{"var_beta", 0.5}}},
      {"cacla", "max_actor_updates", {{"variant", std::string("var_cacla")}, {"var_beta", 0.5}}},
      // PPO's schedule floors act on linear schedules; the entropy schedule on a nonzero coefficient.
      {"ppo", "lr_floor", {{"lr_schedule", std::string("linear")}}},
      {"ppo", "clip_range_floor", {{"clip_range_schedule", std::string("linear")}}},
      {"ppo", "ent_coef_floor", {{"ent_coef_schedule", std::string("linear")}}},
      {"ppo", "ent_coef_schedule", {{"ent_coef", 0.01}}},
  };
  for (const Context& c : contexts)
    if (c.algo == entry.id && c.key == key)
      for (const auto& [otherKey, value] : c.settings) params.set(otherKey, value);
  return params;
}

/// Valid values other than `current`, the likeliest to change behaviour first.
std::vector<ParamValue> otherValues(const ParamSpec& spec, const ParamValue& current) {
  std::vector<ParamValue> candidates;
  const auto finite = [](double x) { return std::isfinite(x) && std::abs(x) < 1e12; };
  switch (spec.type) {
    case ParamType::Bool:
      candidates.push_back(!std::get<bool>(current));
      break;
    case ParamType::Enum:
      for (const std::string& choice : spec.choices) candidates.push_back(choice);
      break;
    case ParamType::Int: {
      const long long v = std::get<long long>(current);
      for (long long c : {v / 2, v * 2, v + 1, v - 1, 1LL, 0LL}) candidates.push_back(c);
      if (finite(spec.min)) candidates.push_back(static_cast<long long>(spec.min));
      break;
    }
    case ParamType::Float: {
      const double v = std::get<double>(current);
      for (double c : {v * 0.5, v * 2.0, 1e-4, 0.01, 0.1, 0.5, 1.0, 2.0}) candidates.push_back(c);
      if (finite(spec.min)) candidates.push_back(spec.min);
      if (finite(spec.min) && finite(spec.max)) candidates.push_back(0.5 * (spec.min + spec.max));
      if (finite(spec.max)) candidates.push_back(spec.max);
      break;
    }
    default:
      break;
  }
  // Keep the valid ones that differ from the current value.
  std::vector<ParamValue> valid;
  for (const ParamValue& c : candidates) {
    if (c == current) continue;
    try {
      ParamSet::validate(spec, c, {});
      valid.push_back(c);
    } catch (const core::InputError&) {
    }
  }
  return valid;
}

/// The tiny behaviour the entry supports (discrete actions first).
std::optional<BehaviourInfo> behaviourFor(const AlgorithmEntry& entry) {
  for (bool box : {false, true}) {
    const BehaviourInfo info = tinyBehaviour(box);
    if (entry.supports(info.observationSpace, info.actionSpace)) return info;
  }
  return std::nullopt;
}

TEST(LiveParams, EveryLiveKeyIsReportedAndChangesTheLearner) {
  int probed = 0;
  for (const AlgorithmEntry& entry : registeredAlgorithms()) {
    const std::optional<BehaviourInfo> behaviour = behaviourFor(entry);
    ASSERT_TRUE(behaviour) << entry.id << " supports neither tiny behaviour";
    for (const ParamSpec& spec : entry.paramSpecs()) {
      if (spec.when != core::ApplyWhen::Live) continue;
      const ParamSet base = probeParams(entry, spec.key);
      auto untouched = entry.create(base, *behaviour, 5);
      const Trace reference = run(*untouched, *behaviour);

      // Some other valid value must be reported by params() and change what the learner does.
      bool changed = false;
      const std::vector<ParamValue> candidates = otherValues(spec, base.value(spec.key));
      ASSERT_FALSE(candidates.empty()) << entry.id << "." << spec.key << ": no other valid value to try";
      for (const ParamValue& value : candidates) {
        auto edited = entry.create(base, *behaviour, 5);
        ParamSet edit = base;
        edit.set(spec.key, value);
        edited->setParams(edit);
        ASSERT_EQ(edited->params().value(spec.key), value)
            << entry.id << "." << spec.key << " = " << core::formatParamValue(value) << " is not reported";
        if (run(*edited, *behaviour) != reference) {
          changed = true;
          break;
        }
      }
      EXPECT_TRUE(changed) << entry.id << "." << spec.key
                           << " is marked Live but no edited value changed the learner's behaviour";
      ++probed;
    }
  }
  EXPECT_GT(probed, 40);
}

TEST(LiveParams, KeysThatAreNotLiveKeepTheirValue) {
  for (const AlgorithmEntry& entry : registeredAlgorithms()) {
    const std::optional<BehaviourInfo> behaviour = behaviourFor(entry);
    ASSERT_TRUE(behaviour) << entry.id;
    const ParamSet base = quickParams(entry);
    for (const ParamSpec& spec : entry.paramSpecs()) {
      if (spec.when == core::ApplyWhen::Live) continue;
      const std::vector<ParamValue> candidates = otherValues(spec, base.value(spec.key));
      if (candidates.empty()) continue;
      auto learner = entry.create(base, *behaviour, 5);
      ParamSet edit = base;
      edit.set(spec.key, candidates.front());
      learner->setParams(edit);
      EXPECT_EQ(learner->params().value(spec.key), base.value(spec.key))
          << entry.id << "." << spec.key << " is not Live but an edit changed it";
    }
  }
}

}  // namespace
}  // namespace dojo::rl
