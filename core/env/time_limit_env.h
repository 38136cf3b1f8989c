#pragma once
// Gymnasium's TimeLimit wrapper: cuts episodes after a fixed number of steps.

#include <memory>

#include "core/env/env.h"

namespace dojo::core {

/// Decorates an Env so that an episode is truncated on the step that reaches `maxEpisodeSteps`
/// (also when that step terminated it, as Gymnasium); everything else is forwarded to the wrapped env.
class TimeLimitEnv final : public Env {
 public:
  /// Wraps `inner` (not null); `maxEpisodeSteps` ≥ 1 steps per episode.
  TimeLimitEnv(std::unique_ptr<Env> inner, long long maxEpisodeSteps);

  const Space& observationSpace() const override { return m_inner->observationSpace(); }
  const Space& actionSpace() const override { return m_inner->actionSpace(); }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_inner->rewardTerms(); }
  bool definesSuccess() const override { return m_inner->definesSuccess(); }

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, StepResult& out) override;

  /// Forwards to the wrapped env and picks up a changed `max_episode_steps` (if > 0).
  void setParams(const ParamSet& params) override;

  /// The wrapped env's snapshot plus the steps taken in the current episode.
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  RenderDescription renderDescription() const override { return m_inner->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_inner->poses(out); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_inner->cameraFrames(out); }
  bool applyPush(const ExternalPush& push) override { return m_inner->applyPush(push); }

  /// The step limit per episode.
  long long maxEpisodeSteps() const { return m_maxEpisodeSteps; }
  /// Steps taken in the current episode.
  long long elapsedSteps() const { return m_elapsedSteps; }
  /// The wrapped env.
  Env& inner() { return *m_inner; }

 private:
  std::unique_ptr<Env> m_inner;
  long long m_maxEpisodeSteps;
  long long m_elapsedSteps = 0;
};

}  // namespace dojo::core
