// ImageFeaturesLayer: the presets' geometry and cost, finite-difference gradients with extra features,
// the extra features passed through, and architecture checks on load.
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "core/nn/image_features_layer.h"
#include "core/nn/linear_layer.h"
#include "core/nn/network.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

ImageFeaturesSpec tinySpec() {
  ImageFeaturesSpec spec;
  spec.channels = 3;
  spec.height = 8;
  spec.width = 7;
  spec.imageChannels = 2;
  spec.extraIndices = {2 * 8 * 7};
  spec.conv = {{4, 3, 2}, {3, 2, 1}};
  spec.featuresDim = 5;
  return spec;
}

TEST(ImageFeaturesLayer, NatureCnnOnDepthCostsWhatTheSpecSays) {
  ImageFeaturesSpec spec;
  spec.channels = 2;
  spec.height = spec.width = 64;
  spec.imageChannels = 1;
  spec.extraIndices = {64 * 64};
  spec.conv = convPreset("nature_cnn");
  ImageFeaturesLayer layer(spec);
  EXPECT_EQ(layer.outputSize(), 513);
  // 15×15×32, 6×6×64, 4×4×64 → 1024 → 512: ≈ 2.75 M multiply-accumulates per image.
  EXPECT_EQ(layer.forwardMacs(), 225LL * 32 * 64 + 36LL * 64 * 512 + 16LL * 64 * 576 + 1024LL * 512);
  EXPECT_NEAR(static_cast<double>(layer.forwardMacs()), 2.75e6, 0.05e6);
}

TEST(ImageFeaturesLayer, PongPresetsFitStackedFrames) {
  for (const char* name : {"nature_cnn", "mnih2013", "seed_pong"}) {
    ImageFeaturesSpec spec;
    spec.channels = spec.imageChannels = 4;
    spec.height = spec.width = 84;
    spec.conv = convPreset(name);
    spec.featuresDim = 256;
    EXPECT_NO_THROW(ImageFeaturesLayer{spec}) << name;
  }
  EXPECT_THROW(convPreset("lenet"), std::invalid_argument);
}

TEST(ImageFeaturesLayer, GradientsMatchFiniteDifferencesWithExtraFeatures) {
  core::Rng rng(3);
  Network network;
  network.add(std::make_unique<ImageFeaturesLayer>(tinySpec()));
  network.add(std::make_unique<LinearLayer>(6, 2));
  for (const auto& layer : network.layers()) layer->initialize(rng, Init::TorchDefault, 1.0f);
  // Positive inputs and a small step keep the ReLUs away from their kinks.
  Matrix x = randomMatrix(network.inputSize(), 3, rng).array().abs();
  const auto errors = checkGradients(network, network.parameters(), network.gradients(), x, false, 2e-3f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(ImageFeaturesLayer, AppendsTheExtraFeaturesUnchanged) {
  core::Rng rng(4);
  Network network;
  network.add(std::make_unique<ImageFeaturesLayer>(tinySpec()));
  network.layers().front()->initialize(rng, Init::TorchDefault, 1.0f);
  Matrix x = randomMatrix(network.inputSize(), 2, rng);
  const Matrix& y = network.forward(x);
  ASSERT_EQ(y.rows(), 6);
  EXPECT_EQ(y(5, 0), x(2 * 56, 0));
  EXPECT_EQ(y(5, 1), x(2 * 56, 1));
  // The third channel outside pixel [0, 0] is not seen at all.
  const Matrix before = y.topRows(5);
  x(2 * 56 + 3, 0) += 10.0f;
  EXPECT_EQ(network.forward(x).topRows(5), before);
}

TEST(ImageFeaturesLayer, RejectsBadGeometryNamingTheKey) {
  ImageFeaturesSpec spec = tinySpec();
  spec.conv = {{4, 9, 1}};
  try {
    ImageFeaturesLayer layer(spec);
    FAIL() << "a 9×9 kernel on an 8×7 image was accepted";
  } catch (const core::InputError& error) {
    EXPECT_EQ(error.where().key, "conv");
  }
  spec = tinySpec();
  spec.imageChannels = 0;
  EXPECT_THROW(ImageFeaturesLayer{spec}, core::InputError);
}

TEST(ImageFeaturesLayer, LoadRefusesAnotherArchitectureOfEqualSize) {
  core::Rng rng(5);
  auto build = [&](const ImageFeaturesSpec& spec) {
    Network network;
    network.add(std::make_unique<ImageFeaturesLayer>(spec));
    network.layers().front()->initialize(rng, Init::TorchDefault, 1.0f);
    return network;
  };
  Network first = build(tinySpec());
  core::BinaryWriter out;
  first.save(out);
  Network same = build(tinySpec());
  core::BinaryReader in(out.bytes(), "trunk.bin");
  same.load(in);
  EXPECT_EQ(same.parameters(), first.parameters());
  // Same sizes, another extra-feature index.
  ImageFeaturesSpec moved = tinySpec();
  moved.extraIndices = {2 * 56 + 1};
  Network other = build(moved);
  core::BinaryReader in2(out.bytes(), "trunk.bin");
  EXPECT_THROW(other.load(in2), core::InputError);
}

// input_scale: the CNN sees scale · image, so a scaled trunk on x equals an unscaled one on scale · x
// (extras unscaled); gradients still match finite differences; the scale is part of the saved
// architecture, and a trunk saved without one loads as scale 1.
TEST(ImageFeaturesLayer, InputScaleMultipliesTheImageOnly) {
  ImageFeaturesSpec scaledSpec = tinySpec();
  scaledSpec.inputScale = 0.25f;
  core::Rng rngA(6);
  core::Rng rngB(6);
  Network scaled;
  scaled.add(std::make_unique<ImageFeaturesLayer>(scaledSpec));
  scaled.layers().front()->initialize(rngA, Init::TorchDefault, 1.0f);
  Network plain;
  plain.add(std::make_unique<ImageFeaturesLayer>(tinySpec()));
  plain.layers().front()->initialize(rngB, Init::TorchDefault, 1.0f);
  core::Rng rng(7);
  Matrix x = randomMatrix(scaled.inputSize(), 2, rng).array().abs();
  Matrix xScaled = x;
  xScaled.topRows(2 * 56) *= 0.25f;
  const Matrix y = scaled.forward(x);
  const Matrix expected = plain.forward(xScaled);
  EXPECT_TRUE(y.topRows(5).isApprox(expected.topRows(5), 1e-6f));
  EXPECT_EQ(y.row(5), x.row(2 * 56));

  scaled.add(std::make_unique<LinearLayer>(6, 2));
  scaled.layers().back()->initialize(rng, Init::TorchDefault, 1.0f);
  const auto errors = checkGradients(scaled, scaled.parameters(), scaled.gradients(), x, false, 2e-3f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);

  core::BinaryWriter plainFile;
  plain.save(plainFile);
  Network plainAgain;
  plainAgain.add(std::make_unique<ImageFeaturesLayer>(tinySpec()));
  core::BinaryReader in(plainFile.bytes(), "trunk.bin");
  plainAgain.load(in);
  Network scaledOnly;
  scaledOnly.add(std::make_unique<ImageFeaturesLayer>(scaledSpec));
  core::BinaryReader in2(plainFile.bytes(), "trunk.bin");
  EXPECT_THROW(scaledOnly.load(in2), core::InputError);
}

}  // namespace
}  // namespace dojo::nn
