#pragma once
// Grayscale frames: ITU-R BT.601 luma, computed as OpenCV's COLOR_RGB2GRAY does for 8-bit images.

#include <memory>
#include <vector>

#include "core/env/pixel_env.h"

namespace dojo::core {

/// Y = 0.299 R + 0.587 G + 0.114 B in OpenCV's 14-bit fixed point (coefficients 4899, 9617, 1868,
/// rounded): the grey levels DeepMind's preprocessing gets from cv2.cvtColor.
std::uint8_t lumaOf(std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// Writes the luma of `pixels` RGB pixels (3 bytes each) into `out` (1 byte each).
void rgbToGray(const std::uint8_t* rgb, std::uint8_t* out, std::size_t pixels);

/// Turns an RGB PixelEnv into a one-channel one; everything else is the wrapped env's.
class GrayscaleEnv final : public PixelWrapper {
 public:
  /// Wraps `inner` (not null), whose frames must have 3 channels (else InputError on key `grayscale`).
  explicit GrayscaleEnv(std::unique_ptr<PixelEnv> inner);

  void resetFrame(std::optional<std::uint64_t> seed) override;
  void stepFrame(const Eigen::VectorXf& action, StepResult& out) override;
  /// The wrapped env's current frame in grey.
  const std::uint8_t* frame() override;

  std::string snapshot() const override { return m_inner->snapshot(); }
  void restore(const std::string& snapshot) override { m_inner->restore(snapshot); }

 private:
  std::vector<std::uint8_t> m_gray;
};

}  // namespace dojo::core
