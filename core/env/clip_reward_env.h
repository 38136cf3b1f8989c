#pragma once
// Reward sign clipping (Mnih et al. 2015; SB3's ClipRewardEnv): the reward becomes −1, 0 or +1.

#include <memory>

#include "core/env/env_wrapper.h"

namespace dojo::core {

/// The reward is replaced by its sign (0 stays 0); the reward terms stay unclipped, so reward/<term>
/// columns still report the scene's own values (in Pong: the points of each side).
class ClipRewardEnv final : public EnvWrapper {
 public:
  /// Wraps `inner` (not null).
  explicit ClipRewardEnv(std::unique_ptr<Env> inner) : EnvWrapper(std::move(inner)) {}

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, StepResult& out) override;

  std::string snapshot() const override { return m_inner->snapshot(); }
  void restore(const std::string& snapshot) override { m_inner->restore(snapshot); }
};

/// −1, 0 or +1 as `reward` is negative, zero or positive.
double rewardSign(double reward);

}  // namespace dojo::core
