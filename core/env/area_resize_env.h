#pragma once
// Area resize of 8-bit frames (as OpenCV's INTER_AREA when shrinking) and the wrapper that applies it.

#include <memory>
#include <vector>

#include "core/env/pixel_env.h"

namespace dojo::core {

/// Resizes frames of one shape to another size by exact area averaging: each output pixel is the mean
/// of the input over the output pixel's footprint, partly covered input pixels weighted by the covered
/// fraction. Weights are integer overlaps on a common grid, so the result is the exact mean rounded
/// half up. When shrinking this is what OpenCV's INTER_AREA computes (in floats); when enlarging,
/// OpenCV switches to bilinear interpolation and this stays an area mean (nearest-like).
class AreaResizer {
 public:
  /// From `from` to `toHeight` × `toWidth` (the channel count is kept); every size ≥ 1.
  AreaResizer(FrameShape from, int toHeight, int toWidth);

  /// The input and output shapes.
  const FrameShape& from() const { return m_from; }
  const FrameShape& to() const { return m_to; }
  /// Resizes one frame of from() into `out` (to().size() bytes).
  void resize(const std::uint8_t* in, std::uint8_t* out);

 private:
  // One input index and its integer overlap with an output pixel.
  struct Tap {
    int index;
    std::uint32_t weight;
  };
  // Per output index along one axis: its taps, as a range into `taps`.
  struct Axis {
    std::vector<Tap> taps;
    std::vector<int> begin;  // size outputs + 1
  };
  static Axis makeAxis(int inputs, int outputs);

  FrameShape m_from, m_to;
  Axis m_rows;
  std::uint64_t m_total;                      // product of the two axes' overlap sums
  std::vector<std::uint32_t> m_rowSum;        // one output row, summed over its input rows (width × channels)
  int m_columnTaps = 0;                       // most input columns any output column meets
  std::vector<int> m_columnSource;            // per tap, per output element: its input element in m_rowSum
  std::vector<std::uint32_t> m_columnWeight;  // per tap, per output element: the overlap (0: padding)
  std::vector<std::uint32_t> m_columnSum;     // one output row's weighted sums
};

/// Resizes the frames of a PixelEnv with an AreaResizer; everything else is the wrapped env's.
class AreaResizeEnv final : public PixelWrapper {
 public:
  /// Wraps `inner` (not null); frames become `height` × `width` (each ≥ 1), channels kept.
  AreaResizeEnv(std::unique_ptr<PixelEnv> inner, int height, int width);

  void resetFrame(std::optional<std::uint64_t> seed) override;
  void stepFrame(const Eigen::VectorXf& action, StepResult& out) override;
  /// The wrapped env's current frame, resized.
  const std::uint8_t* frame() override;

  std::string snapshot() const override { return m_inner->snapshot(); }
  void restore(const std::string& snapshot) override { m_inner->restore(snapshot); }

 private:
  AreaResizer m_resizer;
  std::vector<std::uint8_t> m_resized;
};

}  // namespace dojo::core
