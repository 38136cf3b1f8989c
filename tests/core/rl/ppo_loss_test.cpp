// PPO's hand-derived gradient against finite differences of the loss, through both networks
// and log σ, for categorical and Gaussian policies, with ratio and value clipping active.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/ppo/ppo_loss.h"

namespace dojo::rl {
namespace {

struct LossFixture {
  ActorCriticPolicy policy;
  PpoMinibatch batch;
  PpoLossSettings settings;
  PpoLoss loss;

  LossFixture(const core::Space& actionSpace, core::Rng& rng)
      : policy(ActorCriticSpec{.piLayers = {5},
                               .vfLayers = {6, 3},
                               .activation = nn::Activation::Tanh,
                               .orthoInit = false,
                               .logStdInit = -0.3f},
               core::Space::box(-Eigen::VectorXf::Ones(3), Eigen::VectorXf::Ones(3)), actionSpace, rng) {
    const int n = 8;
    batch.resize(3, policy.distribution().actionSize(), n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < 3; ++i) batch.observations(i, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
    // Actions sampled from the current policy, so log-probabilities are moderate.
    Eigen::VectorXf values, logProbs, entropy;
    policy.sample(batch.observations, rng, batch.actions, values, logProbs);
    // Old log-probabilities chosen so ratios sit well inside or outside 1 ± 0.2; old values
    // inside or outside ± 0.3 of the prediction.
    const float ratioOffsets[] = {-0.5f, -0.05f, 0.05f, 0.5f};
    const float valueOffsets[] = {-1.0f, 0.1f, -0.1f, 1.0f};
    for (int j = 0; j < n; ++j) {
      batch.oldLogProbs(j) = logProbs(j) + ratioOffsets[j % 4];
      batch.oldValues(j) = values(j) + valueOffsets[(j / 2) % 4];
      batch.advantages(j) = static_cast<float>(rng.normal());
      batch.returns(j) = static_cast<float>(rng.normal());
    }
    settings = {.clipRange = 0.2f, .clipRangeVf = 0.3f, .entCoef = 0.05f, .vfCoef = 0.7f, .normalizeAdvantage = true};
  }

  double lossValue() { return loss.compute(policy, batch, settings, false).loss; }

  // Central differences in every parameter of `values` against the analytic `gradients`.
  void check(Eigen::VectorXf& values, const Eigen::VectorXf& gradients, const char* what) {
    const float h = 4e-3f;
    for (Eigen::Index k = 0; k < values.size(); ++k) {
      const float saved = values(k);
      values(k) = saved + h;
      const double plus = lossValue();
      values(k) = saved - h;
      const double minus = lossValue();
      values(k) = saved;
      const double numeric = (plus - minus) / (2 * h);
      EXPECT_NEAR(gradients(k), numeric, 1e-3 + 2e-2 * std::abs(numeric)) << what << " parameter " << k;
    }
  }

  void checkAll() {
    policy.zeroGradients();
    const PpoLossTerms terms = loss.compute(policy, batch, settings, true);
    EXPECT_GT(terms.clipFraction, 0.0);
    EXPECT_LT(terms.clipFraction, 1.0);
    EXPECT_NEAR(terms.loss, terms.policyLoss + 0.05 * terms.entropyLoss + 0.7 * terms.valueLoss, 1e-6);
    const Eigen::VectorXf actorGrad = policy.actor().gradients();
    const Eigen::VectorXf criticGrad = policy.critic().gradients();
    const Eigen::VectorXf logStdGrad = policy.logStdGradient();
    EXPECT_GT(actorGrad.norm(), 0.0f);
    EXPECT_GT(criticGrad.norm(), 0.0f);
    check(policy.actor().parameters(), actorGrad, "actor");
    check(policy.critic().parameters(), criticGrad, "critic");
    check(policy.logStd(), logStdGrad, "log_std");
  }
};

TEST(PpoLoss, CategoricalGradientMatchesFiniteDifferences) {
  core::Rng rng(11);
  LossFixture fixture(core::Space::discrete(3), rng);
  fixture.checkAll();
}

TEST(PpoLoss, GaussianGradientMatchesFiniteDifferences) {
  core::Rng rng(12);
  LossFixture fixture(core::Space::box(-Eigen::VectorXf::Ones(2), Eigen::VectorXf::Ones(2)), rng);
  fixture.checkAll();
}

TEST(PpoLoss, TermsFollowTheirDefinitions) {
  core::Rng rng(13);
  LossFixture f(core::Space::discrete(3), rng);
  f.settings.normalizeAdvantage = false;
  f.settings.clipRangeVf = 0.0f;
  Eigen::VectorXf values, logProbs, entropy;
  f.policy.evaluateActions(f.batch.observations, f.batch.actions, values, logProbs, entropy);
  const PpoLossTerms terms = f.loss.compute(f.policy, f.batch, f.settings, false);
  double policy = 0, value = 0, kl = 0;
  int clipped = 0;
  for (int j = 0; j < f.batch.size(); ++j) {
    const double ratio = std::exp(static_cast<double>(logProbs(j)) - f.batch.oldLogProbs(j));
    const double a = f.batch.advantages(j);
    policy += std::min(ratio * a, std::clamp(ratio, 0.8, 1.2) * a);
    value += std::pow(static_cast<double>(f.batch.returns(j)) - values(j), 2);
    kl += ratio - 1 - std::log(ratio);
    clipped += std::abs(ratio - 1) > 0.2;
  }
  const double n = f.batch.size();
  EXPECT_NEAR(terms.policyLoss, -policy / n, 1e-5);
  EXPECT_NEAR(terms.valueLoss, value / n, 1e-4);
  EXPECT_NEAR(terms.entropyLoss, -entropy.mean(), 1e-6);
  EXPECT_NEAR(terms.approxKl, kl / n, 1e-5);
  EXPECT_DOUBLE_EQ(terms.clipFraction, clipped / n);
}

}  // namespace
}  // namespace dojo::rl
