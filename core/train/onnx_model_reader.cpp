// The ONNX model reader: only graphs of the shape onnx_model_writer.cpp writes (its node groups
// "normalize", "layer<i>", "head" per behaviour), each group's ops and tensors checked, so a file
// from elsewhere or a damaged one is refused with the field that is wrong.
#include <onnx/onnx_pb.h>
#include <yaml-cpp/yaml.h>

#include <map>

#include "core/train/model_file_reader.h"
#include "core/train/model_network_builder.h"
#include "core/train/onnx_model_format.h"

namespace dojo::core {
namespace {

// The graph's nodes grouped by name ("<group>/<op><n>") and its initializers by name.
class GraphView {
 public:
  GraphView(const onnx::GraphProto& graph, std::string file) : m_file(std::move(file)) {
    for (const auto& t : graph.initializer()) m_tensors[t.name()] = &t;
    for (const auto& n : graph.node()) {
      const auto slash = n.name().rfind('/');
      if (slash == std::string::npos) throw error("graph.node", "node '" + n.name() + "' is not one of ours");
      m_groups[n.name().substr(0, slash)].push_back(&n);
    }
  }
  InputError error(const std::string& key, const std::string& message) const {
    return InputError({m_file, 0, 0, key}, message);
  }
  // The nodes of a group (empty when there is none).
  const std::vector<const onnx::NodeProto*>& group(const std::string& name) const {
    static const std::vector<const onnx::NodeProto*> none;
    const auto it = m_groups.find(name);
    return it == m_groups.end() ? none : it->second;
  }
  bool hasGroup(const std::string& name) const { return m_groups.count(name) > 0; }
  // A float initializer's values, checking its element count when `count` ≥ 0.
  std::vector<float> floats(const std::string& name, long long count = -1) const {
    const onnx::TensorProto& t = tensor(name, onnx::TensorProto::FLOAT);
    std::vector<float> values(t.float_data().begin(), t.float_data().end());
    if (count >= 0 && static_cast<long long>(values.size()) != count)
      throw error("initializer " + name,
                  "expected " + std::to_string(count) + " values, found " + std::to_string(values.size()));
    return values;
  }
  std::vector<long long> ints(const std::string& name) const {
    const onnx::TensorProto& t = tensor(name, onnx::TensorProto::INT64);
    return {t.int64_data().begin(), t.int64_data().end()};
  }
  std::vector<long long> dims(const std::string& name) const {
    const auto it = m_tensors.find(name);
    if (it == m_tensors.end()) throw error("initializer " + name, "missing");
    return {it->second->dims().begin(), it->second->dims().end()};
  }
  // The node of `op` in `nodes`, required.
  const onnx::NodeProto& op(const std::vector<const onnx::NodeProto*>& nodes, const std::string& type,
                            const std::string& group) const {
    for (const auto* n : nodes)
      if (n->op_type() == type) return *n;
    throw error("graph.node " + group, "expected a " + type + " node");
  }
  // Input `i` of a node, required (a node with fewer inputs is refused, not indexed past its end).
  const std::string& inputOf(const onnx::NodeProto& n, int i) const {
    if (i >= n.input_size())
      throw error("graph.node " + n.name(), "expected " + n.op_type() + " with at least " + std::to_string(i + 1) +
                                                " inputs, found " + std::to_string(n.input_size()));
    return n.input(i);
  }
  static long long attribute(const onnx::NodeProto& n, const std::string& name, long long fallback) {
    for (const auto& a : n.attribute())
      if (a.name() == name) return a.type() == onnx::AttributeProto::INTS && a.ints_size() ? a.ints(0) : a.i();
    return fallback;
  }

