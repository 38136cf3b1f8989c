// PPO's loss for one minibatch of n samples (Schulman et al. 2017, eq. 7 and 9, in SB3's form),
// with ratio r = exp(log π(a|s) − log π_old(a|s)) and advantages A:
//   L_pg  = −(1/n) Σ min(r·A, clip(r, 1−ε, 1+ε)·A)
//           ∂L_pg/∂log π = −r·A/n where the unclipped term is the minimum, else 0
//   L_v   = (1/n) Σ (R − V')²,  V' = V or V_old + clip(V − V_old, ±ε_v)
//           ∂L_v/∂V = 2(V' − R)/n where V' follows V, else 0
//   L_ent = −(1/n) Σ H          ∂L_ent/∂H = −1/n
//   L = L_pg + c_ent·L_ent + c_vf·L_v
#include "core/rl/ppo/ppo_loss.h"

#include <algorithm>
#include <cmath>

namespace dojo::rl {

void PpoMinibatch::resize(int observationSize, int actionSize, int n) {
  observations.resize(observationSize, n);
  actions.resize(actionSize, n);
  oldValues.resize(n);
  oldLogProbs.resize(n);
  advantages.resize(n);
  returns.resize(n);
}

PpoLossTerms PpoLoss::compute(ActorCriticPolicy& policy, const PpoMinibatch& batch, const PpoLossSettings& settings,
                              bool backward) {
  const int n = batch.size();
  const float invN = 1.0f / static_cast<float>(n);
  policy.evaluateActions(batch.observations, batch.actions, m_values, m_logProbs, m_entropy);

  // Advantages normalized within the minibatch (torch's unbiased std, + 1e-8).
  m_advantages = batch.advantages;
  if (settings.normalizeAdvantage && n > 1) {
    const float mean = m_advantages.mean();
    const float variance = (m_advantages.array() - mean).square().sum() / static_cast<float>(n - 1);
    m_advantages = (m_advantages.array() - mean) / (std::sqrt(variance) + 1e-8f);
  }

  m_dValues.resize(n);
  m_dLogProbs.resize(n);
  m_dEntropy.resize(n);
  double policySum = 0.0, valueSum = 0.0, entropySum = 0.0, klSum = 0.0;
  int clipped = 0;
  const float eps = settings.clipRange;
  const float epsVf = settings.clipRangeVf;
  for (int j = 0; j < n; ++j) {
    // Clipped surrogate; the gradient flows only through the unclipped branch when it is the minimum.
    const float logRatio = m_logProbs(j) - batch.oldLogProbs(j);
    const float ratio = std::exp(logRatio);
    const float advantage = m_advantages(j);
    const float unclippedTerm = ratio * advantage;
    const float clippedTerm = std::clamp(ratio, 1.0f - eps, 1.0f + eps) * advantage;
    policySum += std::min(unclippedTerm, clippedTerm);
    m_dLogProbs(j) = unclippedTerm <= clippedTerm ? -unclippedTerm * invN : 0.0f;
    clipped += std::abs(ratio - 1.0f) > eps ? 1 : 0;
    klSum += (ratio - 1.0f) - logRatio;

    // Value regression, optionally clipped around the rollout's value.
    float prediction = m_values(j);
    bool valueFollows = true;
    if (epsVf > 0.0f) {
      const float change = prediction - batch.oldValues(j);
      valueFollows = change >= -epsVf && change <= epsVf;
      prediction = batch.oldValues(j) + std::clamp(change, -epsVf, epsVf);
    }
    const float error = prediction - batch.returns(j);
    valueSum += static_cast<double>(error) * error;
    m_dValues(j) = valueFollows ? settings.vfCoef * 2.0f * error * invN : 0.0f;

    // Entropy bonus.
    entropySum += m_entropy(j);
    m_dEntropy(j) = -settings.entCoef * invN;
  }

  PpoLossTerms terms;
  terms.policyLoss = -policySum / n;
  terms.valueLoss = valueSum / n;
  terms.entropyLoss = -entropySum / n;
  terms.loss = terms.policyLoss + settings.entCoef * terms.entropyLoss + settings.vfCoef * terms.valueLoss;
  terms.approxKl = klSum / n;
  terms.clipFraction = static_cast<double>(clipped) / n;
  if (backward) policy.backward(batch.actions, m_dValues, m_dLogProbs, m_dEntropy);
  return terms;
}

}  // namespace dojo::rl
