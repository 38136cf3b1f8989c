// Fully connected layer. Forward and backward are single GEMMs written with noalias so Eigen evaluates
// them straight into the member buffers (or the bound gradient slices) without temporaries.
#include "core/nn/linear_layer.h"

#include <stdexcept>

#include "core/nn/initializers.h"

namespace dojo::nn {

LinearLayer::LinearLayer(int inputs, int outputs) : m_inputs(inputs), m_outputs(outputs) {
  if (inputs <= 0 || outputs <= 0) throw std::invalid_argument("LinearLayer: sizes must be positive");
}

void LinearLayer::bindParameters(float* values, float* gradients) {
  // W occupies the first outputs·inputs floats (column-major), b the next outputs.
  const int weightCount = m_outputs * m_inputs;
  new (&m_weight) Eigen::Map<Matrix>(values, m_outputs, m_inputs);
  new (&m_bias) Eigen::Map<Vector>(values + weightCount, m_outputs);
  new (&m_weightGradient) Eigen::Map<Matrix>(gradients, m_outputs, m_inputs);
  new (&m_biasGradient) Eigen::Map<Vector>(gradients + weightCount, m_outputs);
}

void LinearLayer::initialize(core::Rng& rng, Init scheme, float gain) {
  initializeAffine(m_weight, m_bias, m_inputs, m_outputs, scheme, gain, rng);
}

const Matrix& LinearLayer::forward(const Matrix& input, bool) {
  // y = W·x, then the bias broadcast over the batch.
  m_input = &input;
  m_output.resize(m_outputs, input.cols());
  m_output.noalias() = m_weight * input;
  m_output.colwise() += m_bias;
  return m_output;
}

const Matrix& LinearLayer::backward(const Matrix& gradOutput) {
  // Parameter gradients accumulate; the input gradient overwrites its buffer.
  m_weightGradient.noalias() += gradOutput * m_input->transpose();
  m_biasGradient.noalias() += gradOutput.rowwise().sum();
  m_gradInput.resize(m_inputs, gradOutput.cols());
  m_gradInput.noalias() = m_weight.transpose() * gradOutput;
  return m_gradInput;
}

std::unique_ptr<Layer> LinearLayer::cloneShape() const { return std::make_unique<LinearLayer>(m_inputs, m_outputs); }

}  // namespace dojo::nn
