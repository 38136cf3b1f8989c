#include "core/train/model_file_reader.h"

#include <cmath>
#include <fstream>
#include <numeric>

#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// The network's outputs must fit the action rule and the action space.
void requireRuleFits(const BehaviourModel& b, int index, const std::string& file) {
  const InputLocation where{file, 0, 0, "behaviours[" + std::to_string(index) + "].action_rule"};
  const Space& a = b.actionSpace;
  const int outputs = b.network.outputSize();
  const bool discreteRule = b.actionRule == "argmax" || b.actionRule == "multi_argmax";
  if (discreteRule == (a.kind == Space::Kind::Box))
    throw InputError(where, "rule '" + b.actionRule + "' does not fit the action space " + a.describe());
  if (b.actionRule == "argmax" && a.kind != Space::Kind::Discrete)
    throw InputError(where, "argmax needs a Discrete action space, not " + a.describe());
  if (b.actionRule == "argmax" && outputs != a.nvec.at(0))
    throw InputError(where, "the network gives " + std::to_string(outputs) + " scores for " + a.describe());
  if (b.actionRule == "multi_argmax" && outputs != std::accumulate(a.nvec.begin(), a.nvec.end(), 0))
    throw InputError(where, "the network gives " + std::to_string(outputs) + " scores for " + a.describe());
  if (!discreteRule && outputs < a.low.size())
    throw InputError(where, "the network gives " + std::to_string(outputs) + " outputs for " + a.describe());
}

// Two spaces are the same when kind, sizes, choices and bounds agree.
bool sameSpace(const Space& a, const Space& b) {
  if (a.kind != b.kind || a.flatSize() != b.flatSize() || a.nvec != b.nvec) return false;
  if (a.kind != Space::Kind::Box) return true;
  for (Eigen::Index i = 0; i < a.low.size(); ++i) {
    const bool lowSame =
        a.low[i] == b.low[i] || std::abs(a.low[i] - b.low[i]) <= 1e-5f * std::max(1.0f, std::abs(b.low[i]));
    const bool highSame =
        a.high[i] == b.high[i] || std::abs(a.high[i] - b.high[i]) <= 1e-5f * std::max(1.0f, std::abs(b.high[i]));
    if (!lowSame || !highSame) return false;
  }
  return true;
}

}  // namespace

PolicyModel readModelFile(const std::filesystem::path& path) {
  // The bytes, then the format by content: JSON opens with '{', anything else is tried as ONNX, except
  // that a .json file is read as JSON whatever it holds (so its error is about JSON, not protobuf).
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw InputError({path.string(), 0, 0, "--model"}, "cannot read the model file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto first = bytes.find_first_not_of(" \t\r\n");
  const bool json = (first != std::string::npos && bytes[first] == '{') || path.extension() == ".json";
  PolicyModel model = json ? readModelJson(bytes, path.string()) : readModelOnnx(bytes, path.string());
  for (std::size_t b = 0; b < model.behaviours.size(); ++b)
    requireRuleFits(model.behaviours[b], static_cast<int>(b), path.string());
  return model;
}

void requireModelFits(const PolicyModel& model, int b, const Space& observation, const Space& action,
                      const std::string& sceneId, const std::string& file) {
  const BehaviourModel& m = model.behaviours.at(static_cast<std::size_t>(b));
  const std::string key = "behaviours[" + std::to_string(b) + "]";
  const std::string trained = "the model (trained on '" + model.scene + "') ";
  // A normalized model stores the normalized space (bounds ±clip): then only the shape must agree.
  const bool sameShape = m.observationSpace.kind == observation.kind &&
                         m.observationSpace.flatSize() == observation.flatSize() &&
                         m.observationSpace.shape == observation.shape;
  if (!(sameSpace(m.observationSpace, observation) || (m.normalization && sameShape)))
    throw InputError({file, 0, 0, key + ".observation_space"}, trained + "observes " + m.observationSpace.describe() +
                                                                   " but scene '" + sceneId + "' gives " +
                                                                   observation.describe());
  if (!sameSpace(m.actionSpace, action))
    throw InputError(
        {file, 0, 0, key + ".action_space"},
        trained + "acts in " + m.actionSpace.describe() + " but scene '" + sceneId + "' takes " + action.describe());
}

}  // namespace dojo::core
