#pragma once
// Camera images as observation tensors (gripper-spec §2): C × H × W floats, row-major like
// core::Space image boxes — depth in metres, optionally after RGB in 0..255, with chosen drawables
// blanked out of the depth (the seed's masked depth for its autoencoder).

#include <cstdint>
#include <vector>

#include "core/sim/camera_rasterizer.h"

namespace dojo::sim {

/// Which channels an observation holds.
enum class CameraObservation {
  Depth,  ///< 1 channel: depth, m
  Rgbd    ///< 4 channels: R, G, B in [0, 255], then depth, m
};

/// The number of channels of an observation kind (1 or 4).
int cameraObservationChannels(CameraObservation kind);

/// Writes `image` into `out` (channels × height × width floats, channel-major). Pixels whose mask id
/// `i` has `blanked[i] != 0` get depth 0 (and keep their colour); an empty `blanked` blanks nothing.
/// Rgbd needs an image rendered with RGB (throws std::invalid_argument otherwise).
void writeCameraObservation(const CameraImage& image, CameraObservation kind, const std::vector<std::uint8_t>& blanked,
                            float* out);

}  // namespace dojo::sim
