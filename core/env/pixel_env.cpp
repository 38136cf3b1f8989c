#include "core/env/pixel_env.h"

#include <stdexcept>
#include <string>

namespace dojo::core {

PixelEnv::PixelEnv(FrameShape shape) : m_frameShape(shape) {
  if (shape.height < 1 || shape.width < 1 || shape.channels < 1)
    throw std::invalid_argument("PixelEnv: frame " + std::to_string(shape.height) + "x" + std::to_string(shape.width) +
                                "x" + std::to_string(shape.channels) + " is empty");
  // Pixel values as floats, planes first.
  const auto n = static_cast<Eigen::Index>(shape.size());
  m_observationSpace = Space::box(Eigen::VectorXf::Zero(n), Eigen::VectorXf::Constant(n, 255.0f),
                                  {shape.channels, shape.height, shape.width});
}

void PixelEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  resetFrame(seed);
  frameToObservation(frame(), m_frameShape, observation);
}

void PixelEnv::step(const Eigen::VectorXf& action, StepResult& out) {
  stepFrame(action, out);
  frameToObservation(frame(), m_frameShape, out.observation);
}

void frameToObservation(const std::uint8_t* frame, const FrameShape& shape, Eigen::VectorXf& observation) {
  observation.resize(static_cast<Eigen::Index>(shape.size()));
  float* out = observation.data();
  const std::size_t pixels = static_cast<std::size_t>(shape.height) * static_cast<std::size_t>(shape.width);
  // One channel: the bytes in order. Several: pixel-interleaved bytes to one plane per channel.
  if (shape.channels == 1) {
    for (std::size_t i = 0; i < pixels; ++i) out[i] = static_cast<float>(frame[i]);
    return;
  }
  const auto channels = static_cast<std::size_t>(shape.channels);
  for (std::size_t c = 0; c < channels; ++c) {
    float* plane = out + c * pixels;
    for (std::size_t i = 0; i < pixels; ++i) plane[i] = static_cast<float>(frame[i * channels + c]);
  }
}

FrameShape frameShapeOf(const std::unique_ptr<PixelEnv>& inner) {
  if (!inner) throw std::invalid_argument("pixel wrapper needs an env to wrap");
  return inner->frameShape();
}

PixelWrapper::PixelWrapper(std::unique_ptr<PixelEnv>&& inner, FrameShape shape)
    : PixelEnv(shape), m_inner(std::move(inner)) {
  if (!m_inner) throw std::invalid_argument("PixelWrapper needs an env to wrap");
  // Start from the wrapped env's weights so rewardWeights() reports the scene's defaults.
  m_rewardWeights = m_inner->rewardWeights();
}

}  // namespace dojo::core
