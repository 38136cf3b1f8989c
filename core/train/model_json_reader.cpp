// The JSON model reader: yaml-cpp over the document (JSON is YAML), every field checked with its line.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "core/params/yaml_load.h"
#include "core/train/model_file_reader.h"
#include "core/train/model_network_builder.h"

namespace dojo::core {
namespace {

// The location of a node: file, line, column and dotted key (no line for a node that is not there,
// such as a child looked up in a scalar: yaml-cpp throws when asked its mark).
InputLocation at(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsDefined()) return {file, 0, 0, key};
  return {file, node.Mark().line + 1, node.Mark().column + 1, key};
}

// A required child of a mapping.
YAML::Node child(const YAML::Node& map, const std::string& name, const std::string& file, const std::string& key) {
  if (!map.IsDefined() || !map.IsMap()) throw InputError(at(file, map, key), "expected a mapping");
  const YAML::Node node = map[name];
  if (!node) throw InputError(at(file, map, key.empty() ? name : key + "." + name), "missing field");
  return node;
}

template <class T>
T scalar(const YAML::Node& node, const std::string& file, const std::string& key) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(at(file, node, key), "expected a number or text of the right type");
  }
}

// A list of numbers; null stands for an infinite bound (sign from `nullValue`).
std::vector<float> numbers(const YAML::Node& node, const std::string& file, const std::string& key,
                           float nullValue = std::numeric_limits<float>::quiet_NaN()) {
  if (!node.IsSequence()) throw InputError(at(file, node, key), "expected a list of numbers");
  std::vector<float> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(node[i].IsNull() ? nullValue : scalar<float>(node[i], file, key + "[" + std::to_string(i) + "]"));
  return out;
}
// Normalization statistics are doubles in the file (VecNormalize keeps them in double).
Eigen::VectorXd doubles(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence()) throw InputError(at(file, node, key), "expected a list of numbers");
  Eigen::VectorXd out(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = scalar<double>(node[i], file, key + "[" + std::to_string(i) + "]");
  return out;
}
std::vector<int> integers(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence()) throw InputError(at(file, node, key), "expected a list of integers");
  std::vector<int> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(scalar<int>(node[i], file, key + "[" + std::to_string(i) + "]"));
  return out;
}
// Rows of a matrix, flattened row-major.
std::vector<float> rows(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence()) throw InputError(at(file, node, key), "expected a list of rows");
  std::vector<float> out;
  for (std::size_t r = 0; r < node.size(); ++r) {
    const auto row = numbers(node[r], file, key + "[" + std::to_string(r) + "]");
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

Space readSpaceFields(const YAML::Node& node, const std::string& file, const std::string& key) {
  const auto kind = scalar<std::string>(child(node, "kind", file, key), file, key + ".kind");
  if (kind == "discrete") return Space::discrete(scalar<int>(child(node, "n", file, key), file, key + ".n"));
  if (kind == "multi_discrete")
    return Space::multiDiscrete(integers(child(node, "nvec", file, key), file, key + ".nvec"));
  if (kind != "box") throw InputError(at(file, node, key + ".kind"), "unknown space kind '" + kind + "'");
  const float inf = std::numeric_limits<float>::infinity();
  const auto low = numbers(child(node, "low", file, key), file, key + ".low", -inf);
  const auto high = numbers(child(node, "high", file, key), file, key + ".high", inf);
  if (low.size() != high.size()) throw InputError(at(file, node, key + ".high"), "low and high differ in length");
  return Space::box(Eigen::Map<const Eigen::VectorXf>(low.data(), static_cast<Eigen::Index>(low.size())),
                    Eigen::Map<const Eigen::VectorXf>(high.data(), static_cast<Eigen::Index>(high.size())),
                    integers(child(node, "shape", file, key), file, key + ".shape"));
}

}  // namespace

Space readModelSpace(const YAML::Node& node, const std::string& file, const std::string& key) {
  // The space's own checks (a shape that does not hold the bounds, no choices) name no file.
  try {
    return readSpaceFields(node, file, key);
  } catch (const InputError& e) {
    if (!e.where().file.empty()) throw;
    throw InputError(at(file, node, key), e.message());
  }
}

