#pragma once
// Optimizers over a flat parameter vector: SGD (with momentum), Adam and AdamW.

#include <memory>

#include "core/nn/layer.h"

namespace dojo::nn {

/// Settings shared by the optimizers.
struct OptimizerOptions {
  enum class Kind { Sgd, Adam, AdamW };
  Kind kind = Kind::Adam;
  /// Step size.
  double learningRate = 3e-4;
  /// SGD momentum (0 disables it).
  double momentum = 0.0;
  double beta1 = 0.9;
  double beta2 = 0.999;
  /// Adam's ε; PyTorch's default is 1e-8, SB3's PPO uses 1e-5.
  double epsilon = 1e-8;
  /// L2 penalty (Sgd, Adam: added to the gradient) or decoupled decay (AdamW).
  double weightDecay = 0.0;
};

/// Updates parameters from gradients; keeps its moments for exact resume.
class Optimizer {
 public:
  /// Creates an optimizer for `parameterCount` parameters.
  Optimizer(const OptimizerOptions& options, int parameterCount);
  /// One update: parameters ← parameters − step(gradients). Allocates nothing.
  void step(Vector& parameters, const Vector& gradients);
  /// Changes the learning rate (for schedules and live edits).
  void setLearningRate(double learningRate) { m_options.learningRate = learningRate; }
  double learningRate() const { return m_options.learningRate; }
  const OptimizerOptions& options() const { return m_options; }
  /// Moments and step count.
  void save(core::BinaryWriter& out) const;
  void load(core::BinaryReader& in);

 private:
  OptimizerOptions m_options;
  Vector m_first;   // momentum or Adam's first moment
  Vector m_second;  // Adam's second moment
  long long m_steps = 0;
};

/// Scales gradients so their global L2 norm is at most maxNorm; returns the norm before clipping.
float clipGradientNorm(Vector& gradients, float maxNorm);

}  // namespace dojo::nn
