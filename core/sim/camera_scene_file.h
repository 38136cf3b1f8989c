#pragma once
// The `cameras:` section of scene files: one flow mapping per camera, its name plus any
// CameraConfig key, read with file, line and key in every error and written back exactly.
//
//   cameras:
//     - {name: wrist, mount: gripper, position: [0, 0.0573, 0.0451], rotation: [0, 0, -0.1305, 0.9914]}
//     - {name: overview, position: [0.6, 0, 0.8], rotation: [0, 0.7071, -0.7071, 0], focal_jitter: 0}

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/sim/camera_config.h"
#include "core/sim/camera_sensor.h"

namespace dojo::sim {

struct SceneDescription;

/// A camera entry of a scene file.
struct SceneCamera {
  /// Unique among the scene's cameras, bodies, robots and markers.
  std::string name;
  /// Its settings (defaults where the file says nothing).
  CameraConfig config;
  /// 1-based line of the entry (0 when made in code).
  int line = 0;
};

/// Reads a scene's `cameras:` list (absent or null: none). Keys are `name` and CameraConfig's;
/// values are checked against its ParamSpecs and validateCameraConfig, and a mount must name one of
/// the scene's bodies or "<robot>/<link>" / "<robot>/base" of its robots. Throws InputError with the
/// scene's file, the line and the key ("cameras[0].fx").
std::vector<SceneCamera> parseSceneCameras(const YAML::Node& list, const SceneDescription& scene);

/// Writes `cameras:` (nothing when there are none): each camera one flow mapping, its name then the
/// keys whose values differ from the defaults, numbers as the shortest text that reads back exactly.
void emitSceneCameras(YAML::Emitter& out, const std::vector<SceneCamera>& cameras);

/// A sensor for each of the scene's cameras on a world built from it (buildWorld), in file order;
/// errors name the scene's file and the camera's line.
std::vector<CameraSensor> makeSceneCameras(const SceneDescription& scene, const World& world);

}  // namespace dojo::sim
