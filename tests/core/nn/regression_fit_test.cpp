// End to end: a 1-32-32-1 tanh MLP trained with Adam on MSE learns y = sin(x) on [−π, π].
#include <gtest/gtest.h>

#include <cmath>

#include "core/nn/loss.h"
#include "core/nn/network.h"
#include "core/nn/optimizer.h"

namespace dojo::nn {
namespace {

TEST(RegressionFit, TanhMlpLearnsSine) {
  core::Rng rng(1);
  MlpSpec spec;
  spec.inputSize = 1;
  spec.hidden = {32, 32};
  spec.outputSize = 1;
  spec.activation = Activation::Tanh;
  Network network(spec, rng);
  OptimizerOptions options;
  options.kind = OptimizerOptions::Kind::Adam;
  options.learningRate = 1e-2;
  Optimizer adam(options, static_cast<int>(network.parameters().size()));

  // 128 evenly spaced points, trained full batch.
  const int count = 128;
  Matrix x(1, count), y(1, count);
  for (int i = 0; i < count; ++i) {
    x(0, i) = static_cast<float>(-M_PI + 2.0 * M_PI * i / (count - 1));
    y(0, i) = std::sin(x(0, i));
  }
  Matrix gradient;
  float loss = 1.0f;
  for (int step = 0; step < 2000 && loss >= 0.001f; ++step) {
    network.zeroGradients();
    loss = mseLoss(network.forward(x, true), y, gradient);
    network.backward(gradient);
    adam.step(network.parameters(), network.gradients());
  }
  Matrix unused;
  const float finalLoss = mseLoss(network.forward(x), y, unused);
  EXPECT_LT(finalLoss, 0.01f);
}

}  // namespace
}  // namespace dojo::nn
