// Network: MLP construction, known outputs, finite-difference gradients through whole MLPs (plain,
// LayerNorm, BatchNorm), determinism, deep copies, copyFrom and Polyak averaging.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/input_error.h"
#include "core/nn/activation_layers.h"
#include "core/nn/linear_layer.h"
#include "core/nn/network.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

MlpSpec smallSpec(Normalization normalization, Activation activation = Activation::Tanh) {
  MlpSpec spec;
  spec.inputSize = 3;
  spec.hidden = {5, 4};
  spec.outputSize = 2;
  spec.activation = activation;
  spec.normalization = normalization;
  return spec;
}

std::vector<std::string> kinds(const Network& network) {
  std::vector<std::string> names;
  for (const auto& layer : network.layers()) names.push_back(layer->kind());
  return names;
}

TEST(Network, BuildsTheMlpLayerStack) {
  core::Rng rng(1);
  MlpSpec spec = smallSpec(Normalization::LayerNorm);
  spec.outputActivation = Activation::Sigmoid;
  const Network network(spec, rng);
  EXPECT_EQ(kinds(network), (std::vector<std::string>{"linear", "layer_norm", "tanh", "linear", "layer_norm", "tanh",
                                                      "linear", "sigmoid"}));
  EXPECT_EQ(network.inputSize(), 3);
  EXPECT_EQ(network.outputSize(), 2);
  EXPECT_EQ(network.parameters().size(), (3 * 5 + 5) + 10 + (5 * 4 + 4) + 8 + (4 * 2 + 2));

  spec.hidden = {};
  spec.normalization = Normalization::BatchNorm;
  spec.outputActivation = Activation::Identity;
  EXPECT_EQ(kinds(Network(spec, rng)), (std::vector<std::string>{"linear"}));
}

TEST(Network, RejectsBadSpecsAndInputs) {
  core::Rng rng(2);
  MlpSpec spec = smallSpec(Normalization::None);
  spec.hidden = {4, 0};
  EXPECT_THROW(Network(spec, rng), core::InputError);
  spec.hidden = {4};
  spec.inputSize = 0;
  EXPECT_THROW(Network(spec, rng), core::InputError);
  spec.inputSize = 3;
  Network network(spec, rng);
  EXPECT_THROW(network.forward(Matrix::Zero(4, 2)), std::invalid_argument);
  network.forward(Matrix::Zero(3, 2));
  EXPECT_THROW(network.backward(Matrix::Zero(2, 3)), std::invalid_argument);
  EXPECT_THROW(network.add(std::make_unique<TanhLayer>(5)), std::invalid_argument);
}

TEST(Network, KnownOutputsOfAHandSetLinearTanhNetwork) {
  Network network;
  network.add(std::make_unique<LinearLayer>(2, 2));
  network.add(std::make_unique<TanhLayer>(2));
  network.add(std::make_unique<LinearLayer>(2, 1));
  ASSERT_EQ(network.parameters().size(), 6 + 3);
  // W1 = [[0.5, −1], [2, 0.25]], b1 = (0.1, −0.2), W2 = [1.5, −0.5], b2 = 0.3.
  network.parameters() << 0.5f, 2.0f, -1.0f, 0.25f, 0.1f, -0.2f, 1.5f, -0.5f, 0.3f;
  Matrix x(2, 2);
  x << 1.0f, -0.5f, 2.0f, 0.0f;
  const Matrix y = network.forward(x);
  for (int c = 0; c < 2; ++c) {
    const double h0 = std::tanh(0.5 * x(0, c) - 1.0 * x(1, c) + 0.1);
    const double h1 = std::tanh(2.0 * x(0, c) + 0.25 * x(1, c) - 0.2);
    EXPECT_NEAR(y(0, c), 1.5 * h0 - 0.5 * h1 + 0.3, 1e-6);
  }
  // Sample 0 by hand: 1.5·tanh(−1.4) − 0.5·tanh(2.3) + 0.3.
  EXPECT_NEAR(y(0, 0), -1.518076f, 1e-5f);
}