namespace {

Space space(const YAML::Node& node, const std::string& file, const std::string& key) {
  return readModelSpace(node, file, key);
}

LayerData layer(const YAML::Node& node, const std::string& file, const std::string& key) {
  // Kind and sizes, then the fields of the kind.
  LayerData d;
  d.where = at(file, node, key);
  d.kind = scalar<std::string>(child(node, "kind", file, key), file, key + ".kind");
  d.in = scalar<int>(child(node, "in", file, key), file, key + ".in");
  d.out = scalar<int>(child(node, "out", file, key), file, key + ".out");
  auto field = [&](const char* name) { return child(node, name, file, key); };
  auto integer = [&](const char* name) { return scalar<int>(field(name), file, key + "." + name); };
  if (d.kind == "linear" || d.kind == "conv2d") {
    d.weight = rows(field("weight"), file, key + ".weight");
    d.bias = numbers(field("bias"), file, key + ".bias");
  }
  if (d.kind == "conv2d") {
    d.conv = {integer("in_channels"), integer("in_height"), integer("in_width"), integer("out_channels"),
              integer("kernel"),      integer("stride"),    integer("padding")};
  }
  if (d.kind == "layer_norm") {
    d.weight = numbers(field("gain"), file, key + ".gain");
    d.bias = numbers(field("bias"), file, key + ".bias");
  }
  if (d.kind == "batch_norm") {
    d.weight = numbers(field("gamma"), file, key + ".gamma");
    d.bias = numbers(field("beta"), file, key + ".beta");
    d.runningMean = numbers(field("running_mean"), file, key + ".running_mean");
    d.runningVariance = numbers(field("running_var"), file, key + ".running_var");
  }
  if (d.kind == "image_features") {
    d.image.channels = integer("channels");
    d.image.height = integer("height");
    d.image.width = integer("width");
    d.image.imageChannels = integer("image_channels");
    d.image.featuresDim = integer("features_dim");
    d.image.extraIndices = integers(field("extra_indices"), file, key + ".extra_indices");
    const YAML::Node inner = field("layers");
    for (std::size_t i = 0; i < inner.size(); ++i) {
      d.inner.push_back(layer(inner[i], file, key + ".layers[" + std::to_string(i) + "]"));
      if (d.inner.back().kind == "conv2d")
        d.image.conv.push_back(
            {d.inner.back().conv.outChannels, d.inner.back().conv.kernel, d.inner.back().conv.stride});
    }
  }
  return d;
}

}  // namespace

PolicyModel readModelJson(const std::string& text, const std::string& file) {
  YAML::Node doc;
  try {
    doc = loadYamlText(text, file);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1, ""}, "not valid JSON: " + e.msg);
  }
  // Header: format, version, scene, algorithm, step.
  if (!doc.IsMap() || !doc["format"] || doc["format"].as<std::string>("") != "robodojo-model")
    throw InputError({file, 1, 0, "format"}, "not a RoboDojo model (expected format \"robodojo-model\")");
  if (scalar<int>(child(doc, "version", file, ""), file, "version") != 1)
    throw InputError(at(file, doc["version"], "version"), "unsupported model version (this build reads 1)");
  PolicyModel model;
  model.scene = scalar<std::string>(child(doc, "scene", file, ""), file, "scene");
  model.algorithm = scalar<std::string>(child(doc, "algorithm", file, ""), file, "algorithm");
  model.step = doc["step"] ? scalar<long long>(doc["step"], file, "step") : 0;

  // Behaviours: spaces, normalization, rule, network.
  const YAML::Node behaviours = child(doc, "behaviours", file, "");
  if (!behaviours.IsSequence() || behaviours.size() == 0)
    throw InputError(at(file, behaviours, "behaviours"), "expected a non-empty list");
  for (std::size_t b = 0; b < behaviours.size(); ++b) {
    const std::string key = "behaviours[" + std::to_string(b) + "]";
    const YAML::Node node = behaviours[b];
    BehaviourModel m;
    m.name = scalar<std::string>(child(node, "name", file, key), file, key + ".name");
    m.observationSpace = space(child(node, "observation_space", file, key), file, key + ".observation_space");
    m.actionSpace = space(child(node, "action_space", file, key), file, key + ".action_space");
    m.actionRule = scalar<std::string>(child(node, "action_rule", file, key), file, key + ".action_rule");
    if (!isKnownActionRule(m.actionRule))
      throw InputError(at(file, node["action_rule"], key + ".action_rule"),
                       "unknown action rule '" + m.actionRule + "'");
    if (const YAML::Node n = child(node, "observation_normalization", file, key); !n.IsNull()) {
      const std::string nk = key + ".observation_normalization";
      ObservationNormalization norm;
      norm.mean = doubles(child(n, "mean", file, nk), file, nk + ".mean");
      norm.var = doubles(child(n, "var", file, nk), file, nk + ".var");
      norm.epsilon = scalar<double>(child(n, "epsilon", file, nk), file, nk + ".epsilon");
      norm.clip = scalar<double>(child(n, "clip", file, nk), file, nk + ".clip");
      if (norm.mean.size() != m.observationSpace.flatSize() || norm.var.size() != norm.mean.size() ||
          !norm.mean.allFinite() || !norm.var.allFinite() || (norm.var.array() < 0).any())
        throw InputError(at(file, n, nk), "mean and var need one finite value per observation (var ≥ 0)");
      m.normalization = norm;
    }
    const std::string netKey = key + ".network";
    const YAML::Node layers = child(child(node, "network", file, key), "layers", file, netKey);
    std::vector<LayerData> data;
    for (std::size_t i = 0; i < layers.size(); ++i)
      data.push_back(layer(layers[i], file, netKey + ".layers[" + std::to_string(i) + "]"));
    m.network = buildModelNetwork(data);
    if (m.network.inputSize() != m.observationSpace.flatSize())
      throw InputError(at(file, layers, netKey), "the network's input size differs from the observation space");
    model.behaviours.push_back(std::move(m));
  }
  return model;
}

}  // namespace dojo::core
