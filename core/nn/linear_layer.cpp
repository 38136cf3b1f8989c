// Fully connected layer. Forward and backward are single GEMMs written with noalias so Eigen evaluates
// them straight into the member buffers (or the bound gradient slices) without temporaries. A wide layer
// with a worker pool cuts the batch into contiguous column shares: each share computes its own output
// and input-gradient columns, share 0 adds its dW into the gradient vector, the others into their own
// blocks, which are then added in share order (deterministic for a fixed pool size).
#include "core/nn/linear_layer.h"

#include <algorithm>
#include <stdexcept>

#include "core/nn/initializers.h"
#include "core/nn/worker_pool.h"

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

namespace {

// Output rows per GEMM of a wide layer: Eigen packs a 512 × 1024 weight block for a batch of 64 on the
// heap (beyond EIGEN_STACK_ALLOCATION_LIMIT); blocks of 256 rows stay on the stack.
constexpr Eigen::Index kRowBlock = 256;

// y = W·x for a layer wider than kRowBlock outputs, one row block at a time.
template <class Out, class In>
void multiplyInRowBlocks(Out&& y, const Eigen::Map<Matrix>& weight, const In& x) {
  for (Eigen::Index row = 0; row < weight.rows(); row += kRowBlock) {
    const Eigen::Index rows = std::min(kRowBlock, weight.rows() - row);
    y.middleRows(row, rows).noalias() = weight.middleRows(row, rows) * x;
  }
}

}  // namespace

bool LinearLayer::splits(Eigen::Index batch) const {
  return m_workers && m_workers->size() > 1 && batch >= 2 * m_workers->size() &&
         m_inputs * m_outputs >= kParallelWeights;
}

const Matrix& LinearLayer::forward(const Matrix& input, bool) {
  // y = W·x, then the bias broadcast over the batch.
  m_input = &input;
  m_output.resize(m_outputs, input.cols());
  if (!splits(input.cols())) {
    if (m_outputs <= kRowBlock)
      m_output.noalias() = m_weight * input;
    else
      multiplyInRowBlocks(m_output, m_weight, input);
    m_output.colwise() += m_bias;
    return m_output;
  }
  const int shares = m_workers->size();
  m_workers->run([&](int share) {
    const auto [begin, end] = shareOf(input.cols(), shares, share);
    auto y = m_output.middleCols(begin, end - begin);
    multiplyInRowBlocks(y, m_weight, input.middleCols(begin, end - begin));
    y.colwise() += m_bias;
  });
  return m_output;
}

const Matrix& LinearLayer::backward(const Matrix& gradOutput) {
  // Parameter gradients accumulate; the input gradient overwrites its buffer.
  const Eigen::Index batch = gradOutput.cols();
  m_gradInput.resize(m_inputGradientNeeded ? m_inputs : 0, batch);
  if (!splits(batch)) {
    m_weightGradient.noalias() += gradOutput * m_input->transpose();
    m_biasGradient.noalias() += gradOutput.rowwise().sum();
    if (m_inputGradientNeeded) m_gradInput.noalias() = m_weight.transpose() * gradOutput;
    return m_gradInput;
  }
  const int shares = m_workers->size();
  m_shareGradients.resize(m_outputs, static_cast<Eigen::Index>(m_inputs) * (shares - 1));
  m_workers->run([&](int share) {
    const auto [begin, end] = shareOf(batch, shares, share);
    const auto g = gradOutput.middleCols(begin, end - begin);
    if (share == 0) {
      m_weightGradient.noalias() += g * m_input->middleCols(begin, end - begin).transpose();
    } else {
      auto block = m_shareGradients.middleCols(static_cast<Eigen::Index>(m_inputs) * (share - 1), m_inputs);
      block.noalias() = g * m_input->middleCols(begin, end - begin).transpose();
    }
    if (m_inputGradientNeeded) m_gradInput.middleCols(begin, end - begin).noalias() = m_weight.transpose() * g;
  });
  for (int share = 1; share < shares; ++share)
    m_weightGradient += m_shareGradients.middleCols(static_cast<Eigen::Index>(m_inputs) * (share - 1), m_inputs);
  m_biasGradient.noalias() += gradOutput.rowwise().sum();
  return m_gradInput;
}

std::unique_ptr<Layer> LinearLayer::cloneShape() const {
  auto copy = std::make_unique<LinearLayer>(m_inputs, m_outputs);
  copy->m_inputGradientNeeded = m_inputGradientNeeded;
  return copy;
}

}  // namespace dojo::nn
