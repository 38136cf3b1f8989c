// The batched, multi-threaded Conv2d path: backward against a direct double-precision reference, the same
// results for every thread count up to rounding (and the same bits for a fixed count), finite-difference
// gradients with a pool, and the skipped input gradient.
#include <gtest/gtest.h>

#include <vector>

#include "core/nn/conv2d_layer.h"
#include "core/nn/linear_layer.h"
#include "core/nn/worker_pool.h"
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
  shape.inHeight = 7;
  shape.inWidth = 6;
  shape.outChannels = 3;
  shape.kernel = 3;
  shape.stride = 2;
  shape.padding = 1;
  return shape;
}

// dW, db and dX of L = Σ G ⊙ conv(x), summed directly in double.
struct Reference {
  std::vector<double> weight, bias, input;
};

Reference directBackward(const Conv2dLayer& layer, const Matrix& x, const Matrix& g) {
  const Conv2dShape& s = layer.shape();
  Reference r{std::vector<double>(static_cast<std::size_t>(s.outChannels * s.patchSize())),
              std::vector<double>(static_cast<std::size_t>(s.outChannels)),
              std::vector<double>(static_cast<std::size_t>(x.size()))};
  for (Eigen::Index b = 0; b < x.cols(); ++b)
    for (int o = 0; o < s.outChannels; ++o)
      for (int oy = 0; oy < s.outHeight(); ++oy)
        for (int ox = 0; ox < s.outWidth(); ++ox) {
          const double dy = g((o * s.outHeight() + oy) * s.outWidth() + ox, b);
          r.bias[o] += dy;
          for (int c = 0; c < s.inChannels; ++c)
            for (int ky = 0; ky < s.kernel; ++ky)
              for (int kx = 0; kx < s.kernel; ++kx) {
                const int iy = oy * s.stride - s.padding + ky, ix = ox * s.stride - s.padding + kx;
                if (iy < 0 || iy >= s.inHeight || ix < 0 || ix >= s.inWidth) continue;
                const int k = (c * s.kernel + ky) * s.kernel + kx;
                const Eigen::Index pixel = (c * s.inHeight + iy) * s.inWidth + ix;
                r.weight[static_cast<std::size_t>(k * s.outChannels + o)] += dy * x(pixel, b);
                r.input[static_cast<std::size_t>(b * x.rows() + pixel)] += dy * layer.weight()(o, k);
              }
        }
  return r;
}

TEST(Conv2dBatched, BackwardMatchesADirectComputationForEveryThreadCount) {
  for (int threads : {1, 2, 3}) {
    core::Rng rng(7);
    Conv2dLayer layer(paddedStrided());
    BoundLayer bound(layer, rng);
    WorkerPool pool(threads);
    layer.setWorkers(&pool);
    const Matrix x = randomMatrix(layer.inputSize(), 5, rng);
    const Matrix g = randomMatrix(layer.outputSize(), 5, rng);
    layer.forward(x, true);
    const Matrix dx = layer.backward(g);
    const Reference r = directBackward(layer, x, g);
    const int weights = static_cast<int>(r.weight.size());
    for (int i = 0; i < weights; ++i) EXPECT_NEAR(bound.gradients(i), r.weight[i], 1e-4) << threads << " threads";
    for (std::size_t o = 0; o < r.bias.size(); ++o)
      EXPECT_NEAR(bound.gradients(weights + static_cast<int>(o)), r.bias[o], 1e-4) << threads << " threads";
    for (Eigen::Index i = 0; i < dx.size(); ++i) EXPECT_NEAR(dx.data()[i], r.input[i], 1e-4) << threads << " threads";
  }
}

