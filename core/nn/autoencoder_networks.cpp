// The spec's encoder and decoder built layer by layer; every conv is 'same' (padding kernel / 2), so
// each stride-2 conv halves the image and each upsample + stride-1 conv doubles it back.
#include "core/nn/autoencoder_networks.h"

#include <stdexcept>

#include "core/nn/activation_layers.h"
#include "core/nn/conv2d_layer.h"
#include "core/nn/linear_layer.h"
#include "core/nn/upsample_layer.h"

namespace dojo::nn {

void validateAutoencoderSpec(const AutoencoderSpec& spec) {
  if (spec.height <= 0 || spec.width <= 0 || spec.height % 8 != 0 || spec.width % 8 != 0)
    throw std::invalid_argument("autoencoder: image height and width must be positive multiples of 8");
  if (spec.channels <= 0 || spec.filters <= 0 || spec.latent <= 0)
    throw std::invalid_argument("autoencoder: channels, filters and latent size must be positive");
}

namespace {

// Initializes the layers added since `first`, in order, from `rng`.
void initializeFrom(Network& network, std::size_t first, core::Rng& rng) {
  for (std::size_t i = first; i < network.layers().size(); ++i)
    network.layers()[i]->initialize(rng, Init::TorchDefault, 1.0f);
}

}  // namespace

Network makeEncoder(const AutoencoderSpec& spec, core::Rng& rng) {
  validateAutoencoderSpec(spec);
  Network network;
  // Three strided 'same' convolutions, each followed by a LeakyReLU.
  int channels = spec.channels, height = spec.height, width = spec.width;
  for (int kernel : kAutoencoderKernels) {
    const Conv2dShape shape{.inChannels = channels,
                            .inHeight = height,
                            .inWidth = width,
                            .outChannels = spec.filters,
                            .kernel = kernel,
                            .stride = 2,
                            .padding = Conv2dShape::samePadding(kernel)};
    network.add(std::make_unique<Conv2dLayer>(shape));
    network.add(std::make_unique<LeakyReluLayer>(shape.outputSize(), spec.slope));
    channels = spec.filters;
    height = shape.outHeight();
    width = shape.outWidth();
  }
  // The flattened bottleneck to the latent.
  network.add(std::make_unique<LinearLayer>(spec.bottleneckSize(), spec.latent));
  network.add(std::make_unique<LeakyReluLayer>(spec.latent, spec.slope));
  initializeFrom(network, 0, rng);
  return network;
}

Network makeDecoder(const AutoencoderSpec& spec, core::Rng& rng) {
  validateAutoencoderSpec(spec);
  Network network;
  // Dense back to the bottleneck, read channel-major as filters × H/8 × W/8.
  network.add(std::make_unique<LinearLayer>(spec.latent, spec.bottleneckSize()));
  network.add(std::make_unique<LeakyReluLayer>(spec.bottleneckSize(), spec.slope));
  // Upsample, then a stride-1 'same' conv, mirroring the encoder's kernels.
  int height = spec.height / 8, width = spec.width / 8;
  for (int i = 2; i >= 0; --i) {
    const int kernel = kAutoencoderKernels[i];
    const bool last = i == 0;
    network.add(std::make_unique<Upsample2xLayer>(spec.filters, height, width));
    height *= 2;
    width *= 2;
    const Conv2dShape shape{.inChannels = spec.filters,
                            .inHeight = height,
                            .inWidth = width,
                            .outChannels = last ? spec.channels : spec.filters,
                            .kernel = kernel,
                            .stride = 1,
                            .padding = Conv2dShape::samePadding(kernel)};
    network.add(std::make_unique<Conv2dLayer>(shape));
    if (!last) network.add(std::make_unique<LeakyReluLayer>(shape.outputSize(), spec.slope));
  }
  initializeFrom(network, 0, rng);
  return network;
}

}  // namespace dojo::nn
