#include "core/train/model_network_builder.h"

#include <cmath>

#include "core/base/binary_io.h"
#include "core/nn/activation_layers.h"
#include "core/nn/batch_norm_layer.h"
#include "core/nn/layer_norm_layer.h"
#include "core/nn/linear_layer.h"

namespace dojo::core {
namespace {

// Values of one field: the expected count and all finite.
void requireValues(const LayerData& layer, const std::vector<float>& values, std::size_t count,
                   const std::string& field) {
  InputLocation where = layer.where;
  where.key += "." + field;
  if (values.size() != count)
    throw InputError(where, "expected " + std::to_string(count) + " values, found " + std::to_string(values.size()));
  for (float v : values)
    if (!std::isfinite(v)) throw InputError(where, "values must be finite numbers");
}

// Writes a row-major rows × cols matrix into a column-major parameter slice.
float* putMatrix(float* out, const std::vector<float>& rowMajor, int rows, int cols) {
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) *out++ = rowMajor[static_cast<std::size_t>(r) * cols + c];
  return out;
}
float* putVector(float* out, const std::vector<float>& values) {
  for (float v : values) *out++ = v;
  return out;
}

// A parameter-free activation of `features` values, or null for another kind.
std::unique_ptr<nn::Layer> activation(const std::string& kind, int features) {
  if (kind == "tanh") return std::make_unique<nn::TanhLayer>(features);
  if (kind == "relu") return std::make_unique<nn::ReluLayer>(features);
  if (kind == "sigmoid") return std::make_unique<nn::SigmoidLayer>(features);
  if (kind == "swish") return std::make_unique<nn::SwishLayer>(features);
  if (kind == "identity") return std::make_unique<nn::IdentityLayer>(features);
  return nullptr;
}

// The empty layer of `data`'s kind and sizes.
std::unique_ptr<nn::Layer> makeLayer(const LayerData& data) {
  if (data.in <= 0 || data.out <= 0) throw InputError(data.where, "layer sizes must be positive");
  if (data.kind == "linear") return std::make_unique<nn::LinearLayer>(data.in, data.out);
  if (data.kind == "layer_norm" || data.kind == "batch_norm" || activation(data.kind, 1)) {
    if (data.in != data.out) throw InputError(data.where, data.kind + " must keep its size (in = out)");
    if (data.kind == "layer_norm") return std::make_unique<nn::LayerNormLayer>(data.in);
    if (data.kind == "batch_norm") return std::make_unique<nn::BatchNormLayer>(data.in);
    return activation(data.kind, data.in);
  }
  if (data.kind == "image_features") {
    std::unique_ptr<nn::ImageFeaturesLayer> layer;
    try {
      layer = std::make_unique<nn::ImageFeaturesLayer>(data.image);
    } catch (const InputError& e) {
      throw InputError(data.where, e.message());
    }
    if (layer->inputSize() != data.in || layer->outputSize() != data.out)
      throw InputError(data.where, "in/out do not match the image geometry");
    if (data.inner.size() != layer->layers().size())
      throw InputError(data.where, "expected " + std::to_string(layer->layers().size()) + " inner layers");
    for (std::size_t i = 0; i < data.inner.size(); ++i)
      if (data.inner[i].kind != layer->layers()[i]->kind() || data.inner[i].out != layer->layers()[i]->outputSize())
        throw InputError(data.inner[i].where, "expected a " + layer->layers()[i]->kind() + " layer of " +
                                                  std::to_string(layer->layers()[i]->outputSize()) + " outputs");
    return layer;
  }
  throw InputError(data.where, "unknown layer kind '" + data.kind + "'");
}

// Writes a layer's parameters into its slice; returns the slice's end.
float* putParameters(const LayerData& d, float* out) {
  if (d.kind == "linear") {
    requireValues(d, d.weight, static_cast<std::size_t>(d.in) * d.out, "weight");
    requireValues(d, d.bias, static_cast<std::size_t>(d.out), "bias");
    return putVector(putMatrix(out, d.weight, d.out, d.in), d.bias);
  }
  if (d.kind == "conv2d") {
    requireValues(d, d.weight, static_cast<std::size_t>(d.conv.outChannels) * d.conv.patchSize(), "weight");
    requireValues(d, d.bias, static_cast<std::size_t>(d.conv.outChannels), "bias");
    return putVector(putMatrix(out, d.weight, d.conv.outChannels, d.conv.patchSize()), d.bias);
  }
  if (d.kind == "layer_norm" || d.kind == "batch_norm") {
    requireValues(d, d.weight, static_cast<std::size_t>(d.out), d.kind == "layer_norm" ? "gain" : "gamma");
    requireValues(d, d.bias, static_cast<std::size_t>(d.out), d.kind == "layer_norm" ? "bias" : "beta");
    return putVector(putVector(out, d.weight), d.bias);
  }
  if (d.kind == "image_features") {
    for (const LayerData& inner : d.inner) out = putParameters(inner, out);
    return out;
  }
  return out;
}

}  // namespace

nn::Network buildModelNetwork(const std::vector<LayerData>& layers) {
  // The layers first (sizes chain), then every parameter in the flat vector's order.
  nn::Network network;
  for (const LayerData& data : layers) {
    if (!network.layers().empty() && data.in != network.outputSize())
      throw InputError(data.where, "expects " + std::to_string(data.in) + " inputs but the previous layer gives " +
                                       std::to_string(network.outputSize()));
    network.add(makeLayer(data));
  }
  if (network.layers().empty()) throw InputError(layers.empty() ? InputLocation{} : layers[0].where, "no layers");
  float* out = network.parameters().data();
  for (const LayerData& data : layers) out = putParameters(data, out);

  // Batch norm running statistics go in as the layer's saved state.
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const LayerData& d = layers[i];
    if (d.kind != "batch_norm") continue;
    requireValues(d, d.runningMean, static_cast<std::size_t>(d.out), "running_mean");
    requireValues(d, d.runningVariance, static_cast<std::size_t>(d.out), "running_var");
    BinaryWriter state;
    state.writeMatrix(Eigen::Map<const Eigen::VectorXf>(d.runningMean.data(), d.out).eval());
    state.writeMatrix(Eigen::Map<const Eigen::VectorXf>(d.runningVariance.data(), d.out).eval());
    state.write<float>(0.1f);
    BinaryReader in(state.bytes(), d.where.file);
    network.layers()[i]->loadState(in);
  }
  return network;
}

}  // namespace dojo::core
