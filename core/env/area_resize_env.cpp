// Exact area averaging. Along one axis with n inputs and m outputs, put both on a grid of n·m units:
// input i covers [i·m, (i+1)·m), output j covers [j·n, (j+1)·n). The overlap of the two intervals, an
// integer, is input i's weight in output j; the weights of an output sum to n. In two dimensions the
// weight of an input pixel is the product of its row and column overlaps, and the sum of the weighted
// inputs divided by (rows_in · columns_in) is the area mean. Rows are combined first (contiguous, so the
// compiler vectorizes it), then columns.
#include "core/env/area_resize_env.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dojo::core {

AreaResizer::Axis AreaResizer::makeAxis(int inputs, int outputs) {
  Axis axis;
  axis.begin.reserve(static_cast<std::size_t>(outputs) + 1);
  const auto n = static_cast<long long>(inputs), m = static_cast<long long>(outputs);
  for (long long j = 0; j < m; ++j) {
    axis.begin.push_back(static_cast<int>(axis.taps.size()));
    // Inputs whose interval meets [j·n, (j+1)·n).
    const long long lo = j * n, hi = (j + 1) * n;
    for (long long i = lo / m; i < n && i * m < hi; ++i) {
      const long long overlap = std::min(hi, (i + 1) * m) - std::max(lo, i * m);
      if (overlap > 0) axis.taps.push_back({static_cast<int>(i), static_cast<std::uint32_t>(overlap)});
    }
  }
  axis.begin.push_back(static_cast<int>(axis.taps.size()));
  return axis;
}

AreaResizer::AreaResizer(FrameShape from, int toHeight, int toWidth)
    : m_from(from), m_to{toHeight, toWidth, from.channels} {
  if (from.height < 1 || from.width < 1 || from.channels < 1 || toHeight < 1 || toWidth < 1)
    throw std::invalid_argument("AreaResizer: empty size " + std::to_string(toHeight) + "x" + std::to_string(toWidth));
  m_rows = makeAxis(from.height, toHeight);
  m_columns = makeAxis(from.width, toWidth);
  m_total = static_cast<std::uint64_t>(from.height) * static_cast<std::uint64_t>(from.width);
  // The largest weighted sum is 255 · total; it must fit the 64-bit accumulator (always) and the
  // 32-bit row sums (255 · height).
  if (255ull * static_cast<std::uint64_t>(from.height) > UINT32_MAX)
    throw std::invalid_argument("AreaResizer: too tall");
  m_rowSum.resize(static_cast<std::size_t>(from.width) * static_cast<std::size_t>(from.channels));
}

void AreaResizer::resize(const std::uint8_t* in, std::uint8_t* out) {
  const std::size_t rowBytes = m_rowSum.size();
  const int channels = m_from.channels;
  const std::uint64_t half = m_total / 2;
  for (int y = 0; y < m_to.height; ++y) {
    // The output row's input rows, weighted by their vertical overlap.
    std::fill(m_rowSum.begin(), m_rowSum.end(), 0u);
    for (int t = m_rows.begin[static_cast<std::size_t>(y)]; t < m_rows.begin[static_cast<std::size_t>(y) + 1]; ++t) {
      const Tap tap = m_rows.taps[static_cast<std::size_t>(t)];
      const std::uint8_t* row = in + static_cast<std::size_t>(tap.index) * rowBytes;
      for (std::size_t k = 0; k < rowBytes; ++k) m_rowSum[k] += tap.weight * row[k];
    }
    // Then each output pixel's input columns, weighted by their horizontal overlap; exact mean, rounded half up.
    std::uint8_t* outRow = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(m_to.width * channels);
    for (int x = 0; x < m_to.width; ++x) {
      const int first = m_columns.begin[static_cast<std::size_t>(x)];
      const int last = m_columns.begin[static_cast<std::size_t>(x) + 1];
      for (int c = 0; c < channels; ++c) {
        std::uint64_t sum = 0;
        for (int t = first; t < last; ++t) {
          const Tap tap = m_columns.taps[static_cast<std::size_t>(t)];
          sum += static_cast<std::uint64_t>(tap.weight) *
                 m_rowSum[static_cast<std::size_t>(tap.index) * static_cast<std::size_t>(channels) +
                          static_cast<std::size_t>(c)];
        }
        outRow[x * channels + c] = static_cast<std::uint8_t>((sum + half) / m_total);
      }
    }
  }
}

AreaResizeEnv::AreaResizeEnv(std::unique_ptr<PixelEnv> inner, int height, int width)
    : PixelWrapper(std::move(inner), FrameShape{height, width, frameShapeOf(inner).channels}),
      m_resizer(m_inner->frameShape(), height, width) {
  m_resized.resize(frameShape().size());
}

void AreaResizeEnv::resetFrame(std::optional<std::uint64_t> seed) {
  passWeights();
  m_inner->resetFrame(seed);
}

void AreaResizeEnv::stepFrame(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  m_inner->stepFrame(action, out);
}

const std::uint8_t* AreaResizeEnv::frame() {
  m_resizer.resize(m_inner->frame(), m_resized.data());
  return m_resized.data();
}

}  // namespace dojo::core
