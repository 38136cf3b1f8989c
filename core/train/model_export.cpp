#include "core/train/model_export.h"

#include <cmath>
#include <type_traits>

#include "core/nn/batch_norm_layer.h"
#include "core/nn/conv2d_layer.h"
#include "core/nn/image_features_layer.h"
#include "core/nn/layer_norm_layer.h"
#include "core/nn/linear_layer.h"
#include "core/train/json_text.h"

namespace dojo::core {
namespace {

// A JSON array of numbers from any Eigen vector expression: floats in their shortest float32
// text, non-finite values (unbounded space limits) as null.
template <class Vec>
std::string jsonArray(const Vec& values) {
  using Scalar = typename Vec::Scalar;
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const Scalar x = values[i];
    std::string text;
    if constexpr (std::is_same_v<Scalar, float>)
      text = std::isfinite(x) ? formatFloat(x) : "null";
    else
      text = jsonNumber(static_cast<double>(x));
    out += (i ? "," : "") + text;
  }
  return out + "]";
}

std::string jsonIntArray(const std::vector<int>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + std::to_string(values[i]);
  return out + "]";
}

}  // namespace

// A space: kind and what its kind needs.
std::string modelSpaceJson(const Space& space) {
  JsonObject o;
  switch (space.kind) {
    case Space::Kind::Box:
      o.string("kind", "box").raw("shape", jsonIntArray(space.shape)).raw("low", jsonArray(space.low));
      o.raw("high", jsonArray(space.high));
      break;
    case Space::Kind::Discrete:
      o.string("kind", "discrete").integer("n", space.nvec.empty() ? 0 : space.nvec[0]);
      break;
    case Space::Kind::MultiDiscrete:
      o.string("kind", "multi_discrete").raw("nvec", jsonIntArray(space.nvec));
      break;
  }
  return o.str();
}

