// Nearest 2× upsampling: forward copies each pixel into its 2 × 2 output block, backward adds the
// block's four gradients back onto the pixel. Buffers are resized only when the batch size changes.
#include "core/nn/upsample_layer.h"

#include <stdexcept>

#include "core/base/input_error.h"

namespace dojo::nn {

Upsample2xLayer::Upsample2xLayer(int channels, int height, int width)
    : m_channels(channels), m_height(height), m_width(width) {
  if (channels <= 0 || height <= 0 || width <= 0)
    throw std::invalid_argument("Upsample2xLayer: channels, height and width must be positive");
}

const Matrix& Upsample2xLayer::forward(const Matrix& input, bool) {
  const int outW = 2 * m_width, plane = m_height * m_width;
  m_output.resize(outputSize(), input.cols());
  for (Eigen::Index b = 0; b < input.cols(); ++b) {
    const float* in = input.col(b).data();
    float* out = m_output.col(b).data();
    for (int c = 0; c < m_channels; ++c)
      for (int y = 0; y < m_height; ++y) {
        // One input row fills two output rows.
        const float* row = in + c * plane + y * m_width;
        float* top = out + static_cast<std::ptrdiff_t>(c) * 4 * plane + 2 * y * outW;
        float* bottom = top + outW;
        for (int x = 0; x < m_width; ++x) top[2 * x] = top[2 * x + 1] = bottom[2 * x] = bottom[2 * x + 1] = row[x];
      }
  }
  return m_output;
}

const Matrix& Upsample2xLayer::backward(const Matrix& gradOutput) {
  const int outW = 2 * m_width, plane = m_height * m_width;
  m_gradInput.resize(inputSize(), gradOutput.cols());
  for (Eigen::Index b = 0; b < gradOutput.cols(); ++b) {
    const float* g = gradOutput.col(b).data();
    float* out = m_gradInput.col(b).data();
    for (int c = 0; c < m_channels; ++c)
      for (int y = 0; y < m_height; ++y) {
        const float* top = g + static_cast<std::ptrdiff_t>(c) * 4 * plane + 2 * y * outW;
        const float* bottom = top + outW;
        float* row = out + c * plane + y * m_width;
        for (int x = 0; x < m_width; ++x) row[x] = top[2 * x] + top[2 * x + 1] + bottom[2 * x] + bottom[2 * x + 1];
      }
  }
  return m_gradInput;
}

void Upsample2xLayer::saveState(core::BinaryWriter& out) const {
  for (int value : {m_channels, m_height, m_width}) out.write<std::int32_t>(value);
}

void Upsample2xLayer::loadState(core::BinaryReader& in) {
  // Equal sizes with another geometry would reshape the image silently: refuse it.
  const char* names[] = {"channels", "height", "width"};
  const int expected[] = {m_channels, m_height, m_width};
  for (int i = 0; i < 3; ++i) {
    const auto value = in.read<std::int32_t>();
    if (value != expected[i])
      throw core::InputError({in.source()}, std::string("network architecture mismatch: upsample2x ") + names[i] +
                                                " is " + std::to_string(value) + " in the file, " +
                                                std::to_string(expected[i]) + " here");
  }
}

std::unique_ptr<Layer> Upsample2xLayer::cloneShape() const {
  return std::make_unique<Upsample2xLayer>(m_channels, m_height, m_width);
}

}  // namespace dojo::nn
