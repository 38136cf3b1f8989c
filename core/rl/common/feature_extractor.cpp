// The extractor keys turned into a CNN trunk:
//   1. The observation must be a Box of shape {C, H, W}; the CNN convolves the first C − extra_channels
//      channels and appends pixel [0, 0] of each trailing channel (flat index c·H·W) after its FC layer.
//   2. Presets name their convolution lists; custom reads `conv` as triples.
//   3. The trunk is one ImageFeaturesLayer in its own Network, initialized as PyTorch does.
#include "core/rl/common/feature_extractor.h"

#include "core/base/input_error.h"

namespace dojo::rl {
namespace {

core::InputError keyError(const std::string& key, const std::string& message) {
  return core::InputError({"", 0, 0, key}, message);
}

std::vector<nn::ConvSpec> convolutions(const ExtractorSettings& settings) {
  switch (settings.extractor) {
    case Extractor::NatureCnn:
      return nn::convPreset("nature_cnn");
    case Extractor::Mnih2013:
      return nn::convPreset("mnih2013");
    case Extractor::SeedPong:
      return nn::convPreset("seed_pong");
    case Extractor::Custom:
    case Extractor::Mlp:
      break;
  }
  if (settings.conv.empty() || settings.conv.size() % 3 != 0)
    throw keyError("conv",
                   "needs filters, kernel, stride triples; got " + std::to_string(settings.conv.size()) + " numbers");
  std::vector<nn::ConvSpec> list;
  for (std::size_t i = 0; i < settings.conv.size(); i += 3)
    list.push_back({settings.conv[i], settings.conv[i + 1], settings.conv[i + 2]});
  return list;
}

}  // namespace

nn::ImageFeaturesSpec imageFeaturesSpec(const ExtractorSettings& settings, const core::Space& observation) {
  if (observation.kind != core::Space::Kind::Box || observation.shape.size() != 3)
    throw keyError("extractor",
                   "a CNN extractor needs an image observation, a Box of shape {C, H, W}; this scene "
                   "observes " +
                       observation.describe());
  nn::ImageFeaturesSpec spec;
  spec.channels = observation.shape[0];
  spec.height = observation.shape[1];
  spec.width = observation.shape[2];
  spec.imageChannels = spec.channels - settings.extraChannels;
  if (spec.imageChannels < 1)
    throw keyError("extra_channels", std::to_string(settings.extraChannels) + " extra channels leave no image in " +
                                         std::to_string(spec.channels) + " channels");
  for (int c = spec.imageChannels; c < spec.channels; ++c) spec.extraIndices.push_back(c * spec.height * spec.width);
  spec.conv = convolutions(settings);
  spec.featuresDim = settings.featuresDim;
  spec.inputScale = static_cast<float>(settings.inputScale);
  return spec;
}

nn::Network makeTrunk(const ExtractorSettings& settings, const core::Space& observation, core::Rng& rng) {
  nn::Network trunk;
  if (!settings.usesCnn()) return trunk;
  trunk.setInputGradientNeeded(false);
  trunk.add(std::make_unique<nn::ImageFeaturesLayer>(imageFeaturesSpec(settings, observation)));
  trunk.layers().front()->initialize(rng, nn::Init::TorchDefault, 1.0f);
  return trunk;
}

int featureSize(const nn::Network& trunk, const core::Space& observation) {
  return trunk.layers().empty() ? observation.flatSize() : trunk.outputSize();
}

nn::SharedWorkerPool makeWorkers(const ExtractorSettings& settings) {
  if (settings.learnerThreads <= 1) return nullptr;
  return std::make_shared<nn::WorkerPool>(settings.learnerThreads);
}

}  // namespace dojo::rl
