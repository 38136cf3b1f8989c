#pragma once
// What RoboDojo's ONNX files declare besides the graph: versions and the metadata_props entries
// (scene, algorithm, step and per behaviour its spaces, action rule and tensor names).

#include <string>
#include <utility>
#include <vector>

#include "core/train/policy_model.h"

namespace dojo::core {

/// ONNX IR version and default-domain opset the writer uses and the reader accepts.
inline constexpr int kOnnxIrVersion = 8;
inline constexpr int kOnnxOpset = 17;
/// Version of RoboDojo's conventions inside the file (metadata keys, node group names).
inline constexpr int kOnnxFormatVersion = 1;

/// The metadata_props entries of `model`: robodojo.format ("robodojo-onnx"), robodojo.version,
/// robodojo.scene, robodojo.algorithm, robodojo.step and robodojo.behaviours (a JSON array of
/// {name, observation_space, action_space, action_rule, input, action}).
std::vector<std::pair<std::string, std::string>> onnxMetadataOf(const PolicyModel& model);

}  // namespace dojo::core
