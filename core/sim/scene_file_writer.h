#pragma once
// Writing scene files: the inverse of parseSceneText, for the scene editor's "Save".

#include <filesystem>
#include <string>

#include "core/sim/scene_file.h"

namespace dojo::sim {

/// The scene as YAML text that parseSceneText reads back to an equal description.
std::string sceneToYaml(const SceneDescription& scene);
/// Writes sceneToYaml atomically (temp file, fsync, rename); throws std::runtime_error naming the file on I/O failure.
void saveSceneFile(const SceneDescription& scene, const std::filesystem::path& path);

}  // namespace dojo::sim
