#pragma once
// A frozen map from an image to a feature vector (the gripper's autoencoder latent), as core/env sees
// it: core/env links no network library, so core/train implements this over core/nn.

#include <memory>

#include <Eigen/Core>

namespace dojo::core {

/// Encodes one image (inputSize() values, channel-major) into outputSize() features. Not thread-safe:
/// each env copy owns its own clone.
class ObservationEncoder {
 public:
  virtual ~ObservationEncoder() = default;
  /// Values of the image it takes.
  virtual int inputSize() const = 0;
  /// Features it gives.
  virtual int outputSize() const = 0;
  /// Writes the features of `image` (inputSize() values) into `features` (resized to outputSize()).
  virtual void encode(const Eigen::Ref<const Eigen::VectorXf>& image, Eigen::VectorXf& features) = 0;
  /// An independent copy with the same weights.
  virtual std::unique_ptr<ObservationEncoder> clone() const = 0;
};

}  // namespace dojo::core
