#pragma once
// Trained autoencoders on disk (`robodojo autoencoder train` writes them, `observation: encoder`
// and the studio's reconstruction view read them): the spec, the encoder and the decoder.

#include <filesystem>

#include "core/nn/autoencoder_networks.h"

namespace dojo::core {

/// An autoencoder: its shape and the two networks built from it.
struct AutoencoderModel {
  nn::AutoencoderSpec spec;
  nn::Network encoder;
  nn::Network decoder;
  /// Factor the images were scaled by before training (the dataset's); encoders apply it to raw
  /// observations before encoding.
  float inputScale = 1.0f;

  /// Fresh networks of `spec` initialized from `seed` (encoder first).
  static AutoencoderModel create(const nn::AutoencoderSpec& spec, std::uint64_t seed);
  /// decoder(encoder(images)) for images one per column (spec.imageSize() rows).
  const nn::Matrix& reconstruct(const nn::Matrix& images);
};

/// Writes the model atomically as container "DOJOAENC" (version 1): the spec's fields, the input
/// scale, then the encoder's and the decoder's saved form (nn::Network::save).
void writeAutoencoderFile(const std::filesystem::path& path, const AutoencoderModel& model);

/// Reads a model; a missing or corrupt file, a spec out of range or networks that do not match the
/// spec throw InputError naming the file and the field ("height", "encoder", "decoder", ...).
AutoencoderModel readAutoencoderFile(const std::filesystem::path& path);

}  // namespace dojo::core