namespace {

std::string layerJson(const nn::Layer& layer, const float* parameters, const std::string& where);

// A convolution: geometry, filters as rows of the out × (in · k²) matrix, biases.
std::string convJson(const nn::Conv2dLayer& conv) {
  const nn::Conv2dShape& s = conv.shape();
  JsonObject o;
  o.string("kind", "conv2d").integer("in", conv.inputSize()).integer("out", conv.outputSize());
  o.integer("in_channels", s.inChannels).integer("in_height", s.inHeight).integer("in_width", s.inWidth);
  o.integer("out_channels", s.outChannels).integer("kernel", s.kernel).integer("stride", s.stride);
  o.integer("padding", s.padding);
  std::string rows = "[";
  for (Eigen::Index r = 0; r < conv.weight().rows(); ++r) rows += (r ? "," : "") + jsonArray(conv.weight().row(r));
  o.raw("weight", rows + "]").raw("bias", jsonArray(conv.bias()));
  return o.str();
}

// The CNN trunk: its geometry and inner layers (conv2d, relu, …, linear, relu).
std::string imageFeaturesJson(const nn::ImageFeaturesLayer& layer, const std::string& where) {
  const nn::ImageFeaturesSpec& s = layer.spec();
  JsonObject o;
  o.string("kind", "image_features").integer("in", layer.inputSize()).integer("out", layer.outputSize());
  o.integer("channels", s.channels).integer("height", s.height).integer("width", s.width);
  o.integer("image_channels", s.imageChannels).raw("extra_indices", jsonIntArray(s.extraIndices));
  o.integer("features_dim", s.featuresDim);
  std::string inner = "[";
  for (std::size_t i = 0; i < layer.layers().size(); ++i) {
    const nn::Layer& sub = *layer.layers()[i];
    const auto* conv = dynamic_cast<const nn::Conv2dLayer*>(&sub);
    inner += (i ? "," : "") + (conv ? convJson(*conv) : layerJson(sub, nullptr, where));
  }
  o.raw("layers", inner + "]");
  return o.str();
}

// One layer: its kind, sizes and parameters (a Linear weight as rows of the out × in matrix).
std::string layerJson(const nn::Layer& layer, const float* parameters, const std::string& where) {
  JsonObject o;
  o.string("kind", layer.kind()).integer("in", layer.inputSize()).integer("out", layer.outputSize());
  if (const auto* image = dynamic_cast<const nn::ImageFeaturesLayer*>(&layer)) return imageFeaturesJson(*image, where);
  if (const auto* linear = dynamic_cast<const nn::LinearLayer*>(&layer)) {
    std::string rows = "[";
    for (Eigen::Index r = 0; r < linear->weight().rows(); ++r)
      rows += (r ? "," : "") + jsonArray(linear->weight().row(r));
    o.raw("weight", rows + "]").raw("bias", jsonArray(linear->bias()));
  } else if (layer.kind() == "layer_norm") {
    const Eigen::Map<const nn::Vector> gain(parameters, layer.outputSize()),
        bias(parameters + layer.outputSize(), layer.outputSize());
    o.raw("gain", jsonArray(gain)).raw("bias", jsonArray(bias)).number("epsilon", nn::LayerNormLayer::kEpsilon);
  } else if (const auto* norm = dynamic_cast<const nn::BatchNormLayer*>(&layer)) {
    const Eigen::Map<const nn::Vector> gamma(parameters, layer.outputSize()),
        beta(parameters + layer.outputSize(), layer.outputSize());
    o.raw("gamma", jsonArray(gamma)).raw("beta", jsonArray(beta)).raw("running_mean", jsonArray(norm->runningMean()));
    o.raw("running_var", jsonArray(norm->runningVariance())).number("epsilon", nn::BatchNormLayer::kEpsilon);
  } else if (layer.parameterCount() > 0 ||
             (layer.kind() != "tanh" && layer.kind() != "relu" && layer.kind() != "sigmoid" &&
              layer.kind() != "swish" && layer.kind() != "identity")) {
    throw InputError({where}, "layer kind '" + layer.kind() + "' cannot be exported to JSON yet");
  }
  return o.str();
}

// A network: its layers in order, each reading its slice of the flat parameter vector.
std::string networkJson(const nn::Network& network, const std::string& where) {
  std::string layers = "[";
  const float* parameters = network.parameters().data();
  for (std::size_t i = 0; i < network.layers().size(); ++i) {
    const nn::Layer& layer = *network.layers()[i];
    layers += (i ? "," : "") + layerJson(layer, parameters, where);
    parameters += layer.parameterCount();
  }
  JsonObject o;
  o.integer("input_size", network.inputSize()).integer("output_size", network.outputSize()).raw("layers", layers + "]");
  return o.str();
}

// Observation normalization as applied before the network, or null.
std::string normalizationJson(const std::optional<ObservationNormalization>& n) {
  if (!n) return "null";
  JsonObject o;
  o.raw("mean", jsonArray(n->mean)).raw("var", jsonArray(n->var)).number("epsilon", n->epsilon);
  o.number("clip", n->clip).number("count", n->count);
  return o.str();
}

}  // namespace

std::string modelJson(const PolicyModel& model, const std::string& where) {
  // One entry per behaviour: spaces, normalization, rule and network.
  std::string behaviours = "[";
  for (std::size_t b = 0; b < model.behaviours.size(); ++b) {
    const BehaviourModel& m = model.behaviours[b];
    JsonObject o;
    o.string("name", m.name).raw("observation_space", modelSpaceJson(m.observationSpace));
    o.raw("action_space", modelSpaceJson(m.actionSpace))
        .raw("observation_normalization", normalizationJson(m.normalization));
    o.string("action_rule", m.actionRule).raw("network", networkJson(m.network, where));
    behaviours += (b ? "," : "") + o.str();
  }
  JsonObject doc;
  doc.string("format", "robodojo-model").integer("version", 1).string("scene", model.scene);
  doc.string("algorithm", model.algorithm).integer("step", model.step);
  doc.raw("behaviours", behaviours + "]");
  return doc.str() + "\n";
}

std::string exportModelJson(const RestoredRun& run) {
  return modelJson(policyModelOf(run), run.checkpointPath.string());
}

}  // namespace dojo::core
