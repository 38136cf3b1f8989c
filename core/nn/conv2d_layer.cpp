// 2-D convolution by im2col (Chellapilla, Puri & Simard 2006, "High Performance Convolutional Neural
// Networks for Document Processing").
//   1. For each sample, gather every kernel window into a positions × patch matrix (zeros outside the
//      image), so the convolution is one GEMM: Y (positions × outChannels) = patches · Wᵀ + b.
//   2. A column-major positions × outChannels block is exactly the channel-major output sample, so the GEMM
//      writes straight into the output column.
//   3. Backward per sample: dW += dYᵀ · patches, db += column sums of dY, dPatches = dY · W, then scatter-add
//      dPatches back onto the input pixels (col2im).
//   4. Buffers are resized only when the batch size changes; the GEMMs use noalias.
#include "core/nn/conv2d_layer.h"

#include <stdexcept>

#include "core/nn/initializers.h"

namespace dojo::nn {

Conv2dLayer::Conv2dLayer(const Conv2dShape& shape) : m_shape(shape) {
  const Conv2dShape& s = shape;
  if (s.inChannels <= 0 || s.inHeight <= 0 || s.inWidth <= 0 || s.outChannels <= 0 || s.kernel <= 0 || s.stride <= 0 ||
      s.padding < 0)
    throw std::invalid_argument("Conv2dLayer: sizes must be positive and padding non-negative");
  if (s.inHeight + 2 * s.padding < s.kernel || s.inWidth + 2 * s.padding < s.kernel)
    throw std::invalid_argument("Conv2dLayer: kernel larger than the padded image");
}

int Conv2dLayer::parameterCount() const { return m_shape.outChannels * m_shape.patchSize() + m_shape.outChannels; }

void Conv2dLayer::bindParameters(float* values, float* gradients) {
  const int weightCount = m_shape.outChannels * m_shape.patchSize();
  new (&m_weight) Eigen::Map<Matrix>(values, m_shape.outChannels, m_shape.patchSize());
  new (&m_bias) Eigen::Map<Vector>(values + weightCount, m_shape.outChannels);
  new (&m_weightGradient) Eigen::Map<Matrix>(gradients, m_shape.outChannels, m_shape.patchSize());
  new (&m_biasGradient) Eigen::Map<Vector>(gradients + weightCount, m_shape.outChannels);
}

void Conv2dLayer::initialize(core::Rng& rng, Init scheme, float gain) {
  const int area = m_shape.kernel * m_shape.kernel;
  initializeAffine(m_weight, m_bias, m_shape.inChannels * area, m_shape.outChannels * area, scheme, gain, rng);
}

void Conv2dLayer::gatherPatches(const float* image, float* patches) const {
  // patches(position, (c·k + ky)·k + kx) = image(c, oy·stride − pad + ky, ox·stride − pad + kx), or 0 outside.
  const Conv2dShape& s = m_shape;
  const int outH = s.outHeight(), outW = s.outWidth(), positions = outH * outW;
  for (int c = 0; c < s.inChannels; ++c)
    for (int ky = 0; ky < s.kernel; ++ky)
      for (int kx = 0; kx < s.kernel; ++kx) {
        float* column = patches + static_cast<std::ptrdiff_t>((c * s.kernel + ky) * s.kernel + kx) * positions;
        const float* plane = image + static_cast<std::ptrdiff_t>(c) * s.inHeight * s.inWidth;
        for (int oy = 0; oy < outH; ++oy) {
          const int y = oy * s.stride - s.padding + ky;
          for (int ox = 0; ox < outW; ++ox) {
            const int x = ox * s.stride - s.padding + kx;
            const bool inside = y >= 0 && y < s.inHeight && x >= 0 && x < s.inWidth;
            column[oy * outW + ox] = inside ? plane[y * s.inWidth + x] : 0.0f;
          }
        }
      }
}

void Conv2dLayer::scatterPatches(const float* patches, float* image) const {
  // The adjoint of gatherPatches: every patch entry adds onto the pixel it was read from.
  const Conv2dShape& s = m_shape;
  const int outH = s.outHeight(), outW = s.outWidth(), positions = outH * outW;
  for (int c = 0; c < s.inChannels; ++c)
    for (int ky = 0; ky < s.kernel; ++ky)
      for (int kx = 0; kx < s.kernel; ++kx) {
        const float* column = patches + static_cast<std::ptrdiff_t>((c * s.kernel + ky) * s.kernel + kx) * positions;
        float* plane = image + static_cast<std::ptrdiff_t>(c) * s.inHeight * s.inWidth;
        for (int oy = 0; oy < outH; ++oy) {
          const int y = oy * s.stride - s.padding + ky;
          if (y < 0 || y >= s.inHeight) continue;
          for (int ox = 0; ox < outW; ++ox) {
            const int x = ox * s.stride - s.padding + kx;
            if (x >= 0 && x < s.inWidth) plane[y * s.inWidth + x] += column[oy * outW + ox];
          }
        }
      }
}

const Matrix& Conv2dLayer::forward(const Matrix& input, bool) {
  const Eigen::Index batch = input.cols();
  const int positions = m_shape.outHeight() * m_shape.outWidth();
  const int patch = m_shape.patchSize();
  m_patches.resize(positions, static_cast<Eigen::Index>(patch) * batch);
  m_output.resize(outputSize(), batch);

  for (Eigen::Index b = 0; b < batch; ++b) {
    // im2col, then Y = patches · Wᵀ + b written straight into the output column.
    float* patches = m_patches.data() + b * patch * positions;
    gatherPatches(input.col(b).data(), patches);
    Eigen::Map<const Matrix> windows(patches, positions, patch);
    Eigen::Map<Matrix> y(m_output.col(b).data(), positions, m_shape.outChannels);
    y.noalias() = windows * m_weight.transpose();
    y.rowwise() += m_bias.transpose();
  }
  return m_output;
}

const Matrix& Conv2dLayer::backward(const Matrix& gradOutput) {
  const Eigen::Index batch = gradOutput.cols();
  const int positions = m_shape.outHeight() * m_shape.outWidth();
  const int patch = m_shape.patchSize();
  m_patchGradient.resize(positions, patch);
  m_gradInput.resize(inputSize(), batch);
  m_gradInput.setZero();

  for (Eigen::Index b = 0; b < batch; ++b) {
    // Parameter gradients from this sample's windows.
    Eigen::Map<const Matrix> windows(m_patches.data() + b * patch * positions, positions, patch);
    Eigen::Map<const Matrix> dy(gradOutput.col(b).data(), positions, m_shape.outChannels);
    m_weightGradient.noalias() += dy.transpose() * windows;
    m_biasGradient.noalias() += dy.colwise().sum().transpose();
    // Window gradients, scattered back onto the input pixels.
    m_patchGradient.noalias() = dy * m_weight;
    scatterPatches(m_patchGradient.data(), m_gradInput.col(b).data());
  }
  return m_gradInput;
}

void Conv2dLayer::saveState(core::BinaryWriter& out) const {
  const Conv2dShape& s = m_shape;
  for (int value : {s.inChannels, s.inHeight, s.inWidth, s.outChannels, s.kernel, s.stride, s.padding})
    out.write<std::int32_t>(value);
}

void Conv2dLayer::loadState(core::BinaryReader& in) {
  const Conv2dShape& s = m_shape;
  const char* names[] = {"input channels", "input height", "input width", "output channels",
                         "kernel",         "stride",       "padding"};
  const int expected[] = {s.inChannels, s.inHeight, s.inWidth, s.outChannels, s.kernel, s.stride, s.padding};
  for (int i = 0; i < 7; ++i) {
    const auto value = in.read<std::int32_t>();
    if (value != expected[i])
      throw core::InputError({in.source()}, std::string("network architecture mismatch: conv2d ") + names[i] + " is " +
                                                std::to_string(value) + " in the file, " + std::to_string(expected[i]) +
                                                " here");
  }
}

std::unique_ptr<Layer> Conv2dLayer::cloneShape() const { return std::make_unique<Conv2dLayer>(m_shape); }

}  // namespace dojo::nn
