#pragma once
// "curriculum_counting": a tiny test scene with a curriculum, so the core/train tests can check the
// curriculum mechanism without linking scenes/.

#include <limits>
#include <memory>

#include "core/base/binary_io.h"
#include "core/env/env.h"
#include "core/env/rng_state_io.h"
#include "core/env/scene_registry.h"

namespace dojo::core::testing {

/// Episodes of `episode_length` steps. At reset the episode takes the parameters `difficulty`
/// (d in [0, 1]) and `items` (1..10) and draws u ~ U[0, 1); every step earns the terms
/// difficulty = d and items = items (weights 1 and 0.1) and action = a (weight 0); the last step
/// succeeds when u ≥ 0.8·d, so the success probability is 1 − 0.8·d. Observation [step, d, items].
class CurriculumCountingEnv final : public Env {
 public:
  explicit CurriculumCountingEnv(const ParamSet& params) : m_length(static_cast<int>(params.number("episode_length"))) {
    const float inf = std::numeric_limits<float>::infinity();
    m_observationSpace = Space::box(Eigen::VectorXf::Constant(3, -inf), Eigen::VectorXf::Constant(3, inf));
    m_actionSpace = Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Constant(1, 1.0f));
    m_terms = {{.key = "difficulty", .label = "Difficulty", .help = "The episode's difficulty.", .defaultWeight = 1.0},
               {.key = "items", .label = "Items", .help = "The episode's item count.", .defaultWeight = 0.1},
               {.key = "action", .label = "Action", .help = "The action.", .defaultWeight = 0.0}};
    m_rewardWeights.resize(3);
    m_rewardWeights << 1.0, 0.1, 0.0;
    setParams(params);
  }

  /// episode_length (Restart), difficulty and items (NextEpisode), the curriculum's parameters.
  static std::vector<ParamSpec> specs() {
    ParamSpec length{.key = "episode_length", .min = 1, .max = 100, .when = ApplyWhen::Restart};
    length.type = ParamType::Int;
    length.defaultValue = 4LL;
    ParamSpec difficulty{.key = "difficulty", .min = 0, .max = 1, .when = ApplyWhen::NextEpisode};
    difficulty.type = ParamType::Float;
    difficulty.defaultValue = 1.0;
    ParamSpec items{.key = "items", .min = 1, .max = 10, .when = ApplyWhen::NextEpisode};
    items.type = ParamType::Int;
    items.defaultValue = 5LL;
    return {length, difficulty, items};
  }

  const Space& observationSpace() const override { return m_observationSpace; }
  const Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_terms; }
  bool definesSuccess() const override { return true; }

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override {
    // The episode keeps the parameters in force now (they are part of the snapshot).
    if (seed) m_rng.reseed(*seed);
    m_count = 0;
    m_difficulty = m_paramDifficulty;
    m_items = m_paramItems;
    m_draw = m_rng.uniform();
    observation.resize(3);
    observation << 0.0f, static_cast<float>(m_difficulty), static_cast<float>(m_items);
  }
  void step(const Eigen::VectorXf& action, StepResult& out) override {
    ++m_count;
    out.rewardTerms.resize(3);
    out.rewardTerms << m_difficulty, static_cast<double>(m_items), static_cast<double>(action[0]);
    out.reward = weightedReward(out.rewardTerms);
    out.terminated = m_count >= m_length;
    out.truncated = false;
    out.success = out.terminated && m_draw >= 0.8 * m_difficulty;
    out.observation.resize(3);
    out.observation << static_cast<float>(m_count), static_cast<float>(m_difficulty), static_cast<float>(m_items);
  }
  void setParams(const ParamSet& params) override {
    m_paramDifficulty = params.number("difficulty");
    m_paramItems = static_cast<int>(params.number("items"));
  }
  std::string snapshot() const override {
    BinaryWriter out;
    out.write<int>(m_count);
    out.write<double>(m_difficulty);
    out.write<int>(m_items);
    out.write<double>(m_draw);
    writeRngState(out, m_rng);
    return out.bytes();
  }
  void restore(const std::string& snapshot) override {
    BinaryReader in(snapshot, "curriculum_counting");
    m_count = in.read<int>();
    m_difficulty = in.read<double>();
    m_items = in.read<int>();
    m_draw = in.read<double>();
    readRngState(in, m_rng);
  }

 private:
  int m_length;
  double m_paramDifficulty = 1.0;
  int m_paramItems = 5;
  int m_count = 0;
  double m_difficulty = 1.0;
  int m_items = 5;
  double m_draw = 0.0;
  Rng m_rng;
  Space m_observationSpace, m_actionSpace;
  std::vector<RewardTermSpec> m_terms;
};

/// Registers "curriculum_counting" with its curriculum: difficulty 0 → 1, items round(1 + 4λ)
/// (halves to even), default algorithm PPO.
inline void registerCurriculumCountingScene(SceneRegistry& registry) {
  registry.add(
      {.id = "curriculum_counting",
       .displayName = "Curriculum counting (test)",
       .description = "A tiny test env whose difficulty and item count follow a curriculum.",
       .paramSpecs = [] { return CurriculumCountingEnv::specs(); },
       .create = [](const ParamSet& params) -> std::unique_ptr<Env> {
         return std::make_unique<CurriculumCountingEnv>(params);
       },
       .createBatch = {},
       .defaultAlgorithm = "ppo",
       .resetDependsOnSeed = true,
       .curriculum = {{.key = "difficulty", .atZero = 0.0, .atOne = 1.0},
                      {.key = "items", .atZero = 1.0, .atOne = 5.0, .rounding = CurriculumRounding::HalfEven}}});
}

}  // namespace dojo::core::testing
