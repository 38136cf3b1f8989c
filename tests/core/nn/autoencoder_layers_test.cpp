// LeakyReLU, 2× nearest upsampling and the spec's encoder/decoder: values, finite-difference
// gradients, shapes and the saved form.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/input_error.h"
#include "core/nn/activation_layers.h"
#include "core/nn/autoencoder_networks.h"
#include "core/nn/conv2d_layer.h"
#include "core/nn/upsample_layer.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::BoundLayer;
using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

// Entries at least 0.1 from zero, so a ±1e-2 step never crosses the kink.
Matrix awayFromZero(Eigen::Index rows, Eigen::Index cols, core::Rng& rng) {
  Matrix x = randomMatrix(rows, cols, rng, 2.0);
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (std::abs(x.data()[i]) < 0.1f) x.data()[i] = x.data()[i] < 0 ? -0.1f - x.data()[i] : 0.1f + x.data()[i];
  return x;
}

TEST(LeakyReluLayer, ValuesAndGradientAtTheKink) {
  Matrix x(4, 1);
  x << -2.0f, 0.0f, 0.5f, -0.25f;
  LeakyReluLayer layer(4, 0.1f);
  const Matrix y = layer.forward(x, false);
  EXPECT_FLOAT_EQ(y(0), -0.2f);
  EXPECT_FLOAT_EQ(y(1), 0.0f);
  EXPECT_FLOAT_EQ(y(2), 0.5f);
  EXPECT_FLOAT_EQ(y(3), -0.025f);
  const Matrix g = layer.backward(Matrix::Constant(4, 1, 2.0f));
  EXPECT_FLOAT_EQ(g(0), 0.2f);
  EXPECT_FLOAT_EQ(g(1), 0.2f);  // the slope at exactly 0, as PyTorch
  EXPECT_FLOAT_EQ(g(2), 2.0f);
}

TEST(LeakyReluLayer, GradientsMatchFiniteDifferences) {
  for (float slope : {0.1f, 0.01f, -0.5f}) {
    core::Rng rng(11);
    LeakyReluLayer layer(5, slope);
    Vector none, noneGrad;
    const auto errors = checkGradients(layer, none, noneGrad, awayFromZero(5, 7, rng), true, 1e-2f, rng);
    EXPECT_LT(errors.input, kGradientTolerance) << "slope " << slope;
  }
}

TEST(LeakyReluLayer, RejectsANonFiniteSlope) { EXPECT_THROW(LeakyReluLayer(3, std::nanf("")), std::invalid_argument); }

TEST(Upsample2xLayer, CopiesEachPixelIntoItsBlock) {
  // 2 channels of 2 × 3: output 2 × 4 × 6, out(c, y, x) = in(c, y / 2, x / 2).
  Upsample2xLayer layer(2, 2, 3);
  ASSERT_EQ(layer.outputSize(), 48);
  Matrix x(12, 1);
  for (int i = 0; i < 12; ++i) x(i) = static_cast<float>(i);
  const Matrix y = layer.forward(x, false);
  for (int c = 0; c < 2; ++c)
    for (int oy = 0; oy < 4; ++oy)
      for (int ox = 0; ox < 6; ++ox) EXPECT_EQ(y(c * 24 + oy * 6 + ox), x(c * 6 + (oy / 2) * 3 + ox / 2));
  // Backward sums each block: all-ones gradients give 4 per pixel.
  const Matrix g = layer.backward(Matrix::Ones(48, 1));
  EXPECT_TRUE(g.isApproxToConstant(4.0f));
}

