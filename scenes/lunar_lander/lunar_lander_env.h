#pragma once
// LunarLander: Gymnasium's LunarLander-v3 (discrete) and LunarLanderContinuous-v3 on Box2D 2.4.1,
// statistically equivalent to Gymnasium (which runs Box2D 2.3; see README.md).

#include <array>
#include <optional>
#include <vector>

#include "core/base/rng.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "scenes/lunar_lander/lunar_lander_config.h"
#include "scenes/lunar_lander/lunar_lander_dynamics.h"
#include "scenes/lunar_lander/lunar_lander_world.h"

namespace dojo::scenes {

/// Land a two-legged craft on the pad between the flags with a main and two side engines.
/// Observation Box(8) float32; action Discrete(4) or Box(2) in [−1, 1]. Reward terms: shaping
/// (the change of the shaping potential), main_engine (−0.3 m), side_engine (−0.03 s), crash (−100
/// on a crash or leaving the screen), rest (+100 when the lander falls asleep). On a terminating
/// step the crash or rest term replaces the others, as Gymnasium sets the reward there.
class LunarLanderEnv final : public core::Env {
 public:
  /// Reward term indices, in rewardTerms() order.
  enum Term { kShaping = 0, kMainEngine, kSideEngine, kCrash, kRest, kTermCount };

  /// Creates the env; `continuous` is fixed for its lifetime, the physics may change per episode.
  explicit LunarLanderEnv(const LunarLanderConfig& config = {});

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }

  /// Draws the terrain, the push and (with wind) the wind indices, builds a fresh world and runs
  /// the no-op first step, whose observation it returns.
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  /// Wind, engines, one world step, observation, reward terms, termination.
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;
  /// Picks up gravity and wind for the next episode; `continuous` keeps its construction value.
  void setParams(const core::ParamSet& params) override;

  /// The random stream where the episode began, the episode's physics and its actions: restore()
  /// rebuilds the world and replays them (a Box2D world cannot be serialized exactly).
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Terrain, pad flags, hull, legs and the three engine flames, in metres with z up (Box2D's
  /// x − 10 and y in the x–z plane).
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;

  /// The parameters in use.
  const LunarLanderConfig& config() const { return m_config; }
  /// The world (tests: hand-set states).
  LunarLanderWorld& world() { return m_world; }
  const LunarLanderWorld& world() const { return m_world; }
  /// This episode's smoothed terrain heights at x = 2i m.
  const std::array<double, lunar::kChunks>& terrain() const { return m_terrain; }
  /// The state vector after the last step, in double.
  const lunar::StateVector& state() const { return m_state; }
  /// The throttles of the last step.
  const lunar::Throttle& lastThrottle() const { return m_lastThrottle; }
  /// The wind and turbulence indices (meaningful with enable_wind).
  double windIndex() const { return m_windIndex; }
  double torqueIndex() const { return m_torqueIndex; }

 private:
  // The physics an episode was started with (parameters may change before the next one).
  struct EpisodePhysics {
    double gravity = -10.0;
    bool enableWind = false;
    double windPower = 15.0, turbulencePower = 1.5;
  };
  void startEpisode(core::StepResult& first);
  void advance(float a0, float a1, core::StepResult& out);

  LunarLanderConfig m_config;
  EpisodePhysics m_physics;
  LunarLanderWorld m_world;
  core::Rng m_rng;
  // Replay record of the current episode: the stream at its start and every action since.
  bool m_episodeStarted = false;
  core::Rng::State m_episodeStart;
  std::vector<std::array<float, 2>> m_actions;
  // Step state.
  std::array<double, lunar::kChunks> m_terrain{};
  double m_windIndex = 0.0, m_torqueIndex = 0.0;
  std::optional<double> m_previousShaping;
  lunar::StateVector m_state{};
  lunar::Throttle m_lastThrottle;
  core::StepResult m_scratch;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;
};

/// Adds `lunar_lander` to the scene registry.
void registerLunarLander(core::SceneRegistry& registry);

}  // namespace dojo::scenes
