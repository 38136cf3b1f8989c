#pragma once
// Runs an exported ONNX model in ONNX Runtime through scripts/onnxruntime/run_model.js (node), for
// tests that check our export against an independent runtime.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include <array>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/train/json_text.h"

namespace dojo::core::testing {

/// onnxRuntimeMissing: why ONNX Runtime cannot run here (node or the npm package missing), or nothing.
/// runOnnxRuntime: runs `model` on float inputs (one column per sample, as our learners take them)
/// and returns each output the same way (features × samples); throws std::runtime_error on failure.

namespace detail {

inline std::filesystem::path scriptOf(const std::filesystem::path& sourceDir) {
  return sourceDir / "scripts" / "onnxruntime" / "run_model.js";
}

// Runs a shell command and returns its standard output and exit status.
inline std::pair<std::string, int> capture(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  std::array<char, 65536> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {out, status};
}

}  // namespace detail

inline std::optional<std::string> onnxRuntimeMissing(const std::filesystem::path& sourceDir) {
  if (detail::capture("node --version >/dev/null 2>&1; echo $?").first != "0\n") return "node is not installed";
  if (!std::filesystem::exists(sourceDir / "scripts/onnxruntime/node_modules/onnxruntime-node/package.json"))
    return "onnxruntime-node is not installed (bash scripts/install-deps.sh --onnx)";
  return std::nullopt;
}

inline std::map<std::string, Eigen::MatrixXf> runOnnxRuntime(const std::filesystem::path& sourceDir,
                                                             const std::filesystem::path& model,
                                                             const std::map<std::string, Eigen::MatrixXf>& inputs) {
  // Inputs as JSON: a column of ours is a row of ONNX's [N, D], so the memory order is the same.
  std::string json = "{";
  for (const auto& [name, m] : inputs) {
    json += (json.size() > 1 ? "," : "") + jsonString(name) + ":{\"dims\":[" + std::to_string(m.cols()) + "," +
            std::to_string(m.rows()) + "],\"data\":[";
    for (Eigen::Index i = 0; i < m.size(); ++i) json += (i ? "," : "") + formatFloat(m.data()[i]);
    json += "]}";
  }
  const std::filesystem::path inputFile = model.string() + ".inputs.json";
  std::ofstream(inputFile) << json << "}";
  const auto [out, status] = detail::capture("node '" + detail::scriptOf(sourceDir).string() + "' '" + model.string() +
                                             "' '" + inputFile.string() + "' 2>&1");
  if (status != 0) throw std::runtime_error("onnxruntime failed: " + out);

  // Outputs back into features × samples matrices.
  const YAML::Node doc = YAML::Load(out);
  std::map<std::string, Eigen::MatrixXf> outputs;
  for (const auto& entry : doc["outputs"]) {
    const YAML::Node dims = entry.second["dims"], data = entry.second["data"];
    const auto samples = dims[0].as<Eigen::Index>();
    const Eigen::Index features = dims.size() > 1 ? dims[1].as<Eigen::Index>() : 1;
    Eigen::MatrixXf m(features, samples);
    for (std::size_t i = 0; i < data.size(); ++i) m.data()[i] = data[i].as<float>();
    outputs[entry.first.as<std::string>()] = m;
  }
  return outputs;
}

}  // namespace dojo::core::testing
