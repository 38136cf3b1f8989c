#pragma once
// CartPole: Gymnasium's CartPole-v1, constant for constant.

#include <numbers>
#include <vector>

#include "core/base/rng.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "core/params/param_binding.h"

namespace dojo::scenes {

/// CartPole's parameters; the defaults are Gymnasium CartPole-v1's.
struct CartPoleConfig {
  /// Gravitational acceleration, m/s², in [0, 100].
  double gravity = 9.8;
  /// Mass of the cart, kg, in [0.01, 100].
  double massCart = 1.0;
  /// Mass of the pole, kg, in [0.001, 100].
  double massPole = 0.1;
  /// Half the pole's length (pivot to centre of mass), m, in [0.01, 10].
  double length = 0.5;
  /// Magnitude of the push applied each step, N, in [0, 1000].
  double forceMag = 10.0;
  /// Integration time step, s, in [1e-4, 1].
  double tau = 0.02;
  /// The episode terminates when |θ| exceeds this, rad (12°), in (0, π]; fixes the observation bounds.
  double thetaThresholdRadians = 12.0 * 2.0 * std::numbers::pi / 360.0;
  /// The episode terminates when |x| exceeds this, m, in (0, 100]; fixes the observation bounds.
  double xThreshold = 2.4;
  /// Steps after which the env pipeline truncates an episode (0: no limit), in [0, 1e7].
  int maxEpisodeSteps = 500;

  /// Declares every field's ParamSpec once (keys as Gymnasium names them).
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(gravity, {.key = "gravity",
                      .label = "Gravity",
                      .help = "Gravitational acceleration in m/s².",
                      .min = 0.0,
                      .max = 100.0,
                      .unit = "m/s²",
                      .group = "Physics",
                      .when = ApplyWhen::NextEpisode});
    b.field(massCart, {.key = "masscart",
                       .label = "Cart mass",
                       .help = "Mass of the cart in kg.",
                       .min = 0.01,
                       .max = 100.0,
                       .unit = "kg",
                       .group = "Physics",
                       .when = ApplyWhen::NextEpisode});
    b.field(massPole, {.key = "masspole",
                       .label = "Pole mass",
                       .help = "Mass of the pole in kg.",
                       .min = 0.001,
                       .max = 100.0,
                       .unit = "kg",
                       .group = "Physics",
                       .when = ApplyWhen::NextEpisode});
    b.field(length, {.key = "length",
                     .label = "Pole half-length",
                     .help = "Distance from the pivot to the pole's centre of mass (half its length) in m.",
                     .min = 0.01,
                     .max = 10.0,
                     .unit = "m",
                     .group = "Physics",
                     .when = ApplyWhen::NextEpisode});
    b.field(forceMag, {.key = "force_mag",
                       .label = "Push force",
                       .help = "Magnitude of the push in N.",
                       .min = 0.0,
                       .max = 1000.0,
                       .unit = "N",
                       .group = "Physics",
                       .when = ApplyWhen::NextEpisode});
    b.field(tau, {.key = "tau",
                  .label = "Time step",
                  .help = "Seconds between state updates (Euler step).",
                  .min = 1e-4,
                  .max = 1.0,
                  .unit = "s",
                  .group = "Physics",
                  .when = ApplyWhen::NextEpisode});
    b.field(thetaThresholdRadians,
            {.key = "theta_threshold_radians",
             .label = "Angle limit",
             .help = "Pole angle in rad beyond which the episode terminates (also sets the observation bounds).",
             .min = 1e-3,
             .max = std::numbers::pi,
             .unit = "rad",
             .group = "Task",
             .when = ApplyWhen::Restart});
    b.field(xThreshold,
            {.key = "x_threshold",
             .label = "Track limit",
             .help = "Cart position in m beyond which the episode terminates (also sets the observation bounds).",
             .min = 1e-3,
             .max = 100.0,
             .unit = "m",
             .group = "Task",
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

/// A pole hinged on a cart that moves along a frictionless track; push left or right to keep it up.
/// Observation (x, ẋ, θ, θ̇) as float32, action Discrete(2), reward 1 per step (term `alive`).
class CartPoleEnv final : public core::Env {
 public:
  /// The dynamic state, in double precision: position (m), velocity (m/s), angle (rad, 0 upright,
  /// positive leaning towards +x), angular velocity (rad/s).
  struct State {
    double x = 0.0, xDot = 0.0, theta = 0.0, thetaDot = 0.0;
  };

  /// Creates the env; the thresholds are fixed for its lifetime, the physics may change per episode.
  explicit CartPoleEnv(const CartPoleConfig& config = {});

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }

  /// State uniform in ±0.05 per element, drawn from the env's stream (re-seeded when a seed is given).
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  /// Action 1 pushes towards +x, anything else (0) towards −x; one explicit Euler step.
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;
  /// Picks up the physics constants; the thresholds keep their construction values (Restart).
  void setParams(const core::ParamSet& params) override;

  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Track, cart and pole, in metres with z up; the cart moves along x.
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;

  /// The current state.
  const State& state() const { return m_state; }
  /// Overwrites the state (tests, scripted starts).
  void setState(const State& state) { m_state = state; }
  /// The parameters in use.
  const CartPoleConfig& config() const { return m_config; }

 private:
  void writeObservation(Eigen::VectorXf& observation) const;

  CartPoleConfig m_config;
  double m_totalMass = 0.0;
  double m_poleMassLength = 0.0;
  State m_state;
  core::Rng m_rng;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;
};

/// Adds `cartpole` to the scene registry.
void registerCartPole(core::SceneRegistry& registry);

}  // namespace dojo::scenes
