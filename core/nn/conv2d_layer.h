#pragma once
// 2-D convolution over images stored one per column, channel-major (as a flattened NCHW sample).

#include "core/nn/layer.h"

namespace dojo::nn {

/// Geometry of a convolution; every field is a count of pixels or channels.
struct Conv2dShape {
  /// Input channels (≥ 1).
  int inChannels = 1;
  /// Input image height and width in pixels (≥ 1).
  int inHeight = 1;
  int inWidth = 1;
  /// Output channels, i.e. filters (≥ 1).
  int outChannels = 1;
  /// Square kernel side in pixels (≥ 1).
  int kernel = 3;
  /// Step between kernel positions in pixels (≥ 1).
  int stride = 1;
  /// Zero padding added on every border in pixels (≥ 0).
  int padding = 0;

  /// The padding of a 'same' convolution for an odd `kernel`: kernel / 2 on every border, so the
  /// output is ceil(in / stride) pixels (Keras' 'same' puts the odd extra pixel of an even input at
  /// the bottom and right instead; the sizes agree, the windows of strided layers shift by one).
  static int samePadding(int kernel) { return kernel / 2; }

  /// Output height and width: (in + 2·padding − kernel) / stride + 1.
  int outHeight() const { return (inHeight + 2 * padding - kernel) / stride + 1; }
  int outWidth() const { return (inWidth + 2 * padding - kernel) / stride + 1; }
  /// Values per input sample, channels · height · width.
  int inputSize() const { return inChannels * inHeight * inWidth; }
  /// Values per output sample.
  int outputSize() const { return outChannels * outHeight() * outWidth(); }
  /// Inputs seen by one output value, channels · kernel².
  int patchSize() const { return inChannels * kernel * kernel; }
};

/// Convolution (cross-correlation, as torch.nn.Conv2d) computed by im2col and one GEMM over the whole
/// minibatch (one per thread share when a WorkerPool is set). A sample
/// is a column holding channel c, row y, column x at c·H·W + y·W + x, for input and output alike. Parameters
/// are the filter matrix W (outChannels × inChannels·kernel², column-major, patch index (c·k + ky)·k + kx)
/// followed by one bias per output channel.
class Conv2dLayer final : public Layer {
 public:
  /// Creates an unbound layer; an invalid shape (non-positive sizes, kernel larger than the padded image)
  /// throws std::invalid_argument.
  explicit Conv2dLayer(const Conv2dShape& shape);

  std::string kind() const override { return "conv2d"; }
  int inputSize() const override { return m_shape.inputSize(); }
  int outputSize() const override { return m_shape.outputSize(); }
  int parameterCount() const override;
  void bindParameters(float* values, float* gradients) override;
  /// Initializes W with fan_in = inChannels·kernel² and fan_out = outChannels·kernel², as PyTorch.
  void initialize(core::Rng& rng, Init scheme, float gain) override;

  const Matrix& forward(const Matrix& input, bool training) override;
  /// Adds dW += Σ_samples dYᵀ·patches and db += Σ dY, and returns the input gradient (col2im of dY·W).
  const Matrix& backward(const Matrix& gradOutput) override;
  /// Splits the minibatch into pool->size() contiguous shares (im2col, GEMMs and col2im per share; the
  /// weight-gradient shares are summed in share order).
  void setWorkers(WorkerPool* pool) override { m_workers = pool; }
  void setInputGradientNeeded(bool needed) override { m_inputGradientNeeded = needed; }

  /// The geometry is the layer's state: a checkpoint with another geometry of equal sizes is rejected.
  void saveState(core::BinaryWriter& out) const override;
  void loadState(core::BinaryReader& in) override;
  std::unique_ptr<Layer> cloneShape() const override;

  /// The layer's geometry.
  const Conv2dShape& shape() const { return m_shape; }
  /// The filters (outChannels × inChannels·kernel²) and biases, viewing the bound parameter vector.
  const Eigen::Map<Matrix>& weight() const { return m_weight; }
  const Eigen::Map<Vector>& bias() const { return m_bias; }

 private:
  // im2col / col2im of one sample whose patch matrix has its rows `stride` apart per column.
  void gatherPatches(const float* image, float* patches, Eigen::Index stride) const;
  void scatterPatches(const float* patches, Eigen::Index stride, float* image) const;
  void forwardShare(const Matrix& input, Eigen::Index begin, Eigen::Index end);
  void backwardShare(const Matrix& gradOutput, Eigen::Index begin, Eigen::Index end, int share);

  Conv2dShape m_shape;
  Eigen::Map<Matrix> m_weight{nullptr, 0, 0};
  Eigen::Map<Vector> m_bias{nullptr, 0};
  Eigen::Map<Matrix> m_weightGradient{nullptr, 0, 0};
  Eigen::Map<Vector> m_biasGradient{nullptr, 0};
  WorkerPool* m_workers = nullptr;
  bool m_inputGradientNeeded = true;
  // Batched im2col: row b·positions + p of every (positions · batch) × … matrix is position p of sample b.
  Matrix m_patches;         // (positions · batch) × patchSize
  Matrix m_rowOutput;       // (positions · batch) × outChannels, the GEMM result before the NCHW reorder
  Matrix m_rowGradient;     // the output gradient in the same row layout
  Matrix m_patchGradient;   // (positions · batch) × patchSize
  Matrix m_shareGradients;  // outChannels × (patchSize · shares): weight gradient of shares 1…
  Matrix m_output;
  Matrix m_gradInput;
};

}  // namespace dojo::nn
