#include "core/env/pixel_preprocessing.h"

#include "core/env/area_resize_env.h"
#include "core/env/clip_reward_env.h"
#include "core/env/frame_stack_env.h"
#include "core/env/grayscale_env.h"
#include "core/env/max_and_skip_env.h"
#include "core/env/noop_reset_env.h"
#include "core/env/sticky_action_env.h"

namespace dojo::core {
namespace {

// The first frame-level setting in use, for the error when the scene renders no frames.
const char* firstFrameKey(const PixelPreprocessing& s) {
  if (s.repeatActionProbability > 0.0) return "repeat_action_probability";
  if (s.noopMax > 0) return "noop_max";
  if (s.frameSkip > 1) return "frame_skip";
  if (s.grayscale) return "grayscale";
  if (s.screenSize > 0) return "screen_size";
  return nullptr;
}

}  // namespace

std::optional<PixelPreprocessing> pixelPreprocessingOf(const ParamSet& sceneParams) {
  // All keys or none: a scene declares the whole group through PixelPreprocessing::describe.
  if (!sceneParams.has("frame_skip") || !sceneParams.has("screen_size") || !sceneParams.has("clip_reward_sign"))
    return std::nullopt;
  return configFrom<PixelPreprocessing>(sceneParams);
}

std::unique_ptr<Env> applyPixelPreprocessing(std::unique_ptr<Env> scene, const PixelPreprocessing& s) {
  // Frame-level wrappers, innermost first, on the scene's frames.
  if (const char* key = firstFrameKey(s)) {
    auto* pixelScene = dynamic_cast<PixelEnv*>(scene.get());
    if (!pixelScene) throw InputError({.key = key}, "the scene renders no frames, so this must keep its neutral value");
    std::unique_ptr<PixelEnv> frames(pixelScene);
    static_cast<void>(scene.release());
    if (s.repeatActionProbability > 0.0)
      frames = std::make_unique<StickyActionEnv>(std::move(frames), s.repeatActionProbability);
    if (s.noopMax > 0) frames = std::make_unique<NoopResetEnv>(std::move(frames), s.noopMax);
    if (s.frameSkip > 1) frames = std::make_unique<MaxAndSkipEnv>(std::move(frames), s.frameSkip);
    if (s.grayscale) frames = std::make_unique<GrayscaleEnv>(std::move(frames));
    if (s.screenSize > 0) frames = std::make_unique<AreaResizeEnv>(std::move(frames), s.screenSize, s.screenSize);
    scene = std::move(frames);
  }
  // Observation-level wrappers, usable on any env.
  if (s.clipRewardSign) scene = std::make_unique<ClipRewardEnv>(std::move(scene));
  if (s.frameStack > 1) scene = std::make_unique<FrameStackEnv>(std::move(scene), s.frameStack);
  return scene;
}

}  // namespace dojo::core
