#pragma once
// ONNX export of a policy-only model: one graph with the observation normalization, the network
// and the deterministic action rule inside it (format in core/train/README.md, "ONNX export").

#include <string>

#include "core/train/policy_model.h"

namespace dojo::core {

/// Graph input and output names of behaviour `index` of `model`: "obs" → "action" (and "logits"
/// or "q_values" for the discrete rules) for a single behaviour, "obs_<name>" → "action_<name>"
/// (and "logits_<name>" …) when there are several.
struct OnnxBehaviourNames {
  std::string input;
  std::string action;
  /// The network's raw output for the discrete rules ("logits", or "q_values" for DQN); empty otherwise.
  std::string scores;
};
OnnxBehaviourNames onnxBehaviourNames(const PolicyModel& model, int index);

/// The serialized ONNX ModelProto (IR 8, opset 17) of `model`; observations are float [N, obs],
/// actions float [N, action] (discrete actions as their index). Throws InputError naming `where`
/// when a layer kind has no ONNX form.
std::string writeOnnxModel(const PolicyModel& model, const std::string& where);

}  // namespace dojo::core
