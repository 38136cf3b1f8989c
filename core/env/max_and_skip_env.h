#pragma once
// Frame skip with max-pooling (Mnih et al. 2015; SB3's MaxAndSkipEnv): one action for k frames, the pixel-wise
// maximum of the last two frames as the frame.

#include <memory>
#include <vector>

#include "core/env/pixel_env.h"

namespace dojo::core {

/// Repeats each action for `skip` frames of the wrapped env: rewards and reward terms are summed, the
/// end flags and success are or-ed, and the frame is the pixel-wise maximum of the last two frames
/// (which removes the flicker of objects drawn on alternate frames). When the episode ends before the
/// last frame, stepping stops there and that frame is the frame. After a reset the frame is the
/// wrapped env's first frame.
class MaxAndSkipEnv final : public PixelWrapper {
 public:
  /// Wraps `inner` (not null); `skip` ≥ 1 frames per step (1: no skipping, no pooling).
  MaxAndSkipEnv(std::unique_ptr<PixelEnv> inner, int skip);

  void resetFrame(std::optional<std::uint64_t> seed) override;
  void stepFrame(const Eigen::VectorXf& action, StepResult& out) override;
  const std::uint8_t* frame() override { return m_pooled.data(); }

  /// The pooled frame and the wrapped env's snapshot.
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Frames per step.
  int skip() const { return m_skip; }

 private:
  int m_skip;
  std::vector<std::uint8_t> m_previous;
  std::vector<std::uint8_t> m_pooled;
  StepResult m_frameResult;
};

/// out[i] = max(a[i], b[i]) for `size` bytes.
void maxPoolFrames(const std::uint8_t* a, const std::uint8_t* b, std::uint8_t* out, std::size_t size);

}  // namespace dojo::core
