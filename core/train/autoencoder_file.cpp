// Autoencoder files: a checksummed container ("DOJOAENC", version 1) holding i32 height, width,
// channels, filters, latent, f32 slope, f32 input scale, then the encoder and the decoder as nested Network payloads.
// Reading rebuilds both networks from the spec and lets Network::load check them layer by layer.
#include "core/train/autoencoder_file.h"

#include <cmath>
#include <stdexcept>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/input_error.h"

namespace dojo::core {
namespace {

constexpr std::string_view kMagic = "DOJOAENC";
constexpr std::uint32_t kVersion = 1;
constexpr int kMaxSize = 1 << 16;

// Reads one i32 of the spec and checks its range.
int readSize(BinaryReader& in, const std::string& file, const char* field, int maxValue) {
  int value = 0;
  try {
    value = in.read<std::int32_t>();
  } catch (const InputError& error) {
    throw InputError({file, 0, 0, field}, error.message());
  }
  if (value < 1 || value > maxValue)
    throw InputError({file, 0, 0, field},
                     "must be in 1.." + std::to_string(maxValue) + ", got " + std::to_string(value));
  return value;
}

}  // namespace

AutoencoderModel AutoencoderModel::create(const nn::AutoencoderSpec& spec, std::uint64_t seed) {
  Rng rng(seed);
  AutoencoderModel model;
  model.spec = spec;
  model.encoder = nn::makeEncoder(spec, rng);
  model.decoder = nn::makeDecoder(spec, rng);
  return model;
}

const nn::Matrix& AutoencoderModel::reconstruct(const nn::Matrix& images) {
  return decoder.forward(encoder.forward(images, false), false);
}

void writeAutoencoderFile(const std::filesystem::path& path, const AutoencoderModel& model) {
  BinaryWriter out;
  const nn::AutoencoderSpec& s = model.spec;
  for (int value : {s.height, s.width, s.channels, s.filters, s.latent}) out.write<std::int32_t>(value);
  out.write<float>(s.slope);
  out.write<float>(model.inputScale);
  BinaryWriter encoder, decoder;
  model.encoder.save(encoder);
  model.decoder.save(decoder);
  out.writeBlob(encoder.bytes());
  out.writeBlob(decoder.bytes());
  writeFileAtomically(path, out.container(kMagic, kVersion));
}

AutoencoderModel readAutoencoderFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  BinaryReader in = BinaryReader::openContainer(path, kMagic, 1, kVersion);
  // The spec, field by field.
  nn::AutoencoderSpec spec;
  spec.height = readSize(in, file, "height", kMaxSize);
  spec.width = readSize(in, file, "width", kMaxSize);
  spec.channels = readSize(in, file, "channels", 64);
  spec.filters = readSize(in, file, "filters", 4096);
  spec.latent = readSize(in, file, "latent", kMaxSize);
  if (spec.height % 8 != 0 || spec.width % 8 != 0)
    throw InputError({file, 0, 0, "height"}, "height and width must be multiples of 8, got " +
                                                 std::to_string(spec.height) + " × " + std::to_string(spec.width));
  try {
    spec.slope = in.read<float>();
  } catch (const InputError& error) {
    throw InputError({file, 0, 0, "slope"}, error.message());
  }
  if (!std::isfinite(spec.slope)) throw InputError({file, 0, 0, "slope"}, "is not finite");
  float inputScale = 0.0f;
  try {
    inputScale = in.read<float>();
  } catch (const InputError& error) {
    throw InputError({file, 0, 0, "input_scale"}, error.message());
  }
  if (!std::isfinite(inputScale) || inputScale == 0.0f)
    throw InputError({file, 0, 0, "input_scale"}, "must be finite and non-zero");

  // The networks: built from the spec, then loaded (which checks every layer).
  AutoencoderModel model = AutoencoderModel::create(spec, 0);
  model.inputScale = inputScale;
  auto loadNetwork = [&](nn::Network& network, const char* field) {
    try {
      BinaryReader blob = in.readBlob();
      network.load(blob);
      if (!blob.atEnd()) throw InputError({file}, "unexpected bytes after the network");
    } catch (const InputError& error) {
      throw InputError({file, 0, 0, field}, error.message());
    }
    if (!network.parameters().allFinite()) throw InputError({file, 0, 0, field}, "holds a value that is not finite");
  };
  loadNetwork(model.encoder, "encoder");
  loadNetwork(model.decoder, "decoder");
  if (!in.atEnd()) throw InputError({file, 0, 0, "decoder"}, "unexpected bytes after the decoder");
  return model;
}

}  // namespace dojo::core
