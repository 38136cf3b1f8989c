#include "core/train/stored_config.h"

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/base/input_error.h"
#include "core/params/yaml_load.h"

namespace dojo::core {

namespace {

// The stored config text with its scene.params.scene_file replaced (when it has one).
std::string withSceneFile(const std::string& configYaml, const std::filesystem::path& sceneFile) {
  try {
    YAML::Node root = loadYamlText(configYaml, "");
    YAML::Node params = root["scene"]["params"];
    if (!params.IsMap() || !params["scene_file"]) return configYaml;
    params["scene_file"] = sceneFile.string();
    YAML::Emitter out;
    out << root;
    return out.c_str();
  } catch (const YAML::Exception&) {
    return configYaml;  // resolveRunConfig reports the bad text with its line
  } catch (const InputError&) {
    return configYaml;  // a duplicate key, likewise reported there with its line
  }
}

// The run folder's scene.yaml for a checkpoint in <run>/checkpoints/, or empty.
std::filesystem::path sceneCopyOf(const std::filesystem::path& checkpointPath) {
  std::error_code error;
  const std::filesystem::path folder =
      std::filesystem::absolute(checkpointPath, error).lexically_normal().parent_path();
  if (error || folder.filename() != "checkpoints") return {};
  const std::filesystem::path copy = folder.parent_path() / "scene.yaml";
  return std::filesystem::is_regular_file(copy, error) ? copy : std::filesystem::path();
}

}  // namespace

RunConfig resolveStoredConfig(const Catalog& catalog, const CheckpointData& data,
                              const std::filesystem::path& checkpointPath) {
  RunConfigSources sources;
  const std::filesystem::path sceneCopy = sceneCopyOf(checkpointPath);
  sources.text = sceneCopy.empty() ? data.configYaml : withSceneFile(data.configYaml, sceneCopy);
  sources.textName = checkpointPath.string() + " (stored config)";
  return resolveRunConfig(catalog, sources);
}

}  // namespace dojo::core
