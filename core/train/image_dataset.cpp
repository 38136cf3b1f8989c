// Image dataset files:
//   1. The payload is: i32 height, width, channels, f32 scale, string source, then the train and test matrices
//      (writeMatrix: rows, cols, column-major floats).
//   2. It is compressed as one zstd frame and wrapped as u64 raw size + blob in a checksummed
//      container ("DOJOIMG1", version 1).
//   3. Reading checks the container, the frame's announced size, every field and every value before
//      returning, so a bad file is an InputError naming it and the field, never a crash.
#include "core/train/image_dataset.h"

#include <zstd.h>

#include <cmath>
#include <stdexcept>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/input_error.h"

namespace dojo::core {
namespace {

constexpr std::string_view kMagic = "DOJOIMG1";
constexpr std::uint32_t kVersion = 1;
// 16 GiB: anything larger is a corrupt size field, not a dataset.
constexpr std::uint64_t kMaxPayloadBytes = 16ull << 30;
constexpr int kMaxSide = 4096;

// Runs `read`, re-throwing a corrupt-data error with the field it was reading.
template <class Read>
auto readField(const std::string& file, const char* field, Read read) {
  try {
    return read();
  } catch (const InputError& error) {
    throw InputError({file, 0, 0, field}, error.message());
  }
}

}  // namespace

void validateImageDataset(const ImageDataset& d, const std::string& where) {
  // Geometry, then shapes, then values.
  auto side = [&](int value, const char* field) {
    if (value < 1 || value > kMaxSide)
      throw InputError({where, 0, 0, field},
                       "must be in 1.." + std::to_string(kMaxSide) + ", got " + std::to_string(value));
  };
  side(d.height, "height");
  side(d.width, "width");
  side(d.channels, "channels");
  auto images = [&](const Eigen::MatrixXf& m, const char* field) {
    if (m.rows() != d.imageSize())
      throw InputError({where, 0, 0, field}, "images have " + std::to_string(m.rows()) + " values, expected " +
                                                 std::to_string(d.imageSize()) + " (channels × height × width)");
    if (!m.allFinite()) throw InputError({where, 0, 0, field}, "holds a value that is not finite");
  };
  if (!std::isfinite(d.scale) || d.scale == 0.0f)
    throw InputError({where, 0, 0, "scale"}, "must be finite and non-zero");
  images(d.train, "train");
  images(d.test, "test");
  if (d.train.cols() == 0) throw InputError({where, 0, 0, "train"}, "holds no images");
}

std::size_t writeImageDataset(const std::filesystem::path& path, const ImageDataset& dataset, int compressionLevel) {
  validateImageDataset(dataset, "dataset being written");
  BinaryWriter payload;
  payload.write<std::int32_t>(dataset.height);
  payload.write<std::int32_t>(dataset.width);
  payload.write<std::int32_t>(dataset.channels);
  payload.write<float>(dataset.scale);
  payload.writeString(dataset.source);
  payload.writeMatrix(dataset.train);
  payload.writeMatrix(dataset.test);

  // One zstd frame inside the checksummed container.
  const std::string& raw = payload.bytes();
  std::string compressed(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t size =
      ZSTD_compress(compressed.data(), compressed.size(), raw.data(), raw.size(), compressionLevel);
  if (ZSTD_isError(size)) throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(size));
  compressed.resize(size);
  BinaryWriter container;
  container.write<std::uint64_t>(raw.size());
  container.writeBlob(compressed);
  const std::string bytes = container.container(kMagic, kVersion);
  writeFileAtomically(path, bytes);
  return bytes.size();
}

ImageDataset readImageDataset(const std::filesystem::path& path) {
  const std::string file = path.string();
  BinaryReader outer = BinaryReader::openContainer(path, kMagic, 1, kVersion);
  const auto rawSize = readField(file, "payload_size", [&] { return outer.read<std::uint64_t>(); });
  if (rawSize > kMaxPayloadBytes)
    throw InputError({file, 0, 0, "payload_size"}, "implausible size " + std::to_string(rawSize));
  const std::string compressed = readField(file, "payload", [&] { return outer.readString(); });

  // Decompress into exactly the announced size.
  const unsigned long long frameSize = ZSTD_getFrameContentSize(compressed.data(), compressed.size());
  if (frameSize == ZSTD_CONTENTSIZE_ERROR || frameSize == ZSTD_CONTENTSIZE_UNKNOWN || frameSize != rawSize)
    throw InputError({file, 0, 0, "payload"}, "not a valid zstd frame of the announced size");
  std::string raw(rawSize, '\0');
  const std::size_t got = ZSTD_decompress(raw.data(), raw.size(), compressed.data(), compressed.size());
  if (ZSTD_isError(got) || got != rawSize) throw InputError({file, 0, 0, "payload"}, "cannot decompress the images");

  // The fields, then the whole dataset's checks.
  BinaryReader in(std::move(raw), file);
  ImageDataset d;
  d.height = readField(file, "height", [&] { return in.read<std::int32_t>(); });
  d.width = readField(file, "width", [&] { return in.read<std::int32_t>(); });
  d.channels = readField(file, "channels", [&] { return in.read<std::int32_t>(); });
  d.scale = readField(file, "scale", [&] { return in.read<float>(); });
  d.source = readField(file, "source", [&] { return in.readString(); });
  d.train = readField(file, "train", [&] { return in.readMatrix<Eigen::MatrixXf>(); });
  d.test = readField(file, "test", [&] { return in.readMatrix<Eigen::MatrixXf>(); });
  if (!in.atEnd())
    throw InputError({file, 0, 0, "payload"}, std::to_string(in.remaining()) + " unexpected bytes after the images");
  validateImageDataset(d, file);
  return d;
}

}  // namespace dojo::core
