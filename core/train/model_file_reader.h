#pragma once
// Reads a policy-only model file back: RoboDojo's JSON model ("robodojo-model") or the ONNX
// files `robodojo export --format onnx` writes (only that graph shape; see onnx_model_reader.cpp).

#include <filesystem>
#include <string>

#include "core/train/policy_model.h"

namespace YAML {
class Node;
}

namespace dojo::core {

/// The model in `path`, JSON or ONNX by content. Throws InputError naming the file and the field
/// (with the line for JSON) when it is unreadable, of another format, or inconsistent.
PolicyModel readModelFile(const std::filesystem::path& path);

/// The model in JSON text (`file` names it in errors).
PolicyModel readModelJson(const std::string& text, const std::string& file);
/// The model in serialized ONNX bytes (`file` names it in errors).
PolicyModel readModelOnnx(const std::string& bytes, const std::string& file);

/// Throws InputError naming `file` and the field when behaviour `b` of `model` does not fit the
/// spaces of a scene's behaviour (a model trained for another scene).
void requireModelFits(const PolicyModel& model, int b, const Space& observation, const Space& action,
                      const std::string& sceneId, const std::string& file);

/// A space as the model formats store it (modelSpaceJson's form), read from a parsed node.
Space readModelSpace(const YAML::Node& node, const std::string& file, const std::string& key);

}  // namespace dojo::core
