// Steady-state training allocates nothing: after a warm-up step, forward, loss, backward, clipping, the
// optimizer step and Polyak averaging make no heap allocation. This binary counts calls to malloc (which
// Eigen and operator new both use) by interposing it; sanitizer builds, which own malloc, skip the count.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "core/nn/image_features_layer.h"
#include "core/nn/linear_layer.h"
#include "core/nn/loss.h"
#include "core/nn/network.h"
#include "core/nn/optimizer.h"
#include "gradient_check.h"

#if defined(__SANITIZE_ADDRESS__)
#define DOJO_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DOJO_COUNT_MALLOC 0
#endif
#endif
#ifndef DOJO_COUNT_MALLOC
#define DOJO_COUNT_MALLOC 1
#endif

#if DOJO_COUNT_MALLOC
namespace {
std::atomic<long> g_mallocCalls{0};
}
extern "C" void* __libc_malloc(std::size_t size);
// Every malloc in the process comes here; the real allocator does the work.
extern "C" void* malloc(std::size_t size) {
  g_mallocCalls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace dojo::nn {
namespace {

using testing::randomMatrix;

void expectNoAllocation(Normalization normalization, Activation activation, OptimizerOptions::Kind kind) {
#if DOJO_COUNT_MALLOC
  core::Rng rng(1);
  MlpSpec spec;
  spec.inputSize = 8;
  spec.hidden = {64, 64};
  spec.outputSize = 2;
  spec.activation = activation;
  spec.normalization = normalization;
  Network network(spec, rng);
  Network target(network);
  OptimizerOptions options;
  options.kind = kind;
  options.momentum = 0.9;
  options.weightDecay = 0.01;
  Optimizer optimizer(options, static_cast<int>(network.parameters().size()));
  const Matrix input = randomMatrix(8, 32, rng);
  const Matrix labels = randomMatrix(2, 32, rng);
  Matrix gradient;

  auto trainStep = [&] {
    network.zeroGradients();
    mseLoss(network.forward(input, true), labels, gradient);
    network.backward(gradient);
    clipGradientNorm(network.gradients(), 0.5f);
    optimizer.step(network.parameters(), network.gradients());
    target.polyakUpdate(network, 0.005f);
    target.forward(input, false);
  };
  trainStep();  // warm-up sizes every buffer
  const long before = g_mallocCalls.load();
  for (int i = 0; i < 3; ++i) trainStep();
  EXPECT_EQ(g_mallocCalls.load() - before, 0);
#else
  GTEST_SKIP() << "malloc is owned by the sanitizer";
#endif
}

TEST(SteadyStateAllocation, PlainMlpWithAdam) {
  expectNoAllocation(Normalization::None, Activation::Tanh, OptimizerOptions::Kind::Adam);
}

TEST(SteadyStateAllocation, LayerNormMlpWithAdamW) {
  expectNoAllocation(Normalization::LayerNorm, Activation::Relu, OptimizerOptions::Kind::AdamW);
}

TEST(SteadyStateAllocation, BatchNormMlpWithSgd) {
  expectNoAllocation(Normalization::BatchNorm, Activation::Sigmoid, OptimizerOptions::Kind::Sgd);
}

// The Nature CNN trunk on 64×64 depth plus width, under a linear head, at batch 64 with `threads` threads.
void expectNoCnnAllocation(int threads) {
#if DOJO_COUNT_MALLOC
  core::Rng rng(3);
  ImageFeaturesSpec spec;
  spec.channels = 2;
  spec.height = spec.width = 64;
  spec.imageChannels = 1;
  spec.extraIndices = {64 * 64};
  spec.conv = convPreset("nature_cnn");
  Network network;
  network.setInputGradientNeeded(false);
  network.add(std::make_unique<ImageFeaturesLayer>(spec));
  network.add(std::make_unique<LinearLayer>(513, 2));
  for (const auto& layer : network.layers()) layer->initialize(rng, Init::TorchDefault, 1.0f);
  network.setWorkers(threads > 1 ? std::make_shared<WorkerPool>(threads) : nullptr);
  Network target(network);
  Optimizer optimizer(OptimizerOptions{}, static_cast<int>(network.parameters().size()));
  const Matrix input = randomMatrix(network.inputSize(), 64, rng);
  const Matrix labels = randomMatrix(2, 64, rng);
  Matrix gradient;
  auto trainStep = [&] {
    network.zeroGradients();
    mseLoss(network.forward(input, true), labels, gradient);
    network.backward(gradient);
    optimizer.step(network.parameters(), network.gradients());
    target.polyakUpdate(network, 0.005f);
    target.forward(input, false);
  };
  trainStep();
  const long before = g_mallocCalls.load();
  for (int i = 0; i < 2; ++i) trainStep();
  EXPECT_EQ(g_mallocCalls.load() - before, 0);
#else
  GTEST_SKIP() << "malloc is owned by the sanitizer";
#endif
}

TEST(SteadyStateAllocation, NatureCnnOneThread) { expectNoCnnAllocation(1); }

TEST(SteadyStateAllocation, NatureCnnTwoThreads) { expectNoCnnAllocation(2); }

TEST(SteadyStateAllocation, BuffersKeepTheirAddressesWhileTheBatchSizeStays) {
  core::Rng rng(2);
  MlpSpec spec;
  spec.inputSize = 4;
  spec.hidden = {16};
  spec.outputSize = 3;
  spec.normalization = Normalization::LayerNorm;
  Network network(spec, rng);
  const Matrix input = randomMatrix(4, 10, rng);
  const Matrix gradient = randomMatrix(3, 10, rng);
  const float* output = network.forward(input, true).data();
  const float* inputGradient = network.backward(gradient).data();
  EXPECT_EQ(network.forward(input, true).data(), output);
  EXPECT_EQ(network.backward(gradient).data(), inputGradient);
}

}  // namespace
}  // namespace dojo::nn
