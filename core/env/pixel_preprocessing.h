#pragma once
// The DeepMind Atari preprocessing as scene parameters: which pixel wrappers the env pipeline puts on a pixel scene.

#include <memory>
#include <optional>

#include "core/env/env.h"
#include "core/params/param_binding.h"

namespace dojo::core {

/// Settings of the pixel wrappers, declared once. A pixel scene (a core::PixelEnv) includes this struct
/// in its config and calls describe() from its own, with its own defaults; the env pipeline
/// (makeEnv) then wraps every copy of the scene, innermost first: sticky actions → no-op reset →
/// frame skip with max-pool → grayscale → area resize → reward sign clipping → frame stack, with the
/// time limit outside (so `max_episode_steps` counts agent steps). The neutral values (0, 1, false)
/// leave a wrapper out; the defaults here are all neutral.
struct PixelPreprocessing {
  /// Probability that a frame repeats the previous frame's action (ALE sticky actions; 0: off), in [0, 1].
  double repeatActionProbability = 0.0;
  /// Episodes start after 1..noop_max NOOP frames (0: off), in [0, 1000].
  int noopMax = 0;
  /// Frames per agent step, the last two max-pooled (1: off), in [1, 100].
  int frameSkip = 1;
  /// Convert RGB frames to grey (ITU-R 601 luma as OpenCV computes it).
  bool grayscale = false;
  /// Resize frames to screen_size × screen_size by area averaging (0: keep the size), in [0, 1024].
  int screenSize = 0;
  /// Observations stacked along the channel axis, oldest first (1: off), in [1, 64].
  int frameStack = 1;
  /// Replace each agent step's reward by its sign.
  bool clipRewardSign = false;

  /// Mnih et al. (2015) as Stable-Baselines3's AtariWrapper and VecFrameStack apply them (the v4
  /// protocol: no sticky actions): no-op 30, skip 4, grey, 84 × 84, stack 4, sign-clipped rewards.
  static PixelPreprocessing deepMind() {
    return {.repeatActionProbability = 0.0,
            .noopMax = 30,
            .frameSkip = 4,
            .grayscale = true,
            .screenSize = 84,
            .frameStack = 4,
            .clipRewardSign = true};
  }

  /// Declares every field's ParamSpec once (group "Preprocessing"; they change the spaces, so Restart).
  template <class Binder>
  void describe(Binder& b) {
    const char* group = "Preprocessing";
    b.field(repeatActionProbability,
            {.key = "repeat_action_probability",
             .label = "Sticky actions",
             .help = "Probability that a frame repeats the previous frame's action instead of the new one (ALE).",
             .min = 0.0,
             .max = 1.0,
             .group = group,
             .when = ApplyWhen::Restart});
    b.field(noopMax, {.key = "noop_max",
                      .label = "No-op reset",
                      .help = "Each episode starts after a random 1 to noop_max NOOP frames (0 disables it).",
                      .min = 0,
                      .max = 1000,
                      .unit = "frames",
                      .group = group,
                      .when = ApplyWhen::Restart});
    b.field(frameSkip, {.key = "frame_skip",
                        .label = "Frame skip",
                        .help = "Frames each action is repeated for; the frame is the maximum of the last two.",
                        .min = 1,
                        .max = 100,
                        .unit = "frames",
                        .group = group,
                        .when = ApplyWhen::Restart});
    b.field(grayscale, {.key = "grayscale",
                        .label = "Grayscale",
                        .help = "Convert RGB frames to grey levels (0.299 R + 0.587 G + 0.114 B).",
                        .group = group,
                        .when = ApplyWhen::Restart});
    b.field(screenSize, {.key = "screen_size",
                         .label = "Screen size",
                         .help = "Resize frames to this many pixels square by area averaging (0 keeps the size).",
                         .min = 0,
                         .max = 1024,
                         .unit = "px",
                         .group = group,
                         .when = ApplyWhen::Restart});
    b.field(frameStack, {.key = "frame_stack",
                         .label = "Frame stack",
                         .help = "Number of most recent observations stacked as channels, oldest first.",
                         .min = 1,
                         .max = 64,
                         .group = group,
                         .when = ApplyWhen::Restart});
    b.field(clipRewardSign, {.key = "clip_reward_sign",
                             .label = "Clip reward sign",
                             .help = "Replace each step's reward by its sign (-1, 0 or +1); reward terms stay raw.",
                             .group = group,
                             .when = ApplyWhen::Restart});
  }
};

/// The preprocessing a scene's parameters ask for, or nothing when they do not declare its keys
/// (scenes that are not pixel scenes).
std::optional<PixelPreprocessing> pixelPreprocessingOf(const ParamSet& sceneParams);

/// Wraps `scene` as `settings` say (see PixelPreprocessing). Settings that need frames on an env that
/// is not a core::PixelEnv throw InputError naming the key.
std::unique_ptr<Env> applyPixelPreprocessing(std::unique_ptr<Env> scene, const PixelPreprocessing& settings);

}  // namespace dojo::core
