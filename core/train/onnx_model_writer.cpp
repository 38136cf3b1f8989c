// ONNX export: protobuf messages from Debian's libonnx (onnx/onnx_pb.h), one node group per layer.
// Node names are "<prefix><group>/<op>", and a group's tensors "<prefix><group>.<role>", so the
// reader (onnx_model_reader.cpp) can rebuild the network from the graph alone.
#include "core/train/onnx_model_writer.h"

#include <onnx/onnx_pb.h>

#include <cmath>

#include "core/base/input_error.h"
#include "core/nn/batch_norm_layer.h"
#include "core/nn/conv2d_layer.h"
#include "core/nn/image_features_layer.h"
#include "core/nn/layer_norm_layer.h"
#include "core/nn/linear_layer.h"
#include "core/train/onnx_model_format.h"

namespace dojo::core {
namespace {

// Adds tensors and nodes to one graph, naming every tensor after its group.
class GraphBuilder {
 public:
  explicit GraphBuilder(onnx::GraphProto& graph) : m_graph(graph) {}

  // A float initializer of the given dimensions (row-major values).
  std::string floats(const std::string& name, const std::vector<std::int64_t>& dims, const std::vector<float>& values) {
    onnx::TensorProto* t = m_graph.add_initializer();
    t->set_name(name);
    t->set_data_type(onnx::TensorProto::FLOAT);
    for (auto d : dims) t->add_dims(d);
    for (float v : values) t->add_float_data(v);
    return name;
  }
  // An int64 initializer (shapes, indices, split sizes).
  std::string ints(const std::string& name, const std::vector<std::int64_t>& values) {
    onnx::TensorProto* t = m_graph.add_initializer();
    t->set_name(name);
    t->set_data_type(onnx::TensorProto::INT64);
    t->add_dims(static_cast<std::int64_t>(values.size()));
    for (auto v : values) t->add_int64_data(v);
    return name;
  }
  // A node of `group` with one output; returns the output's name.
  onnx::NodeProto& node(const std::string& group, const std::string& op, const std::vector<std::string>& inputs,
                        const std::string& output) {
    onnx::NodeProto* n = m_graph.add_node();
    n->set_name(group + "/" + op + std::to_string(m_graph.node_size()));
    n->set_op_type(op);
    for (const auto& input : inputs) n->add_input(input);
    n->add_output(output);
    return *n;
  }
  // Integer and float attributes.
  static void attribute(onnx::NodeProto& n, const std::string& name, std::int64_t value) {
    onnx::AttributeProto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INT);
    a->set_i(value);
  }
  static void attribute(onnx::NodeProto& n, const std::string& name, const std::vector<std::int64_t>& values) {
    onnx::AttributeProto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INTS);
    for (auto v : values) a->add_ints(v);
  }
  static void attributeFloat(onnx::NodeProto& n, const std::string& name, float value) {
    onnx::AttributeProto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::FLOAT);
    a->set_f(value);
  }
  // A graph input or output: float or int64 [batch, size].
  void value(google::protobuf::RepeatedPtrField<onnx::ValueInfoProto>* list, const std::string& name, int size) {
    onnx::ValueInfoProto* v = list->Add();
    v->set_name(name);
    onnx::TypeProto_Tensor* t = v->mutable_type()->mutable_tensor_type();
    t->set_elem_type(onnx::TensorProto::FLOAT);
    t->mutable_shape()->add_dim()->set_dim_param("batch");
    t->mutable_shape()->add_dim()->set_dim_value(size);
  }
  onnx::GraphProto& graph() { return m_graph; }

 private:
  onnx::GraphProto& m_graph;
};

std::vector<float> toFloats(const Eigen::Ref<const Eigen::VectorXf>& v) { return {v.data(), v.data() + v.size()}; }

// A Linear layer: Gemm(x, W [out, in], b, transB = 1), i.e. y = x·Wᵀ + b.
std::string addLinear(GraphBuilder& g, const std::string& group, const nn::LinearLayer& layer, const std::string& x) {
  const auto& w = layer.weight();
  std::vector<float> rowMajor;
  rowMajor.reserve(static_cast<std::size_t>(w.size()));
  for (Eigen::Index r = 0; r < w.rows(); ++r)
    for (Eigen::Index c = 0; c < w.cols(); ++c) rowMajor.push_back(w(r, c));
  const std::string weight = g.floats(group + ".weight", {w.rows(), w.cols()}, rowMajor);
  const std::string bias = g.floats(group + ".bias", {w.rows()}, toFloats(layer.bias()));
  auto& n = g.node(group, "Gemm", {x, weight, bias}, group + ".out");
  GraphBuilder::attribute(n, "transB", std::int64_t{1});
  return group + ".out";
}

