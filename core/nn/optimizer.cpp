// First-order optimizers over a flat parameter vector, with PyTorch's update rules:
//   1. SGD (torch.optim.SGD, dampening 0): g ← ∇ + λ·p; with momentum μ, b ← μ·b + g (b starts at 0, so the
//      first step gives b = g as PyTorch); p ← p − lr·b.
//   2. Adam (Kingma & Ba 2015, "Adam: A Method for Stochastic Optimization"; torch.optim.Adam): g ← ∇ + λ·p;
//      m ← β₁m + (1 − β₁)g; v ← β₂v + (1 − β₂)g²; p ← p − (lr / (1 − β₁ᵗ)) · m / (√v / √(1 − β₂ᵗ) + ε).
//   3. AdamW (Loshchilov & Hutter 2019, "Decoupled Weight Decay Regularization"; torch.optim.AdamW): first
//      p ← p·(1 − lr·λ), then the Adam step on the plain gradient.
//   4. Bias corrections are computed in double from the step count; the vector updates are single Eigen
//      expressions, so a step allocates nothing.
//   5. clipGradientNorm as torch.nn.utils.clip_grad_norm_: scale by maxNorm / (‖g‖ + 1e-6) when below 1.
#include "core/nn/optimizer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/base/input_error.h"

namespace dojo::nn {

Optimizer::Optimizer(const OptimizerOptions& options, int parameterCount) : m_options(options) {
  if (parameterCount < 0) throw std::invalid_argument("Optimizer: negative parameter count");
  m_first = Vector::Zero(parameterCount);
  if (options.kind != OptimizerOptions::Kind::Sgd) m_second = Vector::Zero(parameterCount);
}

void Optimizer::step(Vector& parameters, const Vector& gradients) {
  if (parameters.size() != m_first.size() || gradients.size() != m_first.size())
    throw std::invalid_argument("Optimizer::step: expected " + std::to_string(m_first.size()) + " parameters, got " +
                                std::to_string(parameters.size()) + " values and " + std::to_string(gradients.size()) +
                                " gradients");
  ++m_steps;
  const auto lr = static_cast<float>(m_options.learningRate);
  const auto decay = static_cast<float>(m_options.weightDecay);

  if (m_options.kind == OptimizerOptions::Kind::Sgd) {
    // Plain or momentum SGD on the L2-penalized gradient.
    if (m_options.momentum == 0.0) {
      parameters -= lr * (gradients + decay * parameters);
    } else {
      m_first = static_cast<float>(m_options.momentum) * m_first + gradients + decay * parameters;
      parameters -= lr * m_first;
    }
    return;
  }

  // Bias corrections for step t.
  const double t = static_cast<double>(m_steps);
  const auto beta1 = static_cast<float>(m_options.beta1);
  const auto beta2 = static_cast<float>(m_options.beta2);
  const auto stepSize = static_cast<float>(m_options.learningRate / (1.0 - std::pow(m_options.beta1, t)));
  const auto inverseCorrection2 = static_cast<float>(1.0 / std::sqrt(1.0 - std::pow(m_options.beta2, t)));
  const auto epsilon = static_cast<float>(m_options.epsilon);

  // Moments of the gradient: L2-coupled for Adam, decoupled decay of the parameters for AdamW.
  if (m_options.kind == OptimizerOptions::Kind::Adam && decay != 0.0f) {
    m_first = beta1 * m_first + (1.0f - beta1) * (gradients + decay * parameters);
    m_second.array() = beta2 * m_second.array() + (1.0f - beta2) * (gradients + decay * parameters).array().square();
  } else {
    if (m_options.kind == OptimizerOptions::Kind::AdamW && decay != 0.0f) parameters *= 1.0f - lr * decay;
    m_first = beta1 * m_first + (1.0f - beta1) * gradients;
    m_second.array() = beta2 * m_second.array() + (1.0f - beta2) * gradients.array().square();
  }

  // The bias-corrected step.
  parameters.array() -= stepSize * m_first.array() / (m_second.array().sqrt() * inverseCorrection2 + epsilon);
}

void Optimizer::save(core::BinaryWriter& out) const {
  out.write<std::int32_t>(static_cast<std::int32_t>(m_options.kind));
  out.write<std::int64_t>(m_steps);
  out.writeMatrix(m_first);
  if (m_options.kind != OptimizerOptions::Kind::Sgd) out.writeMatrix(m_second);
}

void Optimizer::load(core::BinaryReader& in) {
  // Read and validate everything before replacing the moments.
  const auto kind = in.read<std::int32_t>();
  if (kind != static_cast<std::int32_t>(m_options.kind))
    throw core::InputError({in.source()}, "optimizer mismatch: the file holds another optimizer kind");
  const auto steps = in.read<std::int64_t>();
  if (steps < 0) in.corrupt("negative optimizer step count");
  Vector first = in.readMatrix<Vector>(-1, 1);
  Vector second;
  if (m_options.kind != OptimizerOptions::Kind::Sgd) second = in.readMatrix<Vector>(-1, 1);
  if (first.size() != m_first.size() || second.size() != m_second.size())
    throw core::InputError({in.source()}, "optimizer mismatch: the file has moments for " +
                                              std::to_string(first.size()) + " parameters, this optimizer has " +
                                              std::to_string(m_first.size()));
  if ((second.array() < 0.0f).any()) in.corrupt("negative second moment");
  m_steps = steps;
  m_first = first;
  m_second = second;
}

float clipGradientNorm(Vector& gradients, float maxNorm) {
  const float norm = gradients.norm();
  const float scale = maxNorm / (norm + 1e-6f);
  if (scale < 1.0f) gradients *= scale;
  return norm;
}

}  // namespace dojo::nn
