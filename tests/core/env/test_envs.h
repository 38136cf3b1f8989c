#pragma once
// Tiny deterministic envs for testing wrappers and vectorization.

#include <memory>

#include "core/base/binary_io.h"
#include "core/env/env.h"
#include "core/env/rng_state_io.h"

namespace dojo::core::testing {

/// Observation (steps so far in the episode, a value drawn at reset); terminates after
/// `episodeLength` steps; terms (action, 1) with default weights (1, 0.5); success when action > 0.9.
/// Parameter `episode_length` (NextEpisode) changes the length.
class CountingEnv final : public Env {
 public:
  explicit CountingEnv(int episodeLength, float scale = 1.0f) : m_episodeLength(episodeLength), m_scale(scale) {
    const float inf = std::numeric_limits<float>::infinity();
    m_observationSpace = Space::box(Eigen::VectorXf::Constant(2, -inf), Eigen::VectorXf::Constant(2, inf));
    m_actionSpace = Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Constant(1, 1.0f));
    m_terms = {{.key = "action", .label = "Action", .help = "The action.", .defaultWeight = 1.0},
               {.key = "one", .label = "One", .help = "Always 1.", .defaultWeight = 0.5}};
    m_rewardWeights.resize(2);
    m_rewardWeights << 1.0, 0.5;
  }
  static std::vector<ParamSpec> specs() {
    ParamSpec spec;
    spec.key = "episode_length";
    spec.type = ParamType::Int;
    spec.defaultValue = 3LL;
    spec.min = 1;
    spec.when = ApplyWhen::NextEpisode;
    return {spec};
  }

  const Space& observationSpace() const override { return m_observationSpace; }
  const Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_terms; }
  bool definesSuccess() const override { return true; }

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override {
    if (seed) m_rng.reseed(*seed);
    m_count = 0;
    m_start = static_cast<float>(m_rng.uniform()) * m_scale;
    observation.resize(2);
    observation << 0.0f, m_start;
  }
  void step(const Eigen::VectorXf& action, StepResult& out) override {
    ++m_count;
    out.rewardTerms.resize(2);
    out.rewardTerms << action[0], 1.0;
    out.reward = weightedReward(out.rewardTerms);
    out.terminated = m_count >= m_episodeLength;
    out.truncated = false;
    out.success = action[0] > 0.9f;
    out.observation.resize(2);
    out.observation << static_cast<float>(m_count) * m_scale, m_start;
  }
  void setParams(const ParamSet& params) override {
    if (params.has("episode_length")) m_episodeLength = static_cast<int>(params.number("episode_length"));
  }
  std::string snapshot() const override {
    BinaryWriter out;
    out.write<int>(m_count);
    out.write<float>(m_start);
    writeRngState(out, m_rng);
    return out.bytes();
  }
  void restore(const std::string& snapshot) override {
    BinaryReader in(snapshot, "counting");
    m_count = in.read<int>();
    m_start = in.read<float>();
    readRngState(in, m_rng);
  }

  int count() const { return m_count; }

 private:
  int m_episodeLength;
  float m_scale;
  int m_count = 0;
  float m_start = 0.0f;
  Rng m_rng;
  Space m_observationSpace, m_actionSpace;
  std::vector<RewardTermSpec> m_terms;
};

/// Copies of CountingEnv with the given episode lengths.
inline std::vector<std::unique_ptr<Env>> countingEnvs(const std::vector<int>& lengths, float scale = 1.0f) {
  std::vector<std::unique_ptr<Env>> envs;
  for (int length : lengths) envs.push_back(std::make_unique<CountingEnv>(length, scale));
  return envs;
}

}  // namespace dojo::core::testing
