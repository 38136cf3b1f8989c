#pragma once
// Image datasets for the autoencoder (`robodojo autoencoder collect|train`): train and test images
// as float columns in one zstd-compressed, checksummed file.

#include <cstdint>
#include <filesystem>
#include <string>

#include <Eigen/Core>

namespace dojo::core {

/// Images of one size, one per column, channel-major (c·H·W + y·W + x, as core/nn), float.
struct ImageDataset {
  /// Image geometry (all ≥ 1).
  int height = 0;
  int width = 0;
  int channels = 1;
  /// Training images (channels·height·width × count) and the held-out test images.
  Eigen::MatrixXf train;
  Eigen::MatrixXf test;
  /// Factor the raw observations were multiplied by to give these images (1: unchanged).
  float scale = 1.0f;
  /// Where the images came from (scene, settings, seed), free text for the user.
  std::string source;

  /// Values per image.
  int imageSize() const { return channels * height * width; }
};

/// Throws InputError naming `where` and the field when the geometry or a matrix shape is wrong or a
/// value is not finite.
void validateImageDataset(const ImageDataset& dataset, const std::string& where);

/// Writes the dataset atomically (container "DOJOIMG1", one zstd frame at `compressionLevel`);
/// returns the file size in bytes.
std::size_t writeImageDataset(const std::filesystem::path& path, const ImageDataset& dataset, int compressionLevel = 3);

/// Reads and validates a dataset file; anything wrong throws InputError naming the file and field.
ImageDataset readImageDataset(const std::filesystem::path& path);

}  // namespace dojo::core
