#pragma once
// LunarLander's constants (Gymnasium LunarLander-v3, gymnasium/envs/box2d/lunar_lander.py) and the
// scene's parameters.

#include <array>

#include "core/params/param_binding.h"

namespace dojo::scenes {

/// Gymnasium's module constants, in its units: pixels are divided by kScale to give metres.
namespace lunar {
inline constexpr double kFps = 50.0;
inline constexpr double kScale = 30.0;  // pixels per metre
inline constexpr double kMainEnginePower = 13.0;
inline constexpr double kSideEnginePower = 0.6;
inline constexpr double kInitialRandom = 1000.0;  // N, bound of the initial push on each axis
/// The lander's hull, pixels, counter-clockwise.
inline constexpr std::array<std::array<double, 2>, 6> kLanderPoly = {
    {{-14, +17}, {-17, 0}, {-17, -10}, {+17, -10}, {+17, 0}, {+14, +17}}};
inline constexpr double kLegAway = 20.0, kLegDown = 18.0;  // pixels
inline constexpr double kLegW = 2.0, kLegH = 8.0;          // half-extents, pixels
inline constexpr double kLegSpringTorque = 40.0;
inline constexpr double kSideEngineHeight = 14.0, kSideEngineAway = 12.0;  // pixels
inline constexpr double kMainEngineYLocation = 4.0;                        // pixels
inline constexpr double kViewportW = 600.0, kViewportH = 400.0;            // pixels
inline constexpr double kW = kViewportW / kScale;                          // 20 m
inline constexpr double kH = kViewportH / kScale;                          // 13.333 m
inline constexpr int kChunks = 11;
/// Box2D's iteration counts per step, as Gymnasium passes them.
inline constexpr int kVelocityIterations = 6 * 30, kPositionIterations = 2 * 30;
/// Terrain smoothing factor: pybox2d-era code uses 0.33, not 1/3 (so the pad sits at 3.3 m).
inline constexpr double kTerrainSmoothing = 0.33;
}  // namespace lunar

/// LunarLander's parameters; the defaults are Gymnasium LunarLander-v3's.
struct LunarLanderConfig {
  /// Box(2) throttles instead of Discrete(4) (LunarLanderContinuous-v3).
  bool continuous = false;
  /// Vertical gravity, m/s², in (−12, 0).
  double gravity = -10.0;
  /// Whether the wind and turbulence act while no leg touches the ground.
  bool enableWind = false;
  /// Peak wind force, N, in [0, 20].
  double windPower = 15.0;
  /// Peak turbulence torque, N·m, in [0, 2].
  double turbulencePower = 1.5;
  /// Steps after which the env pipeline truncates an episode (0: no limit), in [0, 1e7].
  int maxEpisodeSteps = 1000;

  /// Declares every field's ParamSpec once (keys as Gymnasium names them).
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(continuous, {.key = "continuous",
                         .label = "Continuous",
                         .help = "Two throttles in [-1, 1] (main, side) instead of four discrete actions.",
                         .group = "Task",
                         .when = ApplyWhen::Restart});
    b.field(gravity, {.key = "gravity",
                      .label = "Gravity",
                      .help = "Vertical gravitational acceleration in m/s² (negative is down), in (-12, 0).",
                      .min = -11.999,
                      .max = -0.001,
                      .unit = "m/s²",
                      .group = "Physics",
                      .when = ApplyWhen::NextEpisode});
    b.field(enableWind, {.key = "enable_wind",
                         .label = "Wind",
                         .help = "Apply wind and turbulence while no leg touches the ground.",
                         .group = "Physics",
                         .when = ApplyWhen::NextEpisode});
    b.field(windPower, {.key = "wind_power",
                        .label = "Wind power",
                        .help = "Peak horizontal wind force in N.",
                        .min = 0.0,
                        .max = 20.0,
                        .unit = "N",
                        .group = "Physics",
                        .when = ApplyWhen::NextEpisode});
    b.field(turbulencePower, {.key = "turbulence_power",
                              .label = "Turbulence power",
                              .help = "Peak turbulence torque in N·m.",
                              .min = 0.0,
                              .max = 2.0,
                              .unit = "N·m",
                              .group = "Physics",
                              .when = ApplyWhen::NextEpisode});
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

}  // namespace dojo::scenes
