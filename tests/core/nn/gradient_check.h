#pragma once
// Shared helpers for the nn tests: seeded random matrices and central-difference gradient checks.

#include <algorithm>
#include <cmath>

#include "core/base/rng.h"
#include "core/nn/layer.h"

namespace dojo::nn::testing {

/// Matrix with entries U(−scale, scale) from `rng`.
inline Matrix randomMatrix(Eigen::Index rows, Eigen::Index cols, core::Rng& rng, double scale = 1.0) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-scale, scale));
  return m;
}

/// Σ weights ⊙ output, summed in double: the scalar loss whose gradient with respect to output is `weights`.
inline double projected(const Matrix& output, const Matrix& weights) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < output.size(); ++i)
    sum += static_cast<double>(output.data()[i]) * static_cast<double>(weights.data()[i]);
  return sum;
}

/// Largest |analytic − numeric| / (1 + |numeric|) for the input and for the parameters.
struct GradientErrors {
  double input = 0.0;
  double parameters = 0.0;
};

/// Compares backward() of `model` (anything with forward(x, training) and backward(g), such as a Layer or a
/// Network) with central differences of L = Σ R ⊙ model(x), perturbing x and every entry of `parameters`;
/// `gradients` must be the vector the model accumulates its parameter gradients into.
template <class Model>
GradientErrors checkGradients(Model& model, Vector& parameters, Vector& gradients, const Matrix& input, bool training,
                              float step, core::Rng& rng) {
  GradientErrors errors;
  Matrix x = input;
  const Matrix projection = randomMatrix(model.outputSize(), x.cols(), rng);
  auto loss = [&](const Matrix& at) { return projected(model.forward(at, training), projection); };

  // Analytic gradients from one forward/backward.
  gradients.setZero();
  model.forward(x, training);
  const Matrix inputGradient = model.backward(projection);
  const Vector parameterGradient = gradients;

  auto relative = [](double analytic, double numeric) {
    return std::abs(analytic - numeric) / (1.0 + std::abs(numeric));
  };
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const float saved = x.data()[i];
    x.data()[i] = saved + step;
    const double plus = loss(x);
    x.data()[i] = saved - step;
    const double minus = loss(x);
    x.data()[i] = saved;
    errors.input = std::max(errors.input, relative(inputGradient.data()[i], (plus - minus) / (2.0 * step)));
  }
  for (Eigen::Index i = 0; i < parameters.size(); ++i) {
    const float saved = parameters(i);
    parameters(i) = saved + step;
    const double plus = loss(x);
    parameters(i) = saved - step;
    const double minus = loss(x);
    parameters(i) = saved;
    errors.parameters = std::max(errors.parameters, relative(parameterGradient(i), (plus - minus) / (2.0 * step)));
  }
  return errors;
}

/// Binds a standalone layer to its own parameter and gradient vectors and fills the parameters with U(±scale).
struct BoundLayer {
  Vector parameters;
  Vector gradients;
  BoundLayer(Layer& layer, core::Rng& rng, double scale = 1.0)
      : parameters(randomMatrix(layer.parameterCount(), 1, rng, scale)),
        gradients(Vector::Zero(layer.parameterCount())) {
    layer.bindParameters(parameters.data(), gradients.data());
  }
};

/// Gradient tolerance for single-precision forward passes with the step used in these tests.
inline constexpr double kGradientTolerance = 2e-3;

}  // namespace dojo::nn::testing
