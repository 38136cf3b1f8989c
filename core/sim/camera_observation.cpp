// Camera images as observation tensors: the colour planes first (when asked), then depth, each
// plane row-major; the blanked drawables' depth is set to 0.
#include "core/sim/camera_observation.h"

#include <stdexcept>

namespace dojo::sim {

int cameraObservationChannels(CameraObservation kind) { return kind == CameraObservation::Rgbd ? 4 : 1; }

void writeCameraObservation(const CameraImage& image, CameraObservation kind, const std::vector<std::uint8_t>& blanked,
                            float* out) {
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  // Colour planes, one byte per channel and pixel as a float in [0, 255].
  if (kind == CameraObservation::Rgbd) {
    if (image.rgb.size() != 3 * pixels) throw std::invalid_argument("an RGB-D observation needs an RGB image");
    for (std::size_t ch = 0; ch < 3; ++ch)
      for (std::size_t i = 0; i < pixels; ++i) out[ch * pixels + i] = static_cast<float>(image.rgb[3 * i + ch]);
    out += 3 * pixels;
  }
  // Depth, with the blanked drawables at 0.
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::int32_t id = image.mask[i];
    const bool blank =
        id >= 0 && static_cast<std::size_t>(id) < blanked.size() && blanked[static_cast<std::size_t>(id)];
    out[i] = blank ? 0.0f : image.depth[i];
  }
}

}  // namespace dojo::sim
