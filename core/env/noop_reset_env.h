#pragma once
// No-op reset (Mnih et al. 2015; SB3's NoopResetEnv): each episode starts after a random number of NOOP frames.

#include <memory>

#include "core/base/rng.h"
#include "core/env/pixel_env.h"

namespace dojo::core {

/// After the wrapped env's reset, steps it with NOOP (the all-zero action) a number of frames drawn
/// uniformly from 1..noopMax, from the wrapper's own stream (re-seeded from the reset seed). When an
/// episode ends during the no-ops, the wrapped env is reset again and the no-ops continue.
class NoopResetEnv final : public PixelWrapper {
 public:
  /// Wraps `inner` (not null); `noopMax` ≥ 1.
  NoopResetEnv(std::unique_ptr<PixelEnv> inner, int noopMax);

  void resetFrame(std::optional<std::uint64_t> seed) override;
  void stepFrame(const Eigen::VectorXf& action, StepResult& out) override;
  const std::uint8_t* frame() override { return m_inner->frame(); }

  /// The stream and the wrapped env's snapshot.
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// The number of NOOP frames the last reset played.
  int lastNoops() const { return m_lastNoops; }

 private:
  int m_noopMax;
  int m_lastNoops = 0;
  Rng m_rng;
  Eigen::VectorXf m_noop;
  StepResult m_scratch;
};

}  // namespace dojo::core
