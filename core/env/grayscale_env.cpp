#include "core/env/grayscale_env.h"

namespace dojo::core {
namespace {
// OpenCV's RGB → grey coefficients, scaled by 2^14 (they sum to 16384).
constexpr std::uint32_t kRed = 4899, kGreen = 9617, kBlue = 1868;
constexpr int kShift = 14;

FrameShape grayShapeOf(const std::unique_ptr<PixelEnv>& inner) {
  FrameShape shape = frameShapeOf(inner);
  if (shape.channels != 3)
    throw InputError({.key = "grayscale"},
                     "needs RGB frames (3 channels), the frames have " + std::to_string(shape.channels));
  shape.channels = 1;
  return shape;
}
}  // namespace

std::uint8_t lumaOf(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return static_cast<std::uint8_t>((kRed * r + kGreen * g + kBlue * b + (1u << (kShift - 1))) >> kShift);
}

void rgbToGray(const std::uint8_t* rgb, std::uint8_t* out, std::size_t pixels) {
  for (std::size_t i = 0; i < pixels; ++i) out[i] = lumaOf(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
}

GrayscaleEnv::GrayscaleEnv(std::unique_ptr<PixelEnv> inner) : PixelWrapper(std::move(inner), grayShapeOf(inner)) {
  m_gray.resize(frameShape().size());
}

void GrayscaleEnv::resetFrame(std::optional<std::uint64_t> seed) {
  passWeights();
  m_inner->resetFrame(seed);
}

void GrayscaleEnv::stepFrame(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  m_inner->stepFrame(action, out);
}

const std::uint8_t* GrayscaleEnv::frame() {
  rgbToGray(m_inner->frame(), m_gray.data(), m_gray.size());
  return m_gray.data();
}

}  // namespace dojo::core
