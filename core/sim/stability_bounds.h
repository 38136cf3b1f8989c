#pragma once
// StabilityBounds: the physics blow-up limits a scene checks after each step (World::findInstability),
// declared once so every Bullet scene offers the same three keys.

#include "core/params/param_binding.h"

namespace dojo::sim {

/// Speeds and distances no sane simulation reaches: beyond them (or at a NaN) the world has blown up
/// and the scene ends the episode as truncated with StepResult::instability set.
struct StabilityBounds {
  /// Largest linear speed of any body, robot base or link, m/s. Range [1, 10^9].
  double maxSpeed = 1000.0;
  /// Largest angular speed of any body or robot base and joint speed of any joint, rad/s (m/s for
  /// prismatic joints). Range [1, 10^9].
  double maxAngularSpeed = 10000.0;
  /// Largest distance of any body, robot base or link from the world origin, m. Range [1, 10^9].
  double maxPosition = 1000.0;

  template <class Binder>
  void describe(Binder& b) {
    b.field(maxSpeed, {.key = "unstable_speed",
                       .label = "Blow-up speed",
                       .help = "A body moving faster than this ends the episode as physically unstable (sim_unstable).",
                       .min = 1,
                       .max = 1e9,
                       .logScale = true,
                       .unit = "m/s",
                       .group = "Stability",
                       .when = core::ApplyWhen::NextEpisode});
    b.field(maxAngularSpeed,
            {.key = "unstable_angular_speed",
             .label = "Blow-up angular speed",
             .help = "A body or joint turning faster than this ends the episode as physically unstable (sim_unstable).",
             .min = 1,
             .max = 1e9,
             .logScale = true,
             .unit = "rad/s",
             .group = "Stability",
             .when = core::ApplyWhen::NextEpisode});
    b.field(maxPosition, {.key = "unstable_distance",
                          .label = "Blow-up distance",
                          .help = "A body farther than this from the origin ends the episode as physically unstable "
                                  "(sim_unstable).",
                          .min = 1,
                          .max = 1e9,
                          .logScale = true,
                          .unit = "m",
                          .group = "Stability",
                          .when = core::ApplyWhen::NextEpisode});
  }
};

}  // namespace dojo::sim
