#pragma once
// The convolutional trunk of a pixel learner as one layer: CNN features of the image part of an
// observation, followed by its non-image features passed through unchanged.

#include <vector>

#include "core/nn/conv2d_layer.h"

namespace dojo::nn {

/// One convolution of a trunk: filters, square kernel and stride, valid padding.
struct ConvSpec {
  int filters = 32;
  int kernel = 8;
  int stride = 4;
  bool operator==(const ConvSpec&) const = default;
};

/// Geometry and architecture of an ImageFeaturesLayer.
struct ImageFeaturesSpec {
  /// The observation as an image: channels · height · width values, channel-major.
  int channels = 1;
  int height = 1;
  int width = 1;
  /// The leading channels the CNN sees (1 ≤ imageChannels ≤ channels).
  int imageChannels = 1;
  /// Flat input indices whose values follow the CNN features, in this order (the "extra features").
  std::vector<int> extraIndices;
  /// The convolutions, each followed by ReLU.
  std::vector<ConvSpec> conv;
  /// Width of the fully connected ReLU layer after the flattened convolutions.
  int featuresDim = 512;
  /// Factor applied to the image before the first convolution (1/255 turns 8-bit pixels into [0, 1],
  /// as SB3's image normalization); the extra inputs are passed unscaled.
  float inputScale = 1.0f;
  bool operator==(const ImageFeaturesSpec&) const = default;
};

/// (× inputScale), conv → ReLU per ConvSpec, flatten, Linear → ReLU (featuresDim), then the extra inputs appended:
/// output = [features; x[extraIndices]]. Its parameters are the inner layers' in order, inside the
/// slice the owning network binds. Invalid geometry (a convolution that does not fit, an extra index
/// outside the input) throws core::InputError naming the key.
class ImageFeaturesLayer final : public Layer {
 public:
  explicit ImageFeaturesLayer(const ImageFeaturesSpec& spec);

  std::string kind() const override { return "image_features"; }
  int inputSize() const override { return m_spec.channels * m_spec.height * m_spec.width; }
  int outputSize() const override { return m_spec.featuresDim + static_cast<int>(m_spec.extraIndices.size()); }
  int parameterCount() const override;
  void bindParameters(float* values, float* gradients) override;
  /// PyTorch's default initialization for every inner layer (as SB3's NatureCNN), in layer order.
  void initialize(core::Rng& rng, Init scheme, float gain) override;

  const Matrix& forward(const Matrix& input, bool training) override;
  const Matrix& backward(const Matrix& gradOutput) override;

  /// The spec is the state: a checkpoint of another architecture with equal sizes is rejected.
  void saveState(core::BinaryWriter& out) const override;
  void loadState(core::BinaryReader& in) override;
  std::unique_ptr<Layer> cloneShape() const override;
  void setWorkers(WorkerPool* pool) override;
  void setInputGradientNeeded(bool needed) override;

  const ImageFeaturesSpec& spec() const { return m_spec; }
  /// The inner layers (convolutions, activations, the linear layer), in order.
  const std::vector<std::unique_ptr<Layer>>& layers() const { return m_layers; }
  /// Multiply-accumulates of one forward pass per sample (convolutions and the linear layer).
  long long forwardMacs() const;

 private:
  ImageFeaturesSpec m_spec;
  std::vector<std::unique_ptr<Layer>> m_layers;
  bool m_inputGradientNeeded = true;
  Matrix m_image;         // the leading imageChannels of the input (scaled), when not the input itself
  Matrix m_gradFeatures;  // the CNN rows of the output gradient
  Matrix m_output;
  Matrix m_gradInput;
};

/// The named convolution stacks: "nature_cnn" (Mnih et al. 2015: 32@8×8 s4, 64@4×4 s2, 64@3×3 s1),
/// "mnih2013" (16@8×8 s4, 32@4×4 s2) and "seed_pong" (16@8×8 s8, 32@4×4 s4).
std::vector<ConvSpec> convPreset(const std::string& name);

}  // namespace dojo::nn
