#pragma once
// Frame stacking (Mnih et al. 2015; SB3's VecFrameStack): the observation is the last k observations.

#include <memory>

#include "core/env/env_wrapper.h"

namespace dojo::core {

/// The observation is the wrapped env's last `k` observations concatenated along the first axis,
/// oldest first: an image Box {C, H, W} becomes {k·C, H, W}, a vector {n} becomes {k·n}. At reset
/// every slot holds the first observation (as Gymnasium's FrameStackObservation and the OpenAI
/// baselines; SB3 fills zeros instead).
class FrameStackEnv final : public EnvWrapper {
 public:
  /// Wraps `inner` (not null, Box observations); `k` ≥ 1.
  FrameStackEnv(std::unique_ptr<Env> inner, int k);

  const Space& observationSpace() const override { return m_observationSpace; }

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, StepResult& out) override;

  /// The stacked observation and the wrapped env's snapshot.
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Observations per stack.
  int k() const { return m_k; }

 private:
  int m_k;
  Eigen::Index m_frameSize;
  Space m_observationSpace;
  Eigen::VectorXf m_stack;
  Eigen::VectorXf m_newest;
  StepResult m_innerResult;
};

}  // namespace dojo::core
