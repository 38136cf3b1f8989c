// Sequential network over one flat parameter vector.
//   1. Layers view consecutive slices of m_parameters / m_gradients (rebind() after any change of storage),
//      so optimizers, clipping, Polyak averaging and serialization each work on one Eigen vector.
//   2. An MLP is Linear → [LayerNorm | BatchNorm] → activation per hidden width, then Linear → output
//      activation; identity activations are left out. Linear layers are initialized in order from one Rng,
//      hidden ones with hiddenGain and the last with outputGain.
//   3. Forward copies the input once (callers may pass temporaries); everything else reuses layer buffers.
//   4. The saved form is: format version, layer count, (kind, input size, output size, parameter count) per
//      layer, the flat parameters, then one nested state blob per layer. Load checks all of it against this
//      network before changing anything.
#include "core/nn/network.h"

#include <stdexcept>

#include "core/base/input_error.h"
#include "core/nn/activation_layers.h"
#include "core/nn/batch_norm_layer.h"
#include "core/nn/layer_norm_layer.h"
#include "core/nn/linear_layer.h"

namespace dojo::nn {

const char* activationName(Activation activation) {
  switch (activation) {
    case Activation::Identity:
      return "identity";
    case Activation::Tanh:
      return "tanh";
    case Activation::Relu:
      return "relu";
    case Activation::Sigmoid:
      return "sigmoid";
    case Activation::Swish:
      return "swish";
  }
  return "identity";
}

std::vector<std::pair<std::string, Activation>> activationChoices(std::initializer_list<Activation> offered) {
  std::vector<std::pair<std::string, Activation>> choices;
  for (Activation activation : offered) choices.emplace_back(activationName(activation), activation);
  return choices;
}

const char* normalizationName(Normalization normalization) {
  switch (normalization) {
    case Normalization::None:
      return "none";
    case Normalization::LayerNorm:
      return "layer_norm";
    case Normalization::BatchNorm:
      return "batch_norm";
  }
  return "none";
}

std::vector<std::pair<std::string, Normalization>> normalizationChoices(std::initializer_list<Normalization> offered) {
  std::vector<std::pair<std::string, Normalization>> choices;
  for (Normalization normalization : offered) choices.emplace_back(normalizationName(normalization), normalization);
  return choices;
}

namespace {

constexpr std::uint32_t kFormatVersion = 1;

// The layer for an activation, or nullptr for identity (an MLP leaves it out).
std::unique_ptr<Layer> makeActivation(Activation activation, int features) {
  switch (activation) {
    case Activation::Identity:
      return nullptr;
    case Activation::Tanh:
      return std::make_unique<TanhLayer>(features);
    case Activation::Relu:
      return std::make_unique<ReluLayer>(features);
    case Activation::Sigmoid:
      return std::make_unique<SigmoidLayer>(features);
    case Activation::Swish:
      return std::make_unique<SwishLayer>(features);
  }
  return nullptr;
}

std::string describe(const std::string& kind, int inputs, int outputs) {
  return kind + " " + std::to_string(inputs) + "→" + std::to_string(outputs);
}

}  // namespace

Network::Network(const MlpSpec& spec, core::Rng& rng) : m_spec(spec) {
  // Validate the shape first so a bad config names its field.
  if (spec.inputSize <= 0)
    throw core::InputError({"", 0, 0, "input_size"}, "must be positive, got " + std::to_string(spec.inputSize));
  if (spec.outputSize <= 0)
    throw core::InputError({"", 0, 0, "output_size"}, "must be positive, got " + std::to_string(spec.outputSize));
  for (int width : spec.hidden)
    if (width <= 0)
      throw core::InputError({"", 0, 0, "hidden"}, "layer widths must be positive, got " + std::to_string(width));

  // Hidden blocks, then the output block.
  std::vector<LinearLayer*> linears;
  int width = spec.inputSize;
  auto addLinear = [&](int outputs) {
    auto layer = std::make_unique<LinearLayer>(width, outputs);
    linears.push_back(layer.get());
    add(std::move(layer));
    width = outputs;
  };
  for (int hidden : spec.hidden) {
    addLinear(hidden);
    if (spec.normalization == Normalization::LayerNorm) add(std::make_unique<LayerNormLayer>(hidden));
    if (spec.normalization == Normalization::BatchNorm) add(std::make_unique<BatchNormLayer>(hidden));
    if (auto activation = makeActivation(spec.activation, hidden)) add(std::move(activation));
  }
  addLinear(spec.outputSize);
  if (auto activation = makeActivation(spec.outputActivation, spec.outputSize)) add(std::move(activation));

  // Initialize in layer order so equal seeds give equal networks.
  for (const auto& layer : m_layers) {
    const bool isOutput = !linears.empty() && layer.get() == linears.back();
    layer->initialize(rng, spec.init, isOutput ? spec.outputGain : spec.hiddenGain);
  }
}

Network::Network(const Network& other)
    : m_spec(other.m_spec),
      m_workers(other.m_workers),
      m_inputGradientNeeded(other.m_inputGradientNeeded),
      m_parameters(other.m_parameters),
      m_gradients(other.m_gradients) {
  m_layers.reserve(other.m_layers.size());
  for (const auto& layer : other.m_layers) {
    m_layers.push_back(layer->cloneShape());
    m_layers.back()->setWorkers(m_workers.get());
  }
  rebind();
}

Network& Network::operator=(const Network& other) {
  if (this != &other) {
    Network copy(other);
    *this = std::move(copy);
  }
  return *this;
}

void Network::add(std::unique_ptr<Layer> layer) {
  if (!layer) throw std::invalid_argument("Network::add: null layer");
  if (!m_layers.empty() && layer->inputSize() != outputSize())
    throw std::invalid_argument("Network::add: " + layer->kind() + " expects " + std::to_string(layer->inputSize()) +
                                " inputs but the previous layer gives " + std::to_string(outputSize()));
  // Grow the flat vectors, keeping the values already there and zeroing the new slice.
  const Eigen::Index previous = m_parameters.size();
  const Eigen::Index total = previous + layer->parameterCount();
  m_parameters.conservativeResize(total);
  m_gradients.conservativeResize(total);
  m_parameters.tail(total - previous).setZero();
  m_gradients.tail(total - previous).setZero();
  layer->setWorkers(m_workers.get());
  if (m_layers.empty()) layer->setInputGradientNeeded(m_inputGradientNeeded);
  m_layers.push_back(std::move(layer));
  rebind();
}

void Network::append(const Network& tail) {
  if (tail.m_layers.empty()) return;
  const Eigen::Index offset = m_parameters.size();
  for (const auto& layer : tail.m_layers) {
    add(layer->cloneShape());
    m_layers.back()->copyStateFrom(*layer);
  }
  m_parameters.segment(offset, tail.m_parameters.size()) = tail.m_parameters;
}

void Network::setWorkers(SharedWorkerPool pool) {
  m_workers = std::move(pool);
  for (const auto& layer : m_layers) layer->setWorkers(m_workers.get());
}

void Network::setInputGradientNeeded(bool needed) {
  m_inputGradientNeeded = needed;
  if (!m_layers.empty()) m_layers.front()->setInputGradientNeeded(needed);
}

void Network::rebind() {
  Eigen::Index offset = 0;
  for (const auto& layer : m_layers) {
    layer->bindParameters(m_parameters.data() + offset, m_gradients.data() + offset);
    offset += layer->parameterCount();
  }
}

int Network::inputSize() const { return m_layers.empty() ? 0 : m_layers.front()->inputSize(); }

int Network::outputSize() const { return m_layers.empty() ? 0 : m_layers.back()->outputSize(); }

const Matrix& Network::forward(const Matrix& input, bool training) {
  if (input.rows() != inputSize())
    throw std::invalid_argument("Network::forward: input has " + std::to_string(input.rows()) + " rows, expected " +
                                std::to_string(inputSize()));
  // Keep our own copy of the input: the first layer reads it again in backward.
  m_input.resize(input.rows(), input.cols());
  m_input = input;
  const Matrix* x = &m_input;
  for (const auto& layer : m_layers) x = &layer->forward(*x, training);
  return *x;
}

const Matrix& Network::backward(const Matrix& gradOutput) {
  if (gradOutput.rows() != outputSize() || gradOutput.cols() != m_input.cols())
    throw std::invalid_argument("Network::backward: gradient is " + std::to_string(gradOutput.rows()) + "×" +
                                std::to_string(gradOutput.cols()) + ", expected " + std::to_string(outputSize()) + "×" +
                                std::to_string(m_input.cols()));
  const Matrix* g = &gradOutput;
  for (auto it = m_layers.rbegin(); it != m_layers.rend(); ++it) g = &(*it)->backward(*g);
  return *g;
}

void Network::requireSameShape(const Network& other, const char* operation) const {
  bool same = other.m_layers.size() == m_layers.size() && other.m_parameters.size() == m_parameters.size();
  for (std::size_t i = 0; same && i < m_layers.size(); ++i)
    same = m_layers[i]->inputSize() == other.m_layers[i]->inputSize() &&
           m_layers[i]->outputSize() == other.m_layers[i]->outputSize() &&
           m_layers[i]->parameterCount() == other.m_layers[i]->parameterCount();
  if (!same) throw std::invalid_argument(std::string("Network::") + operation + ": networks differ in architecture");
}

void Network::copyFrom(const Network& source) {
  if (&source == this) return;
  requireSameShape(source, "copyFrom");
  m_parameters = source.m_parameters;
  for (std::size_t i = 0; i < m_layers.size(); ++i) m_layers[i]->copyStateFrom(*source.m_layers[i]);
}

void Network::polyakUpdate(const Network& source, float tau) {
  requireSameShape(source, "polyakUpdate");
  // Same arithmetic as SB3's polyak_update: target·(1 − τ) + τ·source.
  m_parameters = (1.0f - tau) * m_parameters + tau * source.m_parameters;
  for (std::size_t i = 0; i < m_layers.size(); ++i) m_layers[i]->blendStateFrom(*source.m_layers[i], tau);
}

void Network::save(core::BinaryWriter& out) const {
  // Architecture first, so load can refuse a mismatch before reading any value.
  out.write<std::uint32_t>(kFormatVersion);
  out.write<std::uint32_t>(static_cast<std::uint32_t>(m_layers.size()));
  for (const auto& layer : m_layers) {
    out.writeString(layer->kind());
    out.write<std::int32_t>(layer->inputSize());
    out.write<std::int32_t>(layer->outputSize());
    out.write<std::int32_t>(layer->parameterCount());
  }
  out.writeMatrix(m_parameters);
  // Each layer's state as its own nested payload.
  for (const auto& layer : m_layers) {
    core::BinaryWriter state;
    layer->saveState(state);
    out.writeBlob(state.bytes());
  }
}

void Network::load(core::BinaryReader& in) {
  const std::string& file = in.source();
  const auto version = in.read<std::uint32_t>();
  if (version != kFormatVersion)
    throw core::InputError({file}, "unsupported network format version " + std::to_string(version) + " (expected " +
                                       std::to_string(kFormatVersion) + ")");

  // The architecture must match layer by layer.
  const auto count = in.read<std::uint32_t>();
  if (count != m_layers.size())
    throw core::InputError({file}, "network architecture mismatch: the file has " + std::to_string(count) +
                                       " layers, this network has " + std::to_string(m_layers.size()));
  for (std::size_t i = 0; i < m_layers.size(); ++i) {
    const std::string kind = in.readString();
    const auto inputs = in.read<std::int32_t>();
    const auto outputs = in.read<std::int32_t>();
    const auto parameters = in.read<std::int32_t>();
    const Layer& layer = *m_layers[i];
    if (kind != layer.kind() || inputs != layer.inputSize() || outputs != layer.outputSize() ||
        parameters != layer.parameterCount())
      throw core::InputError({file, 0, 0, "layer " + std::to_string(i)},
                             "network architecture mismatch: the file has " + describe(kind, inputs, outputs) +
                                 ", this network has " + describe(layer.kind(), layer.inputSize(), layer.outputSize()));
  }

  // Values and states go into temporaries first, so a failure leaves the network as it was.
  Vector parameters = in.readMatrix<Vector>(m_parameters.size(), 1);
  std::vector<std::unique_ptr<Layer>> states;
  states.reserve(m_layers.size());
  for (std::size_t i = 0; i < m_layers.size(); ++i) {
    core::BinaryReader blob = in.readBlob();
    auto state = m_layers[i]->cloneShape();
    try {
      state->loadState(blob);
    } catch (const core::InputError& error) {
      throw core::InputError({file, 0, 0, "layer " + std::to_string(i)}, error.message());
    }
    if (!blob.atEnd())
      throw core::InputError({file, 0, 0, "layer " + std::to_string(i)}, "unexpected bytes after the layer state");
    states.push_back(std::move(state));
  }

  m_parameters = parameters;
  for (std::size_t i = 0; i < m_layers.size(); ++i) m_layers[i]->copyStateFrom(*states[i]);
}

}  // namespace dojo::nn