// A convolution: Conv(x, W [out, in, k, k], b) with its stride and padding.
std::string addConv(GraphBuilder& g, const std::string& group, const nn::Conv2dLayer& layer, const std::string& x) {
  const nn::Conv2dShape& s = layer.shape();
  // Our filter column (c·k + ky)·k + kx is ONNX's [o, c, ky, kx] in row-major order.
  std::vector<float> weights;
  weights.reserve(static_cast<std::size_t>(layer.weight().size()));
  for (Eigen::Index o = 0; o < layer.weight().rows(); ++o)
    for (Eigen::Index p = 0; p < layer.weight().cols(); ++p) weights.push_back(layer.weight()(o, p));
  const std::string weight = g.floats(group + ".weight", {s.outChannels, s.inChannels, s.kernel, s.kernel}, weights);
  const std::string bias = g.floats(group + ".bias", {s.outChannels}, toFloats(layer.bias()));
  auto& n = g.node(group, "Conv", {x, weight, bias}, group + ".out");
  GraphBuilder::attribute(n, "kernel_shape", std::vector<std::int64_t>{s.kernel, s.kernel});
  GraphBuilder::attribute(n, "strides", std::vector<std::int64_t>{s.stride, s.stride});
  GraphBuilder::attribute(n, "pads", std::vector<std::int64_t>{s.padding, s.padding, s.padding, s.padding});
  return group + ".out";
}

// A parameter-free activation, Swish as x · Sigmoid(x).
std::string addActivation(GraphBuilder& g, const std::string& group, const std::string& kind, const std::string& x) {
  if (kind == "swish") {
    g.node(group, "Sigmoid", {x}, group + ".sigmoid");
    g.node(group, "Mul", {x, group + ".sigmoid"}, group + ".out");
  } else {
    g.node(group,
           kind == "tanh"      ? "Tanh"
           : kind == "relu"    ? "Relu"
           : kind == "sigmoid" ? "Sigmoid"
                               : "Identity",
           {x}, group + ".out");
  }
  return group + ".out";
}

// The CNN trunk: reshape to NCHW, keep the image channels, conv → ReLU per convolution, flatten,
// Linear → ReLU, then the extra features gathered from the flat input and appended.
std::string addImageFeatures(GraphBuilder& g, const std::string& group, const nn::ImageFeaturesLayer& layer,
                             const std::string& x) {
  const nn::ImageFeaturesSpec& s = layer.spec();
  g.node(group, "Reshape", {x, g.ints(group + ".shape", {-1, s.channels, s.height, s.width})}, group + ".image");
  std::string t = group + ".image";
  if (s.imageChannels < s.channels) {
    g.node(group, "Slice",
           {t, g.ints(group + ".slice_starts", {0}), g.ints(group + ".slice_ends", {s.imageChannels}),
            g.ints(group + ".slice_axes", {1})},
           group + ".channels");
    t = group + ".channels";
  }
  int inner = 0;
  for (const auto& sub : layer.layers()) {
    const std::string subGroup = group + "." + std::to_string(inner++);
    if (const auto* conv = dynamic_cast<const nn::Conv2dLayer*>(sub.get())) {
      t = addConv(g, subGroup, *conv, t);
    } else if (const auto* linear = dynamic_cast<const nn::LinearLayer*>(sub.get())) {
      auto& flatten = g.node(group, "Flatten", {t}, group + ".flat");
      GraphBuilder::attribute(flatten, "axis", std::int64_t{1});
      t = addLinear(g, subGroup, *linear, group + ".flat");
    } else {
      t = addActivation(g, subGroup, sub->kind(), t);
    }
  }
  if (s.extraIndices.empty()) return t;
  std::vector<std::int64_t> indices(s.extraIndices.begin(), s.extraIndices.end());
  auto& gather = g.node(group, "Gather", {x, g.ints(group + ".extra_indices", indices)}, group + ".extras");
  GraphBuilder::attribute(gather, "axis", std::int64_t{1});
  auto& concat = g.node(group, "Concat", {t, group + ".extras"}, group + ".out");
  GraphBuilder::attribute(concat, "axis", std::int64_t{1});
  return group + ".out";
}

