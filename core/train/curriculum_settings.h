#pragma once
// The `trainer.curriculum.*` keys: whether a run raises the scene's curriculum level λ and by which rule.

#include "core/params/param_binding.h"

namespace dojo::core {

/// How the trainer advances a scene's curriculum (see CurriculumSchedule for the rule).
struct CurriculumSettings {
  /// Train on the scene's curriculum (the scene must declare one and define success).
  bool enabled = false;
  /// Episodes in the success window; λ can advance only when it is full. Range 1..10^7.
  int window = 1000;
  /// λ advances when the window's success rate is strictly above this. Range [0, 1].
  double threshold = 0.7;
  /// Advances from λ = 0 to λ = 1: each raises λ by 1/steps. Range 1..10^6.
  int steps = 8;
  /// λ at the start of the run; a live edit sets λ directly. Range [0, 1].
  double level = 0.0;

  template <class Binder>
  void describe(Binder& b) {
    b.field(enabled, {.key = "curriculum.enabled",
                      .label = "Curriculum",
                      .help = "Raise the scene's curriculum level as the success rate over recent episodes grows.",
                      .group = "Curriculum",
                      .when = ApplyWhen::Restart});
    b.field(window, {.key = "curriculum.window",
                     .label = "Curriculum window",
                     .help = "Number of most recent training episodes whose success rate decides an advance.",
                     .min = 1,
                     .max = 1e7,
                     .unit = "episodes",
                     .group = "Curriculum",
                     .when = ApplyWhen::Live});
    b.field(threshold, {.key = "curriculum.threshold",
                        .label = "Curriculum threshold",
                        .help = "The level advances when the full window's success rate is strictly above this.",
                        .min = 0,
                        .max = 1,
                        .step = 0.05,
                        .group = "Curriculum",
                        .when = ApplyWhen::Live});
    b.field(steps, {.key = "curriculum.steps",
                    .label = "Curriculum steps",
                    .help = "Advances from level 0 to level 1; each raises the level by one over this number.",
                    .min = 1,
                    .max = 1e6,
                    .group = "Curriculum",
                    .when = ApplyWhen::Restart});
    b.field(level, {.key = "curriculum.level",
                    .label = "Curriculum level",
                    .help = "Difficulty level from 0 (easiest) to 1 (the full task) at the start; a live edit sets it.",
                    .min = 0,
                    .max = 1,
                    .step = 0.125,
                    .group = "Curriculum",
                    .when = ApplyWhen::Live});
  }
};

}  // namespace dojo::core
