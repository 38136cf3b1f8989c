// Conv2dLayer: agreement with a direct convolution, finite-difference gradients, and geometry checks on load.
#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "core/nn/conv2d_layer.h"
#include "core/nn/linear_layer.h"
#include "core/nn/network.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::BoundLayer;
using testing::checkGradients;
using testing::kGradientTolerance;
using testing::randomMatrix;

Conv2dShape paddedStrided() {
  Conv2dShape shape;
  shape.inChannels = 2;
  shape.inHeight = 5;
  shape.inWidth = 4;
  shape.outChannels = 3;
  shape.kernel = 3;
  shape.stride = 2;
  shape.padding = 1;
  return shape;
}

TEST(Conv2dLayer, MatchesADirectConvolution) {
  core::Rng rng(1);
  const Conv2dShape s = paddedStrided();
  Conv2dLayer layer(s);
  BoundLayer bound(layer, rng);
  ASSERT_EQ(s.outHeight(), 3);
  ASSERT_EQ(s.outWidth(), 2);
  const Matrix x = randomMatrix(s.inputSize(), 2, rng);
  const Matrix& y = layer.forward(x, false);
  ASSERT_EQ(y.rows(), 3 * 3 * 2);

  // y[o, oy, ox] = b[o] + Σ_{c, ky, kx} W[o, (c·k + ky)·k + kx] · x[c, oy·s − p + ky, ox·s − p + kx].
  for (Eigen::Index b = 0; b < x.cols(); ++b)
    for (int o = 0; o < s.outChannels; ++o)
      for (int oy = 0; oy < s.outHeight(); ++oy)
        for (int ox = 0; ox < s.outWidth(); ++ox) {
          double sum = layer.bias()(o);
          for (int c = 0; c < s.inChannels; ++c)
            for (int ky = 0; ky < s.kernel; ++ky)
              for (int kx = 0; kx < s.kernel; ++kx) {
                const int iy = oy * s.stride - s.padding + ky, ix = ox * s.stride - s.padding + kx;
                if (iy < 0 || iy >= s.inHeight || ix < 0 || ix >= s.inWidth) continue;
                sum += layer.weight()(o, (c * s.kernel + ky) * s.kernel + kx) *
                       x((c * s.inHeight + iy) * s.inWidth + ix, b);
              }
          EXPECT_NEAR(y((o * s.outHeight() + oy) * s.outWidth() + ox, b), sum, 1e-5);
        }
}

TEST(Conv2dLayer, GradientsMatchFiniteDifferences) {
  core::Rng rng(2);
  Conv2dLayer layer(paddedStrided());
  BoundLayer bound(layer, rng);
  const auto errors = checkGradients(layer, bound.parameters, bound.gradients, randomMatrix(layer.inputSize(), 3, rng),
                                     false, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(Conv2dLayer, WorksInsideANetworkAndChecksGeometryOnLoad) {
  core::Rng rng(3);
  // Two geometries with equal sizes: 5×5 → 3×3 by stride 1 without padding, or stride 2 with padding 1.
  Conv2dShape plain;
  plain.inHeight = plain.inWidth = 5;
  plain.outChannels = 2;
  Conv2dShape strided = plain;
  strided.stride = 2;
  strided.padding = 1;
  ASSERT_EQ(plain.outputSize(), strided.outputSize());

  auto build = [&](const Conv2dShape& shape) {
    Network network;
    network.add(std::make_unique<Conv2dLayer>(shape));
    network.add(std::make_unique<LinearLayer>(shape.outputSize(), 1));
    for (const auto& layer : network.layers()) layer->initialize(rng, Init::TorchDefault, 1.0f);
    return network;
  };
  Network first = build(plain);
  const auto errors =
      checkGradients(first, first.parameters(), first.gradients(), randomMatrix(25, 2, rng), false, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);

  core::BinaryWriter out;
  first.save(out);
  Network same = build(plain);
  core::BinaryReader in(out.bytes(), "conv.bin");
  same.load(in);
  EXPECT_EQ(same.parameters(), first.parameters());
  Network other = build(strided);
  core::BinaryReader in2(out.bytes(), "conv.bin");
  EXPECT_THROW(other.load(in2), core::InputError);
}

TEST(Conv2dLayer, RejectsImpossibleShapes) {
  Conv2dShape shape;
  shape.inHeight = 2;
  shape.inWidth = 2;
  shape.kernel = 3;
  EXPECT_THROW(Conv2dLayer{shape}, std::invalid_argument);
  shape.padding = 1;
  EXPECT_NO_THROW(Conv2dLayer{shape});
  shape.stride = 0;
  EXPECT_THROW(Conv2dLayer{shape}, std::invalid_argument);
}

}  // namespace
}  // namespace dojo::nn
