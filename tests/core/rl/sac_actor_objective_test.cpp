// SacActorObjective: the gradient of mean(α·log π − min(Q₁, Q₂)) with respect to the actor's
// outputs (μ and log σ), against central finite differences of the loss.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/rng.h"
#include "core/rl/sac/sac_actor_objective.h"

namespace dojo::rl {
namespace {

Eigen::MatrixXf randomMatrix(Eigen::Index rows, Eigen::Index cols, core::Rng& rng, double scale) {
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal() * scale);
  return m;
}

TEST(SacActorObjective, GradientMatchesFiniteDifferencesOfTheLoss) {
  core::Rng rng(21);
  const int obsSize = 3, dims = 2, batch = 6;
  // Smooth critics (tanh) so finite differences are meaningful everywhere.
  nn::MlpSpec spec;
  spec.inputSize = obsSize + dims;
  spec.hidden = {16, 16};
  spec.outputSize = 1;
  spec.activation = nn::Activation::Tanh;
  spec.init = nn::Init::XavierUniform;
  nn::Network q1(spec, rng), q2(spec, rng);
  const Eigen::MatrixXf observations = randomMatrix(obsSize, batch, rng, 1.0);
  const Eigen::MatrixXf output = randomMatrix(2 * dims, batch, rng, 0.5);
  const Eigen::MatrixXf noise = randomMatrix(dims, batch, rng, 1.0);
  const float alpha = 0.3f;

  SacActorObjective objective;
  auto loss = [&](const Eigen::MatrixXf& out) {
    SquashedGaussian policy;
    policy.sample(out, noise);
    Eigen::MatrixXf unused;
    SacActorObjective local;
    return static_cast<double>(local.evaluate(observations, policy, alpha, q1, q2, unused));
  };

  SquashedGaussian policy;
  policy.sample(output, noise);
  Eigen::MatrixXf grad;
  const float value = objective.evaluate(observations, policy, alpha, q1, q2, grad);
  EXPECT_NEAR(value, loss(output), 1e-6);
  ASSERT_EQ(grad.rows(), 2 * dims);
  ASSERT_EQ(grad.cols(), batch);

  const float h = 5e-3f;
  int checked = 0;
  for (Eigen::Index k = 0; k < output.size(); ++k) {
    Eigen::MatrixXf plus = output, minus = output;
    plus.data()[k] += h;
    minus.data()[k] -= h;
    const double numeric = (loss(plus) - loss(minus)) / (2.0 * h);
    EXPECT_NEAR(grad.data()[k], numeric, 1e-3 + 2e-2 * std::abs(numeric)) << "element " << k;
    checked += std::abs(numeric) > 1e-3 ? 1 : 0;
  }
  EXPECT_GT(checked, output.size() / 2);  // the check is not vacuous
}

}  // namespace
}  // namespace dojo::rl