// One network layer as its node group; returns the group's output tensor.
std::string addLayer(GraphBuilder& g, const std::string& group, const nn::Layer& layer, const float* parameters,
                     const std::string& x, const std::string& where) {
  const std::string kind = layer.kind();
  const int size = layer.outputSize();
  if (const auto* linear = dynamic_cast<const nn::LinearLayer*>(&layer)) return addLinear(g, group, *linear, x);
  if (const auto* image = dynamic_cast<const nn::ImageFeaturesLayer*>(&layer))
    return addImageFeatures(g, group, *image, x);
  if (kind == "layer_norm") {
    const Eigen::Map<const Eigen::VectorXf> gain(parameters, size), bias(parameters + size, size);
    auto& n = g.node(
        group, "LayerNormalization",
        {x, g.floats(group + ".gain", {size}, toFloats(gain)), g.floats(group + ".bias", {size}, toFloats(bias))},
        group + ".out");
    GraphBuilder::attribute(n, "axis", std::int64_t{-1});
    GraphBuilder::attributeFloat(n, "epsilon", nn::LayerNormLayer::kEpsilon);
    return group + ".out";
  }
  if (const auto* norm = dynamic_cast<const nn::BatchNormLayer*>(&layer)) {
    const Eigen::Map<const Eigen::VectorXf> gamma(parameters, size), beta(parameters + size, size);
    auto& n = g.node(
        group, "BatchNormalization",
        {x, g.floats(group + ".gamma", {size}, toFloats(gamma)), g.floats(group + ".beta", {size}, toFloats(beta)),
         g.floats(group + ".running_mean", {size}, toFloats(norm->runningMean())),
         g.floats(group + ".running_var", {size}, toFloats(norm->runningVariance()))},
        group + ".out");
    GraphBuilder::attributeFloat(n, "epsilon", nn::BatchNormLayer::kEpsilon);
    return group + ".out";
  }
  if (kind == "tanh" || kind == "relu" || kind == "sigmoid" || kind == "swish" || kind == "identity")
    return addActivation(g, group, kind, x);
  throw InputError({where}, "layer kind '" + kind + "' cannot be exported to ONNX");
}

// Normalization: (x − mean) / √(var + ε), clipped to ±clip.
std::string addNormalization(GraphBuilder& g, const std::string& group, const ObservationNormalization& n,
                             const std::string& x) {
  std::vector<float> mean, scale;
  for (Eigen::Index i = 0; i < n.mean.size(); ++i) {
    mean.push_back(static_cast<float>(n.mean[i]));
    scale.push_back(static_cast<float>(std::sqrt(n.var[i] + n.epsilon)));
  }
  const auto size = static_cast<std::int64_t>(mean.size());
  g.node(group, "Sub", {x, g.floats(group + ".mean", {size}, mean)}, group + ".centered");
  g.node(group, "Div", {group + ".centered", g.floats(group + ".std", {size}, scale)}, group + ".scaled");
  const auto clip = static_cast<float>(n.clip);
  g.node(group, "Clip",
         {group + ".scaled", g.floats(group + ".min", {}, {-clip}), g.floats(group + ".max", {}, {clip})},
         group + ".out");
  return group + ".out";
}

// The first `count` columns of y, when y has more.
std::string leadingColumns(GraphBuilder& g, const std::string& group, const std::string& y, int outputs, int count) {
  if (outputs == count) return y;
  g.node(group, "Slice",
         {y, g.ints(group + ".slice_starts", {0}), g.ints(group + ".slice_ends", {count}),
          g.ints(group + ".slice_axes", {1})},
         group + ".head");
  return group + ".head";
}

// The action rule on the network output y, writing the graph output `action`.
void addActionRule(GraphBuilder& g, const std::string& group, const BehaviourModel& b, const std::string& y,
                   const std::string& action) {
  const Space& space = b.actionSpace;
  const int outputs = b.network.outputSize();
  auto castToFloat = [&](const std::string& from) {
    auto& cast = g.node(group, "Cast", {from}, action);
    GraphBuilder::attribute(cast, "to", std::int64_t{onnx::TensorProto::FLOAT});
  };
  if (b.actionRule == "argmax") {
    auto& n = g.node(group, "ArgMax", {y}, group + ".index");
    GraphBuilder::attribute(n, "axis", std::int64_t{1});
    GraphBuilder::attribute(n, "keepdims", std::int64_t{1});
    castToFloat(group + ".index");
  } else if (b.actionRule == "multi_argmax") {
    // Split into the branches, argmax each, concatenate the indices.
    std::vector<std::int64_t> sizes(space.nvec.begin(), space.nvec.end());
    onnx::NodeProto& split = g.node(group, "Split", {y, g.ints(group + ".split", sizes)}, group + ".branch0");
    GraphBuilder::attribute(split, "axis", std::int64_t{1});
    for (std::size_t k = 1; k < sizes.size(); ++k) split.add_output(group + ".branch" + std::to_string(k));
    std::vector<std::string> indices;
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      indices.push_back(group + ".index" + std::to_string(k));
      auto& n = g.node(group, "ArgMax", {group + ".branch" + std::to_string(k)}, indices.back());
      GraphBuilder::attribute(n, "axis", std::int64_t{1});
      GraphBuilder::attribute(n, "keepdims", std::int64_t{1});
    }
    auto& concat = g.node(group, "Concat", indices, group + ".indices");
    GraphBuilder::attribute(concat, "axis", std::int64_t{1});
    castToFloat(group + ".indices");
  } else if (b.actionRule == "clip") {
    const int dims = static_cast<int>(space.low.size());
    const std::string head = leadingColumns(g, group, y, outputs, dims);
    g.node(group, "Max", {head, g.floats(group + ".low", {dims}, toFloats(space.low))}, group + ".above_low");
    g.node(group, "Min", {group + ".above_low", g.floats(group + ".high", {dims}, toFloats(space.high))}, action);
  } else {
    // tanh_rescale: low + 0.5 · (tanh(u) + 1) · (high − low), in predict()'s order of float operations.
    const int dims = static_cast<int>(space.low.size());
    const std::string head = leadingColumns(g, group, y, outputs, dims);
    const Eigen::VectorXf range = space.high - space.low;
    g.node(group, "Tanh", {head}, group + ".tanh");
    g.node(group, "Add", {group + ".tanh", g.floats(group + ".one", {}, {1.0f})}, group + ".shifted");
    g.node(group, "Mul", {g.floats(group + ".half", {}, {0.5f}), group + ".shifted"}, group + ".unit");
    g.node(group, "Mul", {group + ".unit", g.floats(group + ".range", {dims}, toFloats(range))}, group + ".scaled");
    g.node(group, "Add", {g.floats(group + ".low", {dims}, toFloats(space.low)), group + ".scaled"}, action);
  }
}

}  // namespace

