#pragma once
// `robodojo autoencoder collect`: images a uniformly random agent sees in any scene, from its
// cameras (Env::cameraFrames, depth) or from its image observation.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/env/env.h"
#include "core/train/image_dataset.h"

namespace dojo::core {

/// What to collect and how.
struct ImageCollectOptions {
  /// Training and test images to keep (train ≥ 1, test ≥ 0).
  int trainImages = 18000;
  int testImages = 2000;
  /// Seed of the random agent and of the env resets.
  std::uint64_t seed = 1;
  /// Camera whose depth is taken (empty: the first camera); ignored for image observations.
  std::string camera;
  /// Image observations {C, H, W}: the channel taken.
  int channel = 0;
  /// Every image is multiplied by this factor (1/255 for 8-bit frames).
  float scale = 1.0f;
  /// Camera depth only: drawables whose name is listed here (or starts with "<entry>/", a robot's
  /// links) are set to depth 0, as the spec's masked depth blanks floor, gripper, table and tray.
  std::vector<std::string> blanked;
  /// Keep one image every this many env steps (≥ 1); resets always give one.
  int every = 1;
};

/// Called after every kept image with (images so far, images wanted).
using ImageCollectProgress = std::function<void(int done, int total)>;

/// Runs a uniformly random policy in `trainEnv` until options.trainImages images are kept, then in
/// `testEnv` (the scene with the test settings, e.g. test objects) for options.testImages, and returns
/// them as a dataset (source describes `sceneText`). Episodes end by termination or truncation and
/// are reset. Throws InputError for bad options or a scene with neither cameras nor an image
/// observation (key "--scene", "--camera", "--channel" or "--blank").
ImageDataset collectImages(Env& trainEnv, Env& testEnv, const ImageCollectOptions& options,
                           const std::string& sceneText, const ImageCollectProgress& progress = {});

/// A uniformly random action of `space` (Box: U[low, high], unbounded sides as [−1, 1]; Discrete and
/// MultiDiscrete: uniform indices).
void randomAction(const Space& space, Rng& rng, Eigen::VectorXf& action);

}  // namespace dojo::core
