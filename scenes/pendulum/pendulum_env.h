#pragma once
// Pendulum: Gymnasium's Pendulum-v1 swing-up, constant for constant.

#include <vector>

#include "core/base/rng.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "core/params/param_binding.h"

namespace dojo::scenes {

/// Pendulum's parameters; the defaults are Gymnasium Pendulum-v1's.
struct PendulumConfig {
  /// Gravitational acceleration, m/s², in [0, 100].
  double g = 10.0;
  /// Mass of the pendulum, kg, in [0.01, 100].
  double m = 1.0;
  /// Length of the pendulum, m, in [0.01, 10].
  double l = 1.0;
  /// Integration time step, s, in [1e-4, 1].
  double dt = 0.05;
  /// Angular speed limit, rad/s, in (0, 100]; fixes the observation bounds.
  double maxSpeed = 8.0;
  /// Torque limit (actions are clipped to it), N·m, in (0, 100]; fixes the action bounds.
  double maxTorque = 2.0;
  /// Steps after which the env pipeline truncates an episode (0: no limit), in [0, 1e7].
  int maxEpisodeSteps = 200;

  /// Declares every field's ParamSpec once (keys as Gymnasium names them).
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(g, {.key = "g",
                .label = "Gravity",
                .help = "Gravitational acceleration in m/s².",
                .min = 0.0,
                .max = 100.0,
                .unit = "m/s²",
                .group = "Physics",
                .when = ApplyWhen::NextEpisode});
    b.field(m, {.key = "m",
                .label = "Mass",
                .help = "Mass of the pendulum in kg.",
                .min = 0.01,
                .max = 100.0,
                .unit = "kg",
                .group = "Physics",
                .when = ApplyWhen::NextEpisode});
    b.field(l, {.key = "l",
                .label = "Length",
                .help = "Length of the pendulum in m.",
                .min = 0.01,
                .max = 10.0,
                .unit = "m",
                .group = "Physics",
                .when = ApplyWhen::NextEpisode});
    b.field(dt, {.key = "dt",
                 .label = "Time step",
                 .help = "Seconds per step (semi-implicit Euler).",
                 .min = 1e-4,
                 .max = 1.0,
                 .unit = "s",
                 .group = "Physics",
                 .when = ApplyWhen::NextEpisode});
    b.field(maxSpeed, {.key = "max_speed",
                       .label = "Speed limit",
                       .help = "Angular velocity limit in rad/s (also the observation bound).",
                       .min = 1e-3,
                       .max = 100.0,
                       .unit = "rad/s",
                       .group = "Physics",
                       .when = ApplyWhen::Restart});
    b.field(maxTorque, {.key = "max_torque",
                        .label = "Torque limit",
                        .help = "Largest torque in N·m; actions are clipped to ±this (also the action bound).",
                        .min = 1e-3,
                        .max = 100.0,
                        .unit = "N·m",
                        .group = "Physics",
                        .when = ApplyWhen::Restart});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode limit",
                              .help = "Steps after which an episode is truncated (0: no limit).",
                              .min = 0,
                              .max = 1e7,
                              .unit = "steps",
                              .group = "Task",
                              .when = ApplyWhen::NextEpisode});
  }
};

/// Gymnasium's angle_normalize: ((x + π) mod 2π) − π with Python's floored modulo, in [−π, π) (π itself only by
/// rounding).
double angleNormalize(double x);

/// A frictionless pendulum on a fixed pivot, to be swung up and held upright with a limited torque.
/// Observation (cos θ, sin θ, θ̇) as float32, action Box(1) torque in [−2, 2] N·m; reward
/// −(θ² + 0.1·θ̇² + 0.001·u²) as terms `angle`, `velocity`, `torque`; never terminates.
class PendulumEnv final : public core::Env {
 public:
  /// The dynamic state: angle (rad, 0 upright, counter-clockwise positive seen from −y) and
  /// angular velocity (rad/s), in double precision.
  struct State {
    double theta = 0.0, thetaDot = 0.0;
  };

  /// Creates the env; the speed and torque limits are fixed for its lifetime.
  explicit PendulumEnv(const PendulumConfig& config = {});

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }

  /// θ uniform in [−π, π), θ̇ uniform in [−1, 1), from the env's stream (re-seeded when a seed is given).
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  /// Clips the torque, scores the state before the step, then integrates one step.
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;
  /// Picks up g, m, l and dt; the limits keep their construction values (Restart).
  void setParams(const core::ParamSet& params) override;

  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Pivot and rod, in metres with z up; the pendulum swings in the x–z plane.
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;

  /// The current state.
  const State& state() const { return m_state; }
  /// Overwrites the state (tests, scripted starts).
  void setState(const State& state) { m_state = state; }
  /// The parameters in use.
  const PendulumConfig& config() const { return m_config; }

 private:
  void writeObservation(Eigen::VectorXf& observation) const;

  PendulumConfig m_config;
  State m_state;
  core::Rng m_rng;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;
};

/// Adds `pendulum` to the scene registry.
void registerPendulum(core::SceneRegistry& registry);

}  // namespace dojo::scenes
