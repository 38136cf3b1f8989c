#include "core/train/model_export.h"

#include <cmath>
#include <type_traits>

#include "core/env/vec_normalize.h"
#include "core/nn/batch_norm_layer.h"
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

// A space: kind and what its kind needs.
std::string spaceJson(const Space& space) {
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

// One layer: its kind, sizes and parameters (a Linear weight as rows of the out × in matrix).
std::string layerJson(const nn::Layer& layer, const float* parameters, const std::string& where) {
  JsonObject o;
  o.string("kind", layer.kind()).integer("in", layer.inputSize()).integer("out", layer.outputSize());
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
std::string normalizationJson(const AgentBatchEnv& env, int behaviour) {
  auto* normalizer = findNormalizer(const_cast<AgentBatchEnv&>(env));
  if (!normalizer) return "null";
  const NormalizerStatistics stats = normalizer->statistics(behaviour);
  if (!stats.normalizeObservation) return "null";
  JsonObject o;
  o.raw("mean", jsonArray(stats.obsMean)).raw("var", jsonArray(stats.obsVar)).number("epsilon", stats.epsilon);
  o.number("clip", stats.clipObs).number("count", stats.obsCount);
  return o.str();
}

}  // namespace

std::string exportModelJson(const RestoredRun& run) {
  // One entry per behaviour: spaces, normalization, rule and network.
  const std::string where = run.checkpointPath.string();
  std::string behaviours = "[";
  for (int b = 0; b < run.env->numBehaviours(); ++b) {
    const BehaviourInfo& info = run.env->behaviour(b);
    const rl::PolicyExport policy = run.learners[static_cast<std::size_t>(b)]->exportPolicy();
    if (policy.actionRule.empty() || !policy.network)
      throw InputError({where}, "algorithm '" + run.config.algorithmId + "' cannot export its policy");
    JsonObject o;
    o.string("name", info.name).raw("observation_space", spaceJson(info.observationSpace));
    o.raw("action_space", spaceJson(info.actionSpace)).raw("observation_normalization", normalizationJson(*run.env, b));
    o.string("action_rule", policy.actionRule).raw("network", networkJson(*policy.network, where));
    behaviours += (b ? "," : "") + o.str();
  }
  JsonObject model;
  model.string("format", "robodojo-model").integer("version", 1).string("scene", run.config.sceneId);
  model.string("algorithm", run.config.algorithmId).integer("step", run.checkpoint.steps);
  model.raw("behaviours", behaviours + "]");
  return model.str() + "\n";
}

}  // namespace dojo::core
