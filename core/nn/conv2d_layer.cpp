// 2-D convolution by im2col (Chellapilla, Puri & Simard 2006, "High Performance Convolutional Neural
// Networks for Document Processing"), batched over the minibatch:
//   1. Every kernel window of every sample becomes one row of P ((positions · batch) × patch, row
//      b·positions + p; zeros outside the image), so the whole layer is one GEMM: Y = P · Wᵀ.
//   2. Y's rows are reordered into the channel-major output columns, adding the bias on the way.
//   3. Backward: the output gradient is reordered into the same row layout G; dW += Gᵀ · P (one GEMM over
//      all positions of all samples), db += Σ G, dP = G · W, then col2im adds dP back onto the pixels.
//   4. With a WorkerPool of n threads the batch is cut into n contiguous shares; each share runs steps 1–3
//      on its own rows, its weight gradient lands in its own block, and the blocks are added in share
//      order afterwards, so a fixed n always gives the same bits.
//   5. Buffers are resized only when the batch size changes; the GEMMs use noalias, so steady-state calls
//      allocate nothing.
#include "core/nn/conv2d_layer.h"

#include <stdexcept>

#include "core/nn/initializers.h"
#include "core/nn/worker_pool.h"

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

void Conv2dLayer::gatherPatches(const float* image, float* patches, Eigen::Index stride) const {
  // patches(position, (c·k + ky)·k + kx) = image(c, oy·stride − pad + ky, ox·stride − pad + kx), or 0 outside.
  const Conv2dShape& s = m_shape;
  const int outH = s.outHeight(), outW = s.outWidth();
  for (int c = 0; c < s.inChannels; ++c)
    for (int ky = 0; ky < s.kernel; ++ky)
      for (int kx = 0; kx < s.kernel; ++kx) {
        float* column = patches + static_cast<std::ptrdiff_t>((c * s.kernel + ky) * s.kernel + kx) * stride;
        const float* plane = image + static_cast<std::ptrdiff_t>(c) * s.inHeight * s.inWidth;
        if (s.padding == 0) {
          // Valid convolution: every window lies inside, so rows are plain strided copies.
          for (int oy = 0; oy < outH; ++oy) {
            const float* source = plane + (oy * s.stride + ky) * s.inWidth + kx;
            float* target = column + oy * outW;
            for (int ox = 0; ox < outW; ++ox) target[ox] = source[ox * s.stride];
          }
          continue;
        }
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

void Conv2dLayer::scatterPatches(const float* patches, Eigen::Index stride, float* image) const {
  // The adjoint of gatherPatches: every patch entry adds onto the pixel it was read from.
  const Conv2dShape& s = m_shape;
  const int outH = s.outHeight(), outW = s.outWidth();
  for (int c = 0; c < s.inChannels; ++c)
    for (int ky = 0; ky < s.kernel; ++ky)
      for (int kx = 0; kx < s.kernel; ++kx) {
        const float* column = patches + static_cast<std::ptrdiff_t>((c * s.kernel + ky) * s.kernel + kx) * stride;
        float* plane = image + static_cast<std::ptrdiff_t>(c) * s.inHeight * s.inWidth;
        if (s.padding == 0) {
          for (int oy = 0; oy < outH; ++oy) {
            float* target = plane + (oy * s.stride + ky) * s.inWidth + kx;
            const float* source = column + oy * outW;
            for (int ox = 0; ox < outW; ++ox) target[ox * s.stride] += source[ox];
          }
          continue;
        }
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
  const Eigen::Index rows = static_cast<Eigen::Index>(m_shape.outHeight()) * m_shape.outWidth() * batch;
  m_patches.resize(rows, m_shape.patchSize());
  m_rowOutput.resize(rows, m_shape.outChannels);
  m_output.resize(outputSize(), batch);
  if (!m_workers || m_workers->size() == 1 || batch < 2) {
    forwardShare(input, 0, batch);
  } else {
    const int shares = m_workers->size();
    m_workers->run([&](int share) {
      const auto [begin, end] = shareOf(batch, shares, share);
      if (begin < end) forwardShare(input, begin, end);
    });
  }
  return m_output;
}

void Conv2dLayer::forwardShare(const Matrix& input, Eigen::Index begin, Eigen::Index end) {
  // im2col of the share's samples, one GEMM over their rows, then the reorder into NCHW columns.
  const Eigen::Index positions = static_cast<Eigen::Index>(m_shape.outHeight()) * m_shape.outWidth();
  const Eigen::Index stride = m_patches.rows();
  for (Eigen::Index b = begin; b < end; ++b)
    gatherPatches(input.col(b).data(), m_patches.data() + b * positions, stride);
  const Eigen::Index first = begin * positions, count = (end - begin) * positions;
  m_rowOutput.middleRows(first, count).noalias() = m_patches.middleRows(first, count) * m_weight.transpose();
  for (Eigen::Index b = begin; b < end; ++b) {
    Eigen::Map<Matrix> y(m_output.col(b).data(), positions, m_shape.outChannels);
    y = m_rowOutput.middleRows(b * positions, positions);
    y.rowwise() += m_bias.transpose();
  }
}

const Matrix& Conv2dLayer::backward(const Matrix& gradOutput) {
  const Eigen::Index batch = gradOutput.cols();
  const Eigen::Index positions = static_cast<Eigen::Index>(m_shape.outHeight()) * m_shape.outWidth();
  const int patch = m_shape.patchSize();
  const int shares = (!m_workers || batch < 2) ? 1 : m_workers->size();
  m_rowGradient.resize(positions * batch, m_shape.outChannels);
  if (m_inputGradientNeeded) {
    m_patchGradient.resize(positions * batch, patch);
    m_gradInput.resize(inputSize(), batch);
  } else {
    m_gradInput.resize(0, batch);
  }
  m_shareGradients.resize(m_shape.outChannels, static_cast<Eigen::Index>(patch) * (shares - 1));
  if (shares == 1) {
    backwardShare(gradOutput, 0, batch, 0);
  } else {
    m_workers->run([&](int share) {
      const auto [begin, end] = shareOf(batch, shares, share);
      if (share > 0) m_shareGradients.middleCols(static_cast<Eigen::Index>(patch) * (share - 1), patch).setZero();
      if (begin < end) backwardShare(gradOutput, begin, end, share);
    });
    // The other shares' weight gradients, added in share order.
    for (int share = 1; share < shares; ++share)
      m_weightGradient += m_shareGradients.middleCols(static_cast<Eigen::Index>(patch) * (share - 1), patch);
  }
  // The bias gradient: Σ over every position of every sample, per channel.
  m_biasGradient.noalias() += m_rowGradient.colwise().sum().transpose();
  return m_gradInput;
}

void Conv2dLayer::backwardShare(const Matrix& gradOutput, Eigen::Index begin, Eigen::Index end, int share) {
  const Eigen::Index positions = static_cast<Eigen::Index>(m_shape.outHeight()) * m_shape.outWidth();
  const int patch = m_shape.patchSize();
  // The output gradient in row layout.
  for (Eigen::Index b = begin; b < end; ++b)
    m_rowGradient.middleRows(b * positions, positions) =
        Eigen::Map<const Matrix>(gradOutput.col(b).data(), positions, m_shape.outChannels);
  const Eigen::Index first = begin * positions, count = (end - begin) * positions;
  const auto rows = m_rowGradient.middleRows(first, count);
  // Weight gradient: share 0 straight into the gradient vector, the others into their own blocks.
  if (share == 0)
    m_weightGradient.noalias() += rows.transpose() * m_patches.middleRows(first, count);
  else
    m_shareGradients.middleCols(static_cast<Eigen::Index>(patch) * (share - 1), patch).noalias() +=
        rows.transpose() * m_patches.middleRows(first, count);
  if (!m_inputGradientNeeded) return;
  // Window gradients, scattered back onto the input pixels.
  m_patchGradient.middleRows(first, count).noalias() = rows * m_weight;
  const Eigen::Index stride = m_patchGradient.rows();
  for (Eigen::Index b = begin; b < end; ++b) {
    m_gradInput.col(b).setZero();
    scatterPatches(m_patchGradient.data() + b * positions, stride, m_gradInput.col(b).data());
  }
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

std::unique_ptr<Layer> Conv2dLayer::cloneShape() const {
  auto copy = std::make_unique<Conv2dLayer>(m_shape);
  copy->m_inputGradientNeeded = m_inputGradientNeeded;
  return copy;
}

}  // namespace dojo::nn
