// Optimizers against steps computed by hand from PyTorch's update rules; exact resume; gradient clipping.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/input_error.h"
#include "core/nn/optimizer.h"

namespace dojo::nn {
namespace {

Vector values(std::initializer_list<float> list) {
  Vector v(static_cast<Eigen::Index>(list.size()));
  Eigen::Index i = 0;
  for (float x : list) v(i++) = x;
  return v;
}

OptimizerOptions options(OptimizerOptions::Kind kind, double learningRate) {
  OptimizerOptions o;
  o.kind = kind;
  o.learningRate = learningRate;
  return o;
}

TEST(Optimizer, SgdStep) {
  Optimizer sgd(options(OptimizerOptions::Kind::Sgd, 0.1), 2);
  Vector p = values({1.0f, -2.0f});
  sgd.step(p, values({0.5f, 0.25f}));
  EXPECT_NEAR(p(0), 0.95f, 1e-7f);
  EXPECT_NEAR(p(1), -2.025f, 1e-7f);
}

TEST(Optimizer, SgdWithWeightDecayAddsTheL2Gradient) {
  OptimizerOptions o = options(OptimizerOptions::Kind::Sgd, 0.1);
  o.weightDecay = 0.1;
  Optimizer sgd(o, 2);
  Vector p = values({1.0f, -2.0f});
  sgd.step(p, values({0.5f, 0.25f}));  // g + 0.1·p = (0.6, 0.05)
  EXPECT_NEAR(p(0), 0.94f, 1e-7f);
  EXPECT_NEAR(p(1), -2.005f, 1e-7f);
}

TEST(Optimizer, SgdMomentumStartsFromTheFirstGradient) {
  OptimizerOptions o = options(OptimizerOptions::Kind::Sgd, 0.1);
  o.momentum = 0.9;
  Optimizer sgd(o, 2);
  Vector p = values({1.0f, -2.0f});
  const Vector g = values({0.5f, 0.25f});
  sgd.step(p, g);  // buffer = g
  sgd.step(p, g);  // buffer = 0.9·g + g = 1.9·g
  EXPECT_NEAR(p(0), 1.0f - 0.1f * 0.5f * 2.9f, 1e-6f);
  EXPECT_NEAR(p(1), -2.0f - 0.1f * 0.25f * 2.9f, 1e-6f);
}

TEST(Optimizer, AdamBiasCorrectedSteps) {
  Optimizer adam(options(OptimizerOptions::Kind::Adam, 0.1), 1);
  Vector p = values({1.0f});
  // Step 1: m̂ = g, v̂ = g², so the step is lr·sign(g).
  adam.step(p, values({0.5f}));
  EXPECT_NEAR(p(0), 0.9f, 1e-6f);
  // Step 2 (g = −1): m = −0.055, v = 0.00124975; m̂ = m / 0.19, v̂ = v / 0.001999.
  adam.step(p, values({-1.0f}));
  EXPECT_NEAR(p(0), 0.9366103542f, 2e-6f);
}

TEST(Optimizer, AdamWeightDecayIsAddedToTheGradient) {
  OptimizerOptions o = options(OptimizerOptions::Kind::Adam, 0.1);
  o.weightDecay = 0.1;
  Optimizer adam(o, 1);
  Vector p = values({1.0f});
  adam.step(p, values({0.5f}));   // effective gradient 0.6
  adam.step(p, values({-1.0f}));  // effective gradient −1 + 0.1·0.9 = −0.91
  EXPECT_NEAR(p(0), 0.9252635194f, 2e-6f);
}

TEST(Optimizer, AdamWDecaysParametersBeforeTheAdamStep) {
  OptimizerOptions o = options(OptimizerOptions::Kind::AdamW, 0.1);
  o.weightDecay = 0.1;
  Optimizer adamw(o, 1);
  Vector p = values({1.0f});
  adamw.step(p, values({0.5f}));  // 1·(1 − 0.01) − 0.1
  EXPECT_NEAR(p(0), 0.89f, 1e-6f);
  adamw.step(p, values({-1.0f}));
  EXPECT_NEAR(p(0), 0.9177103542f, 2e-6f);
}

TEST(Optimizer, SaveLoadResumesExactly) {
  for (auto kind : {OptimizerOptions::Kind::Sgd, OptimizerOptions::Kind::Adam, OptimizerOptions::Kind::AdamW}) {
    OptimizerOptions o = options(kind, 0.01);
    o.momentum = 0.9;
    o.weightDecay = 0.01;
    Optimizer first(o, 3);
    Vector p = values({0.1f, 0.2f, 0.3f});
    for (int i = 0; i < 3; ++i) first.step(p, values({0.3f, -0.2f, 0.1f * i}));

    core::BinaryWriter out;
    first.save(out);
    Optimizer second(o, 3);
    core::BinaryReader in(out.bytes(), "opt.bin");
    second.load(in);
    EXPECT_TRUE(in.atEnd());
    Vector q = p;
    first.step(p, values({0.5f, 0.5f, -0.5f}));
    second.step(q, values({0.5f, 0.5f, -0.5f}));
    EXPECT_EQ(p, q);
  }
}

TEST(Optimizer, LoadRejectsMismatchesAndTruncation) {
  Optimizer adam(options(OptimizerOptions::Kind::Adam, 0.01), 3);
  core::BinaryWriter out;
  adam.save(out);
  Optimizer bigger(options(OptimizerOptions::Kind::Adam, 0.01), 4);
  core::BinaryReader in(out.bytes(), "opt.bin");
  EXPECT_THROW(bigger.load(in), core::InputError);
  Optimizer sgd(options(OptimizerOptions::Kind::Sgd, 0.01), 3);
  core::BinaryReader in2(out.bytes(), "opt.bin");
  EXPECT_THROW(sgd.load(in2), core::InputError);
  for (std::size_t length = 0; length < out.bytes().size(); ++length) {
    core::BinaryReader cut(out.bytes().substr(0, length), "opt.bin");
    EXPECT_THROW(adam.load(cut), core::InputError);
  }
  Vector p(2);
  EXPECT_THROW(adam.step(p, Vector::Zero(2)), std::invalid_argument);
}

TEST(Optimizer, LearningRateCanChange) {
  Optimizer sgd(options(OptimizerOptions::Kind::Sgd, 0.1), 1);
  sgd.setLearningRate(0.5);
  EXPECT_EQ(sgd.learningRate(), 0.5);
  Vector p = values({1.0f});
  sgd.step(p, values({1.0f}));
  EXPECT_NEAR(p(0), 0.5f, 1e-7f);
}

TEST(ClipGradientNorm, ScalesOnlyWhenAboveTheLimit) {
  Vector g = values({3.0f, 4.0f});
  EXPECT_FLOAT_EQ(clipGradientNorm(g, 1.0f), 5.0f);
  // As torch.nn.utils.clip_grad_norm_: scale maxNorm / (norm + 1e-6).
  EXPECT_NEAR(g(0), 3.0f / (5.0f + 1e-6f), 1e-7f);
  EXPECT_NEAR(g.norm(), 1.0f, 1e-6f);
  Vector small = values({0.3f, 0.4f});
  EXPECT_FLOAT_EQ(clipGradientNorm(small, 1.0f), 0.5f);
  EXPECT_EQ(small, values({0.3f, 0.4f}));
}

}  // namespace
}  // namespace dojo::nn