TEST(Conv2dBatched, AFixedThreadCountGivesTheSameBitsEveryTime) {
  auto run = [](int threads) {
    core::Rng rng(8);
    Conv2dLayer layer(paddedStrided());
    BoundLayer bound(layer, rng);
    WorkerPool pool(threads);
    layer.setWorkers(&pool);
    const Matrix x = randomMatrix(layer.inputSize(), 9, rng);
    const Matrix g = randomMatrix(layer.outputSize(), 9, rng);
    Matrix y = layer.forward(x, true);
    layer.backward(g);
    Vector gradients = bound.gradients;
    return std::pair{y, gradients};
  };
  for (int threads : {1, 2}) {
    const auto [y1, g1] = run(threads);
    const auto [y2, g2] = run(threads);
    EXPECT_EQ(y1, y2);
    EXPECT_EQ(g1, g2);
  }
  // Outputs are per sample, so splitting the batch changes no bit of the forward pass.
  EXPECT_EQ(run(1).first, run(2).first);
}

TEST(Conv2dBatched, GradientsMatchFiniteDifferencesWithAPool) {
  core::Rng rng(9);
  Conv2dLayer layer(paddedStrided());
  BoundLayer bound(layer, rng);
  WorkerPool pool(2);
  layer.setWorkers(&pool);
  const auto errors = checkGradients(layer, bound.parameters, bound.gradients, randomMatrix(layer.inputSize(), 4, rng),
                                     false, 1e-2f, rng);
  EXPECT_LT(errors.input, kGradientTolerance);
  EXPECT_LT(errors.parameters, kGradientTolerance);
}

TEST(Conv2dBatched, SkipsTheInputGradientWhenNotNeededButKeepsTheParameterGradients) {
  core::Rng rng(10);
  Conv2dLayer full(paddedStrided()), skipping(paddedStrided());
  BoundLayer a(full, rng);
  skipping.bindParameters(a.parameters.data(), a.gradients.data());
  skipping.setInputGradientNeeded(false);
  const Matrix x = randomMatrix(full.inputSize(), 3, rng);
  const Matrix g = randomMatrix(full.outputSize(), 3, rng);
  full.forward(x, true);
  full.backward(g);
  const Vector expected = a.gradients;
  a.gradients.setZero();
  skipping.forward(x, true);
  EXPECT_EQ(skipping.backward(g).rows(), 0);
  EXPECT_EQ(a.gradients, expected);
}

TEST(LinearBatched, ThreadsSplitWideLayersAndAgreeWithOneThread) {
  const int inputs = 256, outputs = LinearLayer::kParallelWeights / 256;
  auto run = [&](int threads) {
    core::Rng rng(11);
    LinearLayer layer(inputs, outputs);
    BoundLayer bound(layer, rng);
    WorkerPool pool(threads);
    layer.setWorkers(&pool);
    const Matrix x = randomMatrix(inputs, 10, rng);
    const Matrix g = randomMatrix(outputs, 10, rng);
    Matrix y = layer.forward(x, true);
    Matrix dx = layer.backward(g);
    Vector gradients = bound.gradients;
    return std::tuple{y, dx, gradients};
  };
  const auto [y1, dx1, g1] = run(1);
  const auto [y2, dx2, g2] = run(2);
  EXPECT_TRUE(y1.isApprox(y2, 1e-6f));
  EXPECT_TRUE(dx1.isApprox(dx2, 1e-6f));
  EXPECT_TRUE(g1.isApprox(g2, 1e-5f));
  EXPECT_EQ(std::get<2>(run(2)), g2);
}

TEST(WorkerPool, SharesCoverTheRangeInOrder) {
  for (int parts : {1, 2, 3, 7})
    for (Eigen::Index total : {0, 1, 5, 64}) {
      Eigen::Index next = 0;
      for (int part = 0; part < parts; ++part) {
        const auto [begin, end] = shareOf(total, parts, part);
        EXPECT_EQ(begin, next);
        EXPECT_LE(end - begin, total / parts + 1);
        next = end;
      }
      EXPECT_EQ(next, total);
    }
  WorkerPool pool(3);
  std::vector<int> seen(3, 0);
  for (int round = 0; round < 100; ++round) pool.run([&](int part) { ++seen[static_cast<std::size_t>(part)]; });
  EXPECT_EQ(seen, (std::vector<int>{100, 100, 100}));
}

}  // namespace
}  // namespace dojo::nn
