#pragma once
// Sticky actions (Machado et al. 2018, ALE's repeat_action_probability): each frame may repeat the last action.

#include <memory>

#include "core/base/rng.h"
#include "core/env/pixel_env.h"

namespace dojo::core {

/// On every frame, with probability p the previous frame's action is used instead of the one given
/// (the first frame of an episode repeats NOOP, the all-zero action). The draw comes from the
/// wrapper's own stream, re-seeded from the reset seed. Wrap the scene directly: ALE applies it per
/// emulator frame, below frame skipping.
class StickyActionEnv final : public PixelWrapper {
 public:
  /// Wraps `inner` (not null); `probability` in [0, 1].
  StickyActionEnv(std::unique_ptr<PixelEnv> inner, double probability);

  void resetFrame(std::optional<std::uint64_t> seed) override;
  void stepFrame(const Eigen::VectorXf& action, StepResult& out) override;
  const std::uint8_t* frame() override { return m_inner->frame(); }

  /// The stream, the last action and the wrapped env's snapshot.
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// The action the wrapped env received on the last frame.
  const Eigen::VectorXf& lastAction() const { return m_lastAction; }

 private:
  double m_probability;
  Rng m_rng;
  Eigen::VectorXf m_lastAction;
};

}  // namespace dojo::core