TEST(Upsample2xLayer, GradientsMatchFiniteDifferences) {
  core::Rng rng(3);
  Upsample2xLayer layer(3, 4, 5);
  Vector none, noneGrad;
  const auto errors = checkGradients(layer, none, noneGrad, randomMatrix(60, 3, rng), true, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
}

TEST(Upsample2xLayer, RejectsAnotherGeometryOnLoad) {
  // 2 × 3 × 4 and 3 × 2 × 4 have equal sizes; the state tells them apart.
  core::BinaryWriter out;
  Upsample2xLayer(2, 3, 4).saveState(out);
  core::BinaryReader in(out.bytes(), "state.bin");
  Upsample2xLayer other(3, 2, 4);
  EXPECT_THROW(other.loadState(in), core::InputError);
}

TEST(Conv2dShape, SamePaddingKeepsCeilOfInputOverStride) {
  for (int kernel : {3, 5, 7})
    for (int stride : {1, 2})
      for (int size : {8, 15, 16, 64}) {
        const Conv2dShape shape{.inHeight = size,
                                .inWidth = size,
                                .kernel = kernel,
                                .stride = stride,
                                .padding = Conv2dShape::samePadding(kernel)};
        EXPECT_EQ(shape.outHeight(), (size + stride - 1) / stride) << kernel << " " << stride << " " << size;
      }
}

TEST(AutoencoderNetworks, ShapesMatchTheSpec) {
  // 64 × 64 × 1 → 32 → 16 → 8 × 8 × 32 = 2048 → 100, and back.
  core::Rng rng(1);
  const AutoencoderSpec spec;
  Network encoder = makeEncoder(spec, rng);
  Network decoder = makeDecoder(spec, rng);
  EXPECT_EQ(spec.bottleneckSize(), 2048);
  EXPECT_EQ(encoder.inputSize(), 4096);
  EXPECT_EQ(encoder.outputSize(), 100);
  EXPECT_EQ(decoder.inputSize(), 100);
  EXPECT_EQ(decoder.outputSize(), 4096);
  // Layer by layer: conv, leaky, conv, leaky, conv, leaky, linear, leaky.
  const auto& layers = encoder.layers();
  ASSERT_EQ(layers.size(), 8u);
  EXPECT_EQ(layers[0]->outputSize(), 32 * 32 * 32);
  EXPECT_EQ(layers[2]->outputSize(), 32 * 16 * 16);
  EXPECT_EQ(layers[4]->outputSize(), 2048);
  EXPECT_EQ(layers[6]->kind(), "linear");
  EXPECT_EQ(layers[7]->kind(), "leaky_relu");
  // Decoder: linear, leaky, (up, conv, leaky) × 2, up, conv (linear output).
  const auto& up = decoder.layers();
  ASSERT_EQ(up.size(), 10u);
  EXPECT_EQ(up[0]->outputSize(), 2048);
  EXPECT_EQ(up[2]->kind(), "upsample2x");
  EXPECT_EQ(up[3]->outputSize(), 32 * 16 * 16);
  EXPECT_EQ(up[6]->outputSize(), 32 * 32 * 32);
  EXPECT_EQ(up[9]->kind(), "conv2d");
  // Parameters: encoder 32·49+32 + 32·32·25+32 + 32·32·9+32 + 2048·100+100.
  EXPECT_EQ(encoder.parameters().size(), 1600 + 25632 + 9248 + 204900);
  const Matrix x = Matrix::Random(4096, 2);
  EXPECT_EQ(decoder.forward(encoder.forward(x)).rows(), 4096);
}

TEST(AutoencoderNetworks, RejectsSizesNotDivisibleByEight) {
  core::Rng rng(1);
  EXPECT_THROW(makeEncoder({.height = 60}, rng), std::invalid_argument);
  EXPECT_THROW(makeDecoder({.latent = 0}, rng), std::invalid_argument);
}

TEST(AutoencoderNetworks, WholeAutoencoderGradientsMatchFiniteDifferences) {
  // A small autoencoder (16 × 16, 2 filters, 3 latents): encoder then decoder as one network, every
  // parameter and input checked. Slope 1 makes the LeakyReLUs kink-free, so no finite-difference
  // step straddles a kink; the layers' own checks above cover the slope.
  core::Rng rng(5);
  const AutoencoderSpec spec{.height = 16, .width = 16, .channels = 1, .filters = 2, .latent = 3, .slope = 1.0f};
  Network net = makeEncoder(spec, rng);
  net.append(makeDecoder(spec, rng));
  const auto errors =
      checkGradients(net, net.parameters(), net.gradients(), randomMatrix(256, 2, rng), true, 2e-3f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(AutoencoderNetworks, SaveLoadRoundTripAndSlopeMismatch) {
  core::Rng rng(2);
  const AutoencoderSpec spec{.height = 16, .width = 16, .filters = 4, .latent = 5};
  Network encoder = makeEncoder(spec, rng);
  core::BinaryWriter out;
  encoder.save(out);
  // Same architecture: identical parameters and outputs.
  Network copy = makeEncoder(spec, rng);
  core::BinaryReader in(out.bytes(), "enc.bin");
  copy.load(in);
  EXPECT_EQ(copy.parameters(), encoder.parameters());
  const Matrix x = Matrix::Random(256, 3);
  EXPECT_EQ(copy.forward(x), encoder.forward(x));
  // Another slope is another network: refused, naming the layer.
  AutoencoderSpec other = spec;
  other.slope = 0.2f;
  Network different = makeEncoder(other, rng);
  core::BinaryReader again(out.bytes(), "enc.bin");
  try {
    different.load(again);
    FAIL() << "expected a mismatch";
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("leaky_relu slope"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("enc.bin"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace dojo::nn
