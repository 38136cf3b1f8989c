#pragma once
// A layer of a network: forward over a batch, backward accumulating into a flat gradient vector.

#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/base/binary_io.h"
#include "core/base/rng.h"

namespace dojo::nn {

class WorkerPool;

/// Matrices hold one sample per column (features × batch), column-major, single precision.
using Matrix = Eigen::MatrixXf;
using Vector = Eigen::VectorXf;

/// Weight initialization schemes.
enum class Init {
  TorchDefault,   ///< PyTorch nn.Linear default: U(±1/√fan_in) for weights and biases
  XavierUniform,  ///< Glorot uniform weights, zero biases
  Orthogonal      ///< orthogonal weights scaled by a gain, zero biases (SB3's PPO / CleanRL)
};

/// Base class of every layer. A layer keeps its forward outputs and backward results in member
/// matrices that are resized only when the batch size changes, so steady-state training
/// allocates nothing.
class Layer {
 public:
  virtual ~Layer() = default;

  /// Stable kind name for serialization and export: "linear", "tanh", "relu", "layer_norm", ...
  virtual std::string kind() const = 0;
  /// Features per input sample (for images: channels · height · width, channel-major).
  virtual int inputSize() const = 0;
  /// Features per output sample.
  virtual int outputSize() const = 0;

  /// Number of trainable floats this layer owns in the network's flat parameter vector.
  virtual int parameterCount() const { return 0; }
  /// Points the layer at its slices of the flat parameter and gradient vectors.
  virtual void bindParameters(float* values, float* gradients) {}
  /// Initializes its parameters; `gain` scales orthogonal init.
  virtual void initialize(core::Rng& rng, Init scheme, float gain) {}

  /// Forward pass. `input` is inputSize × batch. The returned matrix stays valid until the next
  /// forward call. `training` selects batch statistics in BatchNorm.
  virtual const Matrix& forward(const Matrix& input, bool training) = 0;
  /// Backward pass for the last forward input: adds parameter gradients (+=) and returns the
  /// gradient with respect to the input.
  virtual const Matrix& backward(const Matrix& gradOutput) = 0;

  /// Non-trainable state such as BatchNorm running statistics, for checkpoints.
  virtual void saveState(core::BinaryWriter& out) const {}
  /// Reads what saveState wrote; malformed data throws core::InputError.
  virtual void loadState(core::BinaryReader& in) {}
  /// Copies non-trainable state from a layer of the same kind and shape (used by Network::copyFrom).
  virtual void copyStateFrom(const Layer& source) {}
  /// Blends non-trainable state, state ← (1 − tau) · state + tau · source's (used by Network::polyakUpdate).
  virtual void blendStateFrom(const Layer& source, float tau) {}
  /// Fresh copy with the same shape and state (parameters bound later by the owning network).
  virtual std::unique_ptr<Layer> cloneShape() const = 0;

  /// Threads the layer may split its batch over (nullptr: the calling thread only). Layers that
  /// ignore it run single-threaded; results are deterministic for a fixed pool size.
  virtual void setWorkers(WorkerPool* pool) {}
  /// When false, backward may skip the input gradient and return an empty (0 × batch) matrix; the
  /// first layer of a network over observations never needs it.
  virtual void setInputGradientNeeded(bool needed) {}
};

}  // namespace dojo::nn
