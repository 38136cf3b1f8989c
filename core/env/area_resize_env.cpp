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
  const Axis columns = makeAxis(from.width, toWidth);
  m_total = static_cast<std::uint64_t>(from.height) * static_cast<std::uint64_t>(from.width);
  // Row sums reach 255 · height and output sums 255 · total: both must fit 32 bits.
  if (255ull * m_total > UINT32_MAX) throw std::invalid_argument("AreaResizer: frame too large");
  m_rowSum.resize(static_cast<std::size_t>(from.width) * static_cast<std::size_t>(from.channels));

  // The column taps as fixed-size planes over the output row's elements (pixel × channel), padded with
  // zero weights, so the horizontal pass is one branch-free loop per tap.
  m_columnTaps = 0;
  for (int x = 0; x < toWidth; ++x)
    m_columnTaps = std::max(
        m_columnTaps, columns.begin[static_cast<std::size_t>(x) + 1] - columns.begin[static_cast<std::size_t>(x)]);
  const std::size_t elements = static_cast<std::size_t>(toWidth) * static_cast<std::size_t>(from.channels);
  m_columnSource.assign(elements * static_cast<std::size_t>(m_columnTaps), 0);
  m_columnWeight.assign(elements * static_cast<std::size_t>(m_columnTaps), 0u);
  for (int x = 0; x < toWidth; ++x)
    for (int c = 0; c < from.channels; ++c) {
      const std::size_t e =
          static_cast<std::size_t>(x) * static_cast<std::size_t>(from.channels) + static_cast<std::size_t>(c);
      for (int t = columns.begin[static_cast<std::size_t>(x)], k = 0;
           t < columns.begin[static_cast<std::size_t>(x) + 1]; ++t, ++k) {
        const Tap tap = columns.taps[static_cast<std::size_t>(t)];
        m_columnSource[static_cast<std::size_t>(k) * elements + e] = tap.index * from.channels + c;
        m_columnWeight[static_cast<std::size_t>(k) * elements + e] = tap.weight;
      }
    }
  m_columnSum.resize(elements);
}

void AreaResizer::resize(const std::uint8_t* in, std::uint8_t* out) {
  const std::size_t rowBytes = m_rowSum.size();
  const std::size_t elements = m_columnSum.size();
  // The exact mean rounded half up is floor((sum + total/2) / total); adding 0.5 keeps the quotient at least
  // 0.5/total away from an integer, so the double product floors to the exact result.
  const std::uint64_t half = m_total / 2;  // floor on purpose: the rounding offset of the integer mean
  const double offset = static_cast<double>(half) + 0.5;
  const double inverse = 1.0 / static_cast<double>(m_total);
  // The buffers never overlap; saying so lets the compiler vectorize the loops below.
  std::uint32_t* __restrict rowSum = m_rowSum.data();
  std::uint32_t* __restrict columnSum = m_columnSum.data();
  for (int y = 0; y < m_to.height; ++y) {
    // The output row's input rows, weighted by their vertical overlap.
    std::fill(m_rowSum.begin(), m_rowSum.end(), 0u);
    for (int t = m_rows.begin[static_cast<std::size_t>(y)]; t < m_rows.begin[static_cast<std::size_t>(y) + 1]; ++t) {
      const Tap tap = m_rows.taps[static_cast<std::size_t>(t)];
      const std::uint8_t* __restrict row = in + static_cast<std::size_t>(tap.index) * rowBytes;
      for (std::size_t k = 0; k < rowBytes; ++k) rowSum[k] += tap.weight * row[k];
    }
    // Then each output element's input columns, weighted by their horizontal overlap.
    std::fill(m_columnSum.begin(), m_columnSum.end(), 0u);
    for (int k = 0; k < m_columnTaps; ++k) {
      const int* __restrict source = m_columnSource.data() + static_cast<std::size_t>(k) * elements;
      const std::uint32_t* __restrict weight = m_columnWeight.data() + static_cast<std::size_t>(k) * elements;
      for (std::size_t e = 0; e < elements; ++e) columnSum[e] += weight[e] * rowSum[source[e]];
    }
    std::uint8_t* __restrict outRow = out + static_cast<std::size_t>(y) * elements;
    for (std::size_t e = 0; e < elements; ++e)
      outRow[e] = static_cast<std::uint8_t>((static_cast<double>(columnSum[e]) + offset) * inverse);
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