OnnxBehaviourNames onnxBehaviourNames(const PolicyModel& model, int index) {
  const BehaviourModel& b = model.behaviours[static_cast<std::size_t>(index)];
  const std::string suffix = model.behaviours.size() == 1 ? "" : "_" + b.name;
  const bool discrete = b.actionRule == "argmax" || b.actionRule == "multi_argmax";
  const std::string scores = model.algorithm == "dqn" || model.algorithm == "bdq" ? "q_values" : "logits";
  return {"obs" + suffix, "action" + suffix, discrete ? scores + suffix : ""};
}

std::string writeOnnxModel(const PolicyModel& model, const std::string& where) {
  // The model: IR 8, the default domain at opset 17, producer and our metadata.
  onnx::ModelProto proto;
  proto.set_ir_version(kOnnxIrVersion);
  proto.set_producer_name("robodojo");
  proto.set_producer_version(std::to_string(kOnnxFormatVersion));
  proto.set_doc_string("RoboDojo policy: " + model.scene + " / " + model.algorithm);
  onnx::OperatorSetIdProto* opset = proto.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOnnxOpset);
  for (const auto& [key, value] : onnxMetadataOf(model)) {
    onnx::StringStringEntryProto* entry = proto.add_metadata_props();
    entry->set_key(key);
    entry->set_value(value);
  }

  // One chain of node groups per behaviour: normalize, layer0, layer1, …, head.
  onnx::GraphProto& graph = *proto.mutable_graph();
  graph.set_name("robodojo_policy");
  GraphBuilder g(graph);
  for (int index = 0; index < static_cast<int>(model.behaviours.size()); ++index) {
    const BehaviourModel& b = model.behaviours[static_cast<std::size_t>(index)];
    const OnnxBehaviourNames names = onnxBehaviourNames(model, index);
    const std::string prefix = model.behaviours.size() == 1 ? "" : b.name + "/";
    g.value(graph.mutable_input(), names.input, b.observationSpace.flatSize());
    std::string x = names.input;
    if (b.normalization) x = addNormalization(g, prefix + "normalize", *b.normalization, x);
    const float* parameters = b.network.parameters().data();
    for (std::size_t i = 0; i < b.network.layers().size(); ++i) {
      const nn::Layer& layer = *b.network.layers()[i];
      x = addLayer(g, prefix + "layer" + std::to_string(i), layer, parameters, x, where);
      parameters += layer.parameterCount();
    }
    // The raw scores as a named output, then the action.
    if (!names.scores.empty()) {
      g.node(prefix + "head", "Identity", {x}, names.scores);
      g.value(graph.mutable_output(), names.scores, b.network.outputSize());
    }
    addActionRule(g, prefix + "head", b, x, names.action);
    g.value(graph.mutable_output(), names.action,
            b.actionRule == "argmax"         ? 1
            : b.actionRule == "multi_argmax" ? static_cast<int>(b.actionSpace.nvec.size())
                                             : static_cast<int>(b.actionSpace.low.size()));
  }
  std::string bytes;
  if (!proto.SerializeToString(&bytes)) throw InputError({where}, "the ONNX model could not be serialized");
  return bytes;
}

}  // namespace dojo::core