void expectMlpGradients(const MlpSpec& spec, bool training, std::uint64_t seed, float step = 1e-2f) {
  core::Rng rng(seed);
  Network network(spec, rng);
  // Non-trivial normalization gains and biases, too.
  network.parameters() = randomMatrix(network.parameters().size(), 1, rng, 0.8);
  const auto errors =
      checkGradients(network, network.parameters(), network.gradients(), randomMatrix(3, 6, rng), training, step, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(Network, MlpGradientsMatchFiniteDifferences) {
  MlpSpec spec = smallSpec(Normalization::None);
  spec.outputActivation = Activation::Tanh;
  expectMlpGradients(spec, false, 3);
  spec.activation = Activation::Sigmoid;
  expectMlpGradients(spec, false, 4);
}

TEST(Network, LayerNormMlpGradientsMatchFiniteDifferences) {
  expectMlpGradients(smallSpec(Normalization::LayerNorm), true, 5);
}

TEST(Network, BatchNormMlpGradientsMatchFiniteDifferencesInTraining) {
  // Batch statistics of six samples curve the loss strongly in the parameters: a smaller step keeps the
  // O(step²) truncation error of central differences below the tolerance.
  expectMlpGradients(smallSpec(Normalization::BatchNorm), true, 6, 2e-3f);
}

TEST(Network, InputGradientIsTheGradientOfTheOutputWithRespectToTheInput) {
  // A critic Q(s, a): the gradient rows of the action give dQ/da.
  core::Rng rng(7);
  MlpSpec spec = smallSpec(Normalization::None, Activation::Relu);
  spec.outputSize = 1;
  Network critic(spec, rng);
  Matrix x = randomMatrix(3, 1, rng);
  critic.forward(x);
  const Matrix dQdx = critic.backward(Matrix::Ones(1, 1));
  for (int i = 0; i < 3; ++i) {
    Matrix plus = x, minus = x;
    plus(i) += 1e-3f;
    minus(i) -= 1e-3f;
    const float numeric = (critic.forward(plus)(0) - critic.forward(minus)(0)) / 2e-3f;
    EXPECT_NEAR(dQdx(i), numeric, 2e-3f);
  }
}

TEST(Network, SameSeedGivesIdenticalParameters) {
  for (Init init : {Init::TorchDefault, Init::XavierUniform, Init::Orthogonal}) {
    MlpSpec spec = smallSpec(Normalization::LayerNorm);
    spec.init = init;
    core::Rng a(42), b(42), c(43);
    const Network first(spec, a), second(spec, b), third(spec, c);
    EXPECT_EQ(first.parameters(), second.parameters());
    EXPECT_NE(first.parameters(), third.parameters());
  }
}

TEST(Network, OrthogonalInitUsesHiddenAndOutputGains) {
  core::Rng rng(8);
  MlpSpec spec;
  spec.inputSize = 16;
  spec.hidden = {8};
  spec.outputSize = 4;
  spec.init = Init::Orthogonal;
  spec.hiddenGain = 2.0f;
  spec.outputGain = 0.01f;
  const Network network(spec, rng);
  const auto& hidden = dynamic_cast<const LinearLayer&>(*network.layers()[0]);
  const auto& output = dynamic_cast<const LinearLayer&>(*network.layers()[2]);
  EXPECT_TRUE((hidden.weight() * hidden.weight().transpose()).isApprox(4.0f * Matrix::Identity(8, 8), 1e-4f));
  EXPECT_TRUE((output.weight() * output.weight().transpose()).isApprox(1e-4f * Matrix::Identity(4, 4), 1e-4f));
  EXPECT_TRUE(hidden.bias().isZero());
  EXPECT_TRUE(output.bias().isZero());
}

TEST(Network, CopiesAreDeepAndRebound) {
  core::Rng rng(9);
  Network original(smallSpec(Normalization::BatchNorm), rng);
  original.forward(randomMatrix(3, 8, rng), true);  // running statistics differ from the defaults
  Network copy(original);
  const Matrix x = randomMatrix(3, 4, rng);
  EXPECT_EQ(copy.forward(x), original.forward(x));

  // Changing the copy's parameters changes its outputs only.
  copy.parameters().array() += 0.1f;
  EXPECT_NE(copy.forward(x), original.forward(x));
  Network assigned;
  assigned = original;
  EXPECT_EQ(assigned.forward(x), original.forward(x));
  // A moved network keeps working.
  Network moved(std::move(assigned));
  EXPECT_EQ(moved.forward(x), original.forward(x));
}

TEST(Network, CopyFromAndPolyakUpdate) {
  core::Rng rng(10);
  const MlpSpec spec = smallSpec(Normalization::BatchNorm);
  Network source(spec, rng), target(spec, rng);
  source.forward(randomMatrix(3, 8, rng, 2.0), true);
  const Vector before = target.parameters();

  target.polyakUpdate(source, 0.25f);
  EXPECT_TRUE(target.parameters().isApprox(0.75f * before + 0.25f * source.parameters()));
  const auto& targetNorm = *target.layers()[1];
  const auto& sourceNorm = *source.layers()[1];
  core::BinaryWriter t, s;
  targetNorm.saveState(t);
  sourceNorm.saveState(s);
  EXPECT_NE(t.bytes(), s.bytes());

  target.copyFrom(source);
  const Matrix x = randomMatrix(3, 4, rng);
  EXPECT_EQ(target.forward(x), source.forward(x));

  Network other(smallSpec(Normalization::None), rng);
  EXPECT_THROW(other.copyFrom(source), std::invalid_argument);
  EXPECT_THROW(other.polyakUpdate(source, 0.5f), std::invalid_argument);
}

}  // namespace
}  // namespace dojo::nn
