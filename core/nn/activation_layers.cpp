// Element-wise activations. Each keeps its output (tanh, sigmoid, ReLU need only y for the derivative;
// Swish keeps x and σ(x) as well)
// and writes the input gradient into a member buffer that is resized only when the batch size changes.
#include "core/nn/activation_layers.h"

#include <cmath>
#include <stdexcept>

#include "core/base/input_error.h"

namespace dojo::nn {

ActivationLayer::ActivationLayer(int features) : m_features(features) {
  if (features <= 0) throw std::invalid_argument("activation layer: feature count must be positive");
}

const Matrix& TanhLayer::forward(const Matrix& input, bool) {
  m_output.resize(input.rows(), input.cols());
  m_output.array() = input.array().tanh();
  return m_output;
}

const Matrix& TanhLayer::backward(const Matrix& gradOutput) {
  // d tanh(x) / dx = 1 − tanh(x)².
  m_gradInput.resize(gradOutput.rows(), gradOutput.cols());
  m_gradInput.array() = gradOutput.array() * (1.0f - m_output.array().square());
  return m_gradInput;
}

std::unique_ptr<Layer> TanhLayer::cloneShape() const { return std::make_unique<TanhLayer>(m_features); }

const Matrix& ReluLayer::forward(const Matrix& input, bool) {
  m_output.resize(input.rows(), input.cols());
  m_output.array() = input.array().max(0.0f);
  return m_output;
}

const Matrix& ReluLayer::backward(const Matrix& gradOutput) {
  // The gradient passes where the output is positive.
  m_gradInput.resize(gradOutput.rows(), gradOutput.cols());
  m_gradInput.array() = (m_output.array() > 0.0f).select(gradOutput.array(), 0.0f);
  return m_gradInput;
}

std::unique_ptr<Layer> ReluLayer::cloneShape() const { return std::make_unique<ReluLayer>(m_features); }

LeakyReluLayer::LeakyReluLayer(int features, float slope) : ActivationLayer(features), m_slope(slope) {
  if (!std::isfinite(slope)) throw std::invalid_argument("leaky_relu: the slope must be finite");
}

const Matrix& LeakyReluLayer::forward(const Matrix& input, bool) {
  // Keep x: the derivative depends on its sign (the output's sign is the same only for slope > 0).
  m_input.resize(input.rows(), input.cols());
  m_input = input;
  m_output.resize(input.rows(), input.cols());
  m_output.array() = (input.array() > 0.0f).select(input.array(), m_slope * input.array());
  return m_output;
}

const Matrix& LeakyReluLayer::backward(const Matrix& gradOutput) {
  // dx = g where x > 0, slope·g elsewhere.
  m_gradInput.resize(gradOutput.rows(), gradOutput.cols());
  m_gradInput.array() = (m_input.array() > 0.0f).select(gradOutput.array(), m_slope * gradOutput.array());
  return m_gradInput;
}

void LeakyReluLayer::saveState(core::BinaryWriter& out) const { out.write<float>(m_slope); }

void LeakyReluLayer::loadState(core::BinaryReader& in) {
  // The slope is part of the architecture: another slope is a different network.
  const auto slope = in.read<float>();
  if (slope != m_slope)
    throw core::InputError({in.source()}, "network architecture mismatch: leaky_relu slope is " +
                                              std::to_string(slope) + " in the file, " + std::to_string(m_slope) +
                                              " here");
}

std::unique_ptr<Layer> LeakyReluLayer::cloneShape() const {
  return std::make_unique<LeakyReluLayer>(m_features, m_slope);
}

const Matrix& SigmoidLayer::forward(const Matrix& input, bool) {
  m_output.resize(input.rows(), input.cols());
  m_output.array() = input.array().logistic();
  return m_output;
}

const Matrix& SigmoidLayer::backward(const Matrix& gradOutput) {
  // d σ(x) / dx = σ(x)·(1 − σ(x)).
  m_gradInput.resize(gradOutput.rows(), gradOutput.cols());
  m_gradInput.array() = gradOutput.array() * m_output.array() * (1.0f - m_output.array());
  return m_gradInput;
}

std::unique_ptr<Layer> SigmoidLayer::cloneShape() const { return std::make_unique<SigmoidLayer>(m_features); }

const Matrix& SwishLayer::forward(const Matrix& input, bool) {
  // Keep x and σ(x): the derivative needs both.
  m_input.resize(input.rows(), input.cols());
  m_sigmoid.resize(input.rows(), input.cols());
  m_output.resize(input.rows(), input.cols());
  m_input = input;
  m_sigmoid.array() = input.array().logistic();
  m_output.array() = m_input.array() * m_sigmoid.array();
  return m_output;
}

const Matrix& SwishLayer::backward(const Matrix& gradOutput) {
  // d (x·σ(x)) / dx = σ(x) + x·σ(x)·(1 − σ(x)).
  m_gradInput.resize(gradOutput.rows(), gradOutput.cols());
  m_gradInput.array() = gradOutput.array() * m_sigmoid.array() * (1.0f + m_input.array() * (1.0f - m_sigmoid.array()));
  return m_gradInput;
}

std::unique_ptr<Layer> SwishLayer::cloneShape() const { return std::make_unique<SwishLayer>(m_features); }

const Matrix& IdentityLayer::forward(const Matrix& input, bool) {
  m_output.resize(input.rows(), input.cols());
  m_output = input;
  return m_output;
}

const Matrix& IdentityLayer::backward(const Matrix& gradOutput) {
  m_gradInput.resize(gradOutput.rows(), gradOutput.cols());
  m_gradInput = gradOutput;
  return m_gradInput;
}

std::unique_ptr<Layer> IdentityLayer::cloneShape() const { return std::make_unique<IdentityLayer>(m_features); }

}  // namespace dojo::nn
