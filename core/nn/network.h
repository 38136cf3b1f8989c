#pragma once
// A sequential network whose parameters live in one flat vector (so optimizers, Polyak averaging,
// gradient clipping and serialization work on a single Eigen vector).

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/nn/layer.h"
#include "core/nn/worker_pool.h"

namespace dojo::nn {

/// Hidden-layer activations.
enum class Activation { Identity, Tanh, Relu, Sigmoid, Swish };
/// Optional normalization after each hidden Linear layer (before the activation).
enum class Normalization { None, LayerNorm, BatchNorm };

/// The parameter name of an activation: "identity", "tanh", "relu", "sigmoid" or "swish" (also its layer kind).
const char* activationName(Activation activation);
/// The (name, value) choices of an activation_fn parameter that offers `offered`, in that order (by
/// default every hidden-layer activation).
std::vector<std::pair<std::string, Activation>> activationChoices(std::initializer_list<Activation> offered = {
                                                                      Activation::Relu, Activation::Tanh,
                                                                      Activation::Sigmoid, Activation::Swish});
/// The parameter name of a normalization: "none", "layer_norm" or "batch_norm".
const char* normalizationName(Normalization normalization);
/// The (name, value) choices of a normalization parameter that offers `offered`, in that order (by
/// default all three).
std::vector<std::pair<std::string, Normalization>> normalizationChoices(std::initializer_list<Normalization> offered = {
                                                                            Normalization::None,
                                                                            Normalization::LayerNorm,
                                                                            Normalization::BatchNorm});

/// Describes a multilayer perceptron: input → [Linear → norm → activation] × hidden → Linear → output activation.
struct MlpSpec {
  /// Input features.
  int inputSize = 1;
  /// Hidden layer widths, e.g. {64, 64}; empty for a single linear layer.
  std::vector<int> hidden = {64, 64};
  /// Output features.
  int outputSize = 1;
  /// Activation after every hidden layer (identity layers are left out of the stack).
  Activation activation = Activation::Tanh;
  /// Normalization between each hidden Linear layer and its activation.
  Normalization normalization = Normalization::None;
  /// Activation applied to the output (Identity for values and logits).
  Activation outputActivation = Activation::Identity;
  /// Weight initialization of the Linear layers (normalization layers always start at gain 1, bias 0).
  Init init = Init::TorchDefault;
  /// Orthogonal gain of hidden layers (√2 as SB3); ignored by the other schemes.
  float hiddenGain = 1.41421356f;
  /// Orthogonal gain of the output layer (0.01 for policies, 1 for values); ignored by the other schemes.
  float outputGain = 1.0f;
};

/// A stack of layers with flat parameter and gradient vectors.
class Network {
 public:
  Network() = default;
  /// Builds an MLP and initializes it from `rng`.
  Network(const MlpSpec& spec, core::Rng& rng);
  Network(const Network& other);
  Network& operator=(const Network& other);
  Network(Network&&) noexcept = default;
  Network& operator=(Network&&) noexcept = default;

  /// Appends a layer (its input size must match the previous output); rebinds parameters. Existing
  /// parameters keep their values; the new layer's start at zero until `layers().back()->initialize(...)`.
  void add(std::unique_ptr<Layer> layer);

  /// Appends copies of `tail`'s layers with its parameter values and layer state (e.g. an MLP head on
  /// top of an image trunk); the tail's input size must match this network's output size.
  void append(const Network& tail);

  /// Lets every layer split its batch over `pool` (nullptr: single-threaded). Copies share the pool.
  void setWorkers(SharedWorkerPool pool);
  /// Whether backward computes d loss / d input (on by default). Off, backward returns an empty
  /// matrix and the first layer skips its input gradient (a trunk over observations never needs it).
  void setInputGradientNeeded(bool needed);

  /// Features per input sample (0 without layers).
  int inputSize() const;
  /// Features per output sample (0 without layers).
  int outputSize() const;
  /// Forward over a batch (inputSize × batch); the result stays valid until the next forward. The input is
  /// copied, so it may be a temporary. A wrong row count throws std::invalid_argument.
  const Matrix& forward(const Matrix& input, bool training = false);
  /// Backward for the last forward; accumulates gradients and returns d loss / d input.
  const Matrix& backward(const Matrix& gradOutput);

  /// All trainable parameters, flat.
  Vector& parameters() { return m_parameters; }
  const Vector& parameters() const { return m_parameters; }
  /// Their gradients, same layout.
  Vector& gradients() { return m_gradients; }
  void zeroGradients() { m_gradients.setZero(); }

  /// Copies parameters and layer state from a network of identical architecture (else std::invalid_argument).
  void copyFrom(const Network& source);
  /// target ← (1 − tau) · target + tau · source, over parameters (and BatchNorm statistics); tau in [0, 1].
  void polyakUpdate(const Network& source, float tau);

  /// The layers, in order.
  const std::vector<std::unique_ptr<Layer>>& layers() const { return m_layers; }
  /// The spec this network was built from (for export and checkpoints).
  const MlpSpec& spec() const { return m_spec; }

  /// Writes the architecture (format version, then kind and sizes of every layer), the parameters and
  /// each layer's state.
  void save(core::BinaryWriter& out) const;
  /// Reads parameters and layer state into a network of the same architecture; a mismatch or corrupt data
  /// throws InputError naming the layer, and leaves the network unchanged.
  void load(core::BinaryReader& in);

 private:
  void rebind();
  void requireSameShape(const Network& other, const char* operation) const;

  MlpSpec m_spec;
  std::vector<std::unique_ptr<Layer>> m_layers;
  SharedWorkerPool m_workers;
  bool m_inputGradientNeeded = true;
  Vector m_parameters;
  Vector m_gradients;
  Matrix m_input;  // copy of the last forward input, so callers may pass temporaries
};

}  // namespace dojo::nn
