#pragma once
// Per-episode randomization of a camera: jittered intrinsics and a perturbed extrinsic, drawn
// uniformly within the CameraConfig's ranges from a seeded core::Rng.

#include "core/base/rng.h"
#include "core/sim/camera_config.h"

namespace dojo::sim {

/// Draws one episode's camera: fx, fy uniform in ±focal_jitter, cx, cy uniform in ±principal_jitter
/// (clamped to the image), the origin shifted by a uniform length in [0, translation_jitter] along a
/// uniformly random direction, and the orientation turned by a uniform angle in [0, rotation_jitter]
/// about a uniformly random axis (both in the mount's frame). Same config and generator state, same
/// sample, and the same sequence of draws whatever the ranges (a zero range still draws).
CameraSample randomizeCamera(const CameraConfig& config, core::Rng& rng);

}  // namespace dojo::sim
