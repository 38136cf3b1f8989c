#pragma once
// 2× nearest-neighbour upsampling of images stored one per column, channel-major (the gripper
// autoencoder's decoder, as Keras' UpSampling2D(2) and torch.nn.Upsample(scale_factor=2)).

#include "core/nn/layer.h"

namespace dojo::nn {

/// Every input pixel (c, y, x) becomes the 2 × 2 block (c, 2y..2y+1, 2x..2x+1) of the output, so a
/// C × H × W sample becomes C × 2H × 2W. No parameters; the geometry is the layer's state (saved and
/// checked on load). Backward sums each 2 × 2 block of the output gradient.
class Upsample2xLayer final : public Layer {
 public:
  /// `channels`, `height` and `width` of the input, all positive (else std::invalid_argument).
  Upsample2xLayer(int channels, int height, int width);

  std::string kind() const override { return "upsample2x"; }
  int inputSize() const override { return m_channels * m_height * m_width; }
  int outputSize() const override { return 4 * inputSize(); }

  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;
  void saveState(core::BinaryWriter& out) const override;
  void loadState(core::BinaryReader& in) override;
  std::unique_ptr<Layer> cloneShape() const override;

  /// Input channels, height and width.
  int channels() const { return m_channels; }
  int height() const { return m_height; }
  int width() const { return m_width; }

 private:
  int m_channels;
  int m_height;
  int m_width;
  Matrix m_output;
  Matrix m_gradInput;
};

}  // namespace dojo::nn
