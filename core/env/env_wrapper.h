#pragma once
// EnvWrapper: base of the single-agent wrappers that keep the wrapped env's spaces, terms and drawing.

#include <memory>
#include <stdexcept>

#include "core/env/env.h"

namespace dojo::core {

/// Forwards the action space, reward terms, success, parameters and drawing to the wrapped env and
/// hands it the wrapper's reward weights; derived wrappers override what they change.
class EnvWrapper : public Env {
 public:
  /// Wraps `inner` (not null).
  explicit EnvWrapper(std::unique_ptr<Env> inner) : m_inner(std::move(inner)) {
    if (!m_inner) throw std::invalid_argument("EnvWrapper needs an env to wrap");
    m_rewardWeights = m_inner->rewardWeights();
  }

  const Space& observationSpace() const override { return m_inner->observationSpace(); }
  const Space& actionSpace() const override { return m_inner->actionSpace(); }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_inner->rewardTerms(); }
  bool definesSuccess() const override { return m_inner->definesSuccess(); }
  void setParams(const ParamSet& params) override { m_inner->setParams(params); }
  RenderDescription renderDescription() const override { return m_inner->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_inner->poses(out); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_inner->cameraFrames(out); }
  bool applyPush(const ExternalPush& push) override { return m_inner->applyPush(push); }

  /// The wrapped env.
  Env& inner() { return *m_inner; }

 protected:
  /// Hands the wrapper's reward weights to the wrapped env (call before resetting or stepping it).
  void passWeights() { m_inner->setRewardWeights(m_rewardWeights); }

  std::unique_ptr<Env> m_inner;
};

}  // namespace dojo::core
