#pragma once
// The depth autoencoder of the grasping spec (gripper-spec §2, Breyer's): a strided conv encoder to a
// small latent and its mirror-image decoder, as two Networks.

#include "core/nn/network.h"

namespace dojo::nn {

/// Shape of the autoencoder. The spec's: 64 × 64 × 1 depth, three 32-filter 'same' convolutions of
/// 7, 5 and 3 pixels at stride 2 (8 × 8 × 32 = 2048 values), a 100-d latent, LeakyReLU 0.1.
struct AutoencoderSpec {
  /// Input image height and width in pixels; both divisible by 8.
  int height = 64;
  int width = 64;
  /// Input channels (1: depth).
  int channels = 1;
  /// Filters of every convolution.
  int filters = 32;
  /// Latent features (the encoder's output).
  int latent = 100;
  /// Negative-side slope of every LeakyReLU.
  float slope = 0.1f;

  /// Values per input image, channels · height · width.
  int imageSize() const { return channels * height * width; }
  /// Values of the bottleneck before the dense layer: filters · (height / 8) · (width / 8).
  int bottleneckSize() const { return filters * (height / 8) * (width / 8); }
};

/// The three kernels of the encoder, outermost first (the decoder uses them in reverse).
inline constexpr int kAutoencoderKernels[3] = {7, 5, 3};

/// Throws std::invalid_argument when a size is not positive or height/width are not multiples of 8.
void validateAutoencoderSpec(const AutoencoderSpec& spec);

/// Conv k7 s2 → LeakyReLU → conv k5 s2 → LeakyReLU → conv k3 s2 → LeakyReLU ('same' padding), then
/// linear → latent → LeakyReLU. PyTorch-default initialization from `rng`.
Network makeEncoder(const AutoencoderSpec& spec, core::Rng& rng);

/// linear latent → bottleneck → LeakyReLU (read as filters × H/8 × W/8), then three times 2× nearest
/// upsampling and a 'same' stride-1 conv (k3, k5, k7; LeakyReLU after the first two, the last one
/// linear with `channels` filters).
Network makeDecoder(const AutoencoderSpec& spec, core::Rng& rng);

}  // namespace dojo::nn