 private:
  const onnx::TensorProto& tensor(const std::string& name, int type) const {
    const auto it = m_tensors.find(name);
    if (it == m_tensors.end()) throw error("initializer " + name, "missing");
    if (it->second->data_type() != type) throw error("initializer " + name, "has the wrong element type");
    return *it->second;
  }
  std::string m_file;
  std::map<std::string, const onnx::TensorProto*> m_tensors;
  std::map<std::string, std::vector<const onnx::NodeProto*>> m_groups;
};

// A Gemm group: weight [out, in] and bias.
LayerData linearOf(const GraphView& g, const std::string& group) {
  const onnx::NodeProto& gemm = g.op(g.group(group), "Gemm", group);
  if (gemm.input_size() != 3 || GraphView::attribute(gemm, "transB", 0) != 1)
    throw g.error("graph.node " + group, "expected Gemm(x, W, b) with transB = 1");
  const auto dims = g.dims(g.inputOf(gemm, 1));
  if (dims.size() != 2) throw g.error("initializer " + g.inputOf(gemm, 1), "expected a matrix");
  LayerData d;
  d.kind = "linear";
  d.out = static_cast<int>(dims[0]);
  d.in = static_cast<int>(dims[1]);
  d.weight = g.floats(g.inputOf(gemm, 1), dims[0] * dims[1]);
  d.bias = g.floats(g.inputOf(gemm, 2), dims[0]);
  return d;
}

// A Conv group over a c × h × w input.
LayerData convOf(const GraphView& g, const std::string& group, int c, int h, int w) {
  const onnx::NodeProto& conv = g.op(g.group(group), "Conv", group);
  const auto dims = g.dims(g.inputOf(conv, 1));
  if (dims.size() != 4 || dims[1] != c || dims[2] != dims[3])
    throw g.error("initializer " + g.inputOf(conv, 1), "expected filters [out, " + std::to_string(c) + ", k, k]");
  LayerData d;
  d.kind = "conv2d";
  d.conv = {c,
            h,
            w,
            static_cast<int>(dims[0]),
            static_cast<int>(dims[2]),
            static_cast<int>(GraphView::attribute(conv, "strides", 1)),
            static_cast<int>(GraphView::attribute(conv, "pads", 0))};
  if (d.conv.padding != 0) throw g.error("graph.node " + group, "only valid (unpadded) convolutions are read");
  d.in = d.conv.inputSize();
  d.out = d.conv.outputSize();
  d.weight = g.floats(g.inputOf(conv, 1), dims[0] * dims[1] * dims[2] * dims[3]);
  d.bias = g.floats(g.inputOf(conv, 2), dims[0]);
  return d;
}

// An image_features group: reshape, optional channel slice, conv/relu pairs, flatten, Gemm, relu, extras.
LayerData imageFeaturesOf(const GraphView& g, const std::string& group, int in) {
  LayerData d;
  d.kind = "image_features";
  const auto shape = g.ints(g.inputOf(g.op(g.group(group), "Reshape", group), 1));
  if (shape.size() != 4) throw g.error("initializer " + group + ".shape", "expected [-1, C, H, W]");
  d.image.channels = static_cast<int>(shape[1]);
  d.image.height = static_cast<int>(shape[2]);
  d.image.width = static_cast<int>(shape[3]);
  d.image.imageChannels = d.image.channels;
  for (const auto* n : g.group(group)) {
    if (n->op_type() == "Slice") {
      const auto ends = g.ints(g.inputOf(*n, 2));
      if (ends.empty()) throw g.error("initializer " + g.inputOf(*n, 2), "expected the channel count");
      d.image.imageChannels = static_cast<int>(ends[0]);
    }
    if (n->op_type() == "Gather")
      for (long long index : g.ints(g.inputOf(*n, 1))) d.image.extraIndices.push_back(static_cast<int>(index));
  }
  // The inner groups in order: conv, relu, …, linear, relu.
  int c = d.image.imageChannels, h = d.image.height, w = d.image.width, features = 0;
  for (int i = 0; g.hasGroup(group + "." + std::to_string(i)); ++i) {
    const std::string sub = group + "." + std::to_string(i);
    const std::string type = g.group(sub).front()->op_type();
    if (type == "Conv") {
      d.inner.push_back(convOf(g, sub, c, h, w));
      c = d.inner.back().conv.outChannels;
      h = d.inner.back().conv.outHeight();
      w = d.inner.back().conv.outWidth();
      d.image.conv.push_back({c, d.inner.back().conv.kernel, d.inner.back().conv.stride});
      features = c * h * w;
    } else if (type == "Gemm") {
      d.inner.push_back(linearOf(g, sub));
      features = d.inner.back().out;
      d.image.featuresDim = features;
    } else if (type == "Relu") {
      LayerData relu;
      relu.kind = "relu";
      relu.in = relu.out = features;
      d.inner.push_back(relu);
    } else {
      throw g.error("graph.node " + sub, "unexpected " + type + " node in the image trunk");
    }
  }
  d.in = in;
  d.out = d.image.featuresDim + static_cast<int>(d.image.extraIndices.size());
  return d;
}

// One "layer<i>" group as LayerData; `in` is the previous output size.
LayerData layerOf(const GraphView& g, const std::string& group, int in) {
  const auto& nodes = g.group(group);
  const std::string first = nodes.empty() ? (g.hasGroup(group + ".0") ? "Conv" : "") : nodes.front()->op_type();
  LayerData d;
  if (first == "Gemm") {
    d = linearOf(g, group);
  } else if (first == "Reshape") {
    d = imageFeaturesOf(g, group, in);
  } else if (first == "LayerNormalization" || first == "BatchNormalization") {
    const onnx::NodeProto& n = *nodes.front();
    d.kind = first == "LayerNormalization" ? "layer_norm" : "batch_norm";
    d.in = d.out = in;
    d.weight = g.floats(g.inputOf(n, 1), in);
    d.bias = g.floats(g.inputOf(n, 2), in);
    if (d.kind == "batch_norm") {
      d.runningMean = g.floats(g.inputOf(n, 3), in);
      d.runningVariance = g.floats(g.inputOf(n, 4), in);
    }
  } else if (first == "Sigmoid" && nodes.size() == 2 && nodes[1]->op_type() == "Mul") {
    d.kind = "swish";
    d.in = d.out = in;
  } else if (nodes.size() == 1 && (first == "Tanh" || first == "Relu" || first == "Sigmoid" || first == "Identity")) {
    d.kind = first == "Tanh" ? "tanh" : first == "Relu" ? "relu" : first == "Sigmoid" ? "sigmoid" : "identity";
    d.in = d.out = in;
  } else {
    throw g.error("graph.node " + group, "not a layer this reader knows (" + first + ")");
  }
  d.where = {"", 0, 0, "graph.node " + group};
  return d;
}

}  // namespace

PolicyModel readModelOnnx(const std::string& bytes, const std::string& file) {
  // The protobuf, its versions and our metadata.
  onnx::ModelProto proto;
  if (!proto.ParseFromString(bytes))
    throw InputError({file, 0, 0, "ModelProto"}, "not an ONNX model (protobuf does not parse)");
  std::map<std::string, std::string> meta;
  for (const auto& entry : proto.metadata_props()) meta[entry.key()] = entry.value();
  if (meta["robodojo.format"] != "robodojo-onnx")
    throw InputError({file, 0, 0, "metadata_props.robodojo.format"},
                     "not an ONNX model written by robodojo export (only those are read)");
  if (meta["robodojo.version"] != std::to_string(kOnnxFormatVersion))
    throw InputError({file, 0, 0, "metadata_props.robodojo.version"},
                     "unsupported version '" + meta["robodojo.version"] + "'");
  if (proto.opset_import_size() != 1 || proto.opset_import(0).version() != kOnnxOpset)
    throw InputError({file, 0, 0, "opset_import"},
                     "expected the default domain at opset " + std::to_string(kOnnxOpset));
  PolicyModel model;
  model.scene = meta["robodojo.scene"];
  model.algorithm = meta["robodojo.algorithm"];
  try {
    model.step = std::stoll(meta["robodojo.step"]);
  } catch (const std::exception&) {
    throw InputError({file, 0, 0, "metadata_props.robodojo.step"}, "expected an integer");
  }
  YAML::Node behaviours;
  try {
    behaviours = YAML::Load(meta["robodojo.behaviours"]);
  } catch (const YAML::Exception&) {
    throw InputError({file, 0, 0, "metadata_props.robodojo.behaviours"}, "not valid JSON");
  }
  if (!behaviours.IsSequence() || behaviours.size() == 0)
    throw InputError({file, 0, 0, "metadata_props.robodojo.behaviours"}, "expected a non-empty list");

  // Per behaviour: spaces and rule from the metadata, normalization and layers from the graph.
  const GraphView g(proto.graph(), file);
  for (std::size_t b = 0; b < behaviours.size(); ++b) {
    const std::string key = "metadata_props.robodojo.behaviours[" + std::to_string(b) + "]";
    const YAML::Node node = behaviours[b];
    BehaviourModel m;
    try {
      m.name = node["name"].as<std::string>();
      m.actionRule = node["action_rule"].as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError({file, 0, 0, key}, "needs name and action_rule");
    }
    m.observationSpace = readModelSpace(node["observation_space"], file, key + ".observation_space");
    m.actionSpace = readModelSpace(node["action_space"], file, key + ".action_space");
    if (!isKnownActionRule(m.actionRule)) throw InputError({file, 0, 0, key + ".action_rule"}, "unknown action rule");
    const std::string prefix = behaviours.size() == 1 ? "" : m.name + "/";
    int size = m.observationSpace.flatSize();
    if (g.hasGroup(prefix + "normalize")) {
      const auto& nodes = g.group(prefix + "normalize");
      const auto mean = g.floats(g.inputOf(g.op(nodes, "Sub", prefix + "normalize"), 1), size);
      const auto scale = g.floats(g.inputOf(g.op(nodes, "Div", prefix + "normalize"), 1), size);
      const auto clip = g.floats(g.inputOf(g.op(nodes, "Clip", prefix + "normalize"), 2), 1);
      // √(var + ε) was stored as one float: var = scale², ε = 0 gives the same divisor.
      ObservationNormalization n;
      n.mean = Eigen::Map<const Eigen::VectorXf>(mean.data(), size).cast<double>();
      n.var = Eigen::Map<const Eigen::VectorXf>(scale.data(), size).cast<double>().array().square();
      n.epsilon = 0.0;
      n.clip = clip[0];
      if ((n.var.array() <= 0.0).any())
        throw InputError({file, 0, 0, "initializer " + prefix + "normalize.std"}, "must be positive");
      m.normalization = n;
    }
    std::vector<LayerData> layers;
    for (int i = 0;
         g.hasGroup(prefix + "layer" + std::to_string(i)) || g.hasGroup(prefix + "layer" + std::to_string(i) + ".0");
         ++i) {
      layers.push_back(layerOf(g, prefix + "layer" + std::to_string(i), size));
      layers.back().where.file = file;
      for (auto& inner : layers.back().inner) inner.where = layers.back().where;
      size = layers.back().out;
    }
    if (layers.empty()) throw InputError({file, 0, 0, "graph.node " + prefix + "layer0"}, "no network layers");
    m.network = buildModelNetwork(layers);
    // The head must apply the declared rule.
    const auto& head = g.group(prefix + "head");
    const char* needed = m.actionRule == "argmax"         ? "ArgMax"
                         : m.actionRule == "multi_argmax" ? "Split"
                         : m.actionRule == "clip"         ? "Min"
                                                          : "Tanh";
    g.op(head, needed, prefix + "head");
    model.behaviours.push_back(std::move(m));
  }
  return model;
}

}  // namespace dojo::core
