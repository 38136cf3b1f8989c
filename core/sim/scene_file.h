#pragma once
// Scene files: the YAML description of a world (physics settings, bodies, robots, markers and the
// scene's own parameters), validated on load with file, line and key in every error.
//
//   gravity: [0, 0, -9.81]          # m/s²
//   time_step: 0.004166667          # s (240 Hz)
//   solver_iterations: 50
//   bodies:
//     - {name: table, shape: box, size: [0.4, 0.8, 0.04], static: true, friction: 0.8,
//        color: [0.5, 0.35, 0.2, 1], position: [0.3, 0, 0.68], rotation: {rpy_deg: [0, 0, 0]}}
//     - {name: box, shape: box, size: [0.1, 0.2, 0.1], mass: 0.3, position: [0.25, 0, 0.75],
//        rotation: {quaternion: [1, 0, 0, 0]}}          # w, x, y, z
//     - {name: wedge, shape: convex_mesh, mass: 0.1, position: [0.3, 0.2, 0.75],   # hull of 4..1000 points
//        vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.05]]}
//     - {name: rock, shape: compound, mass: 0.1, position: [0.2, 0, 0.75],         # 1..256 convex pieces
//        pieces: [{shape: box, size: [0.04, 0.04, 0.02]}, {shape: sphere, size: 0.02, position: [0, 0, 0.02]}]}
//   robots:
//     - {name: icub, builder: humanoid_upper_body, params: {forearm_length: 0.14}, position: [0, 0, 0.8]}
//   markers:
//     - {name: right_target_1, kind: point, position: [0.2, -0.1, 0.8]}
//     - {name: reach_area, kind: area, position: [0.2, 0, 0.8], size: [0.2, 0.3, 0.2]}
//   params: {max_episode_steps: 30}   # the scene's own ParamSpecs

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/base/input_error.h"
#include "core/params/param_set.h"
#include "core/sim/camera_scene_file.h"
#include "core/sim/world.h"

namespace dojo::sim {

/// A robot entry: which builder, with which parameters, where.
struct SceneRobot {
  /// Unique name among robots.
  std::string name;
  /// Id in robotBuilderRegistry().
  std::string builder;
  /// The builder's parameters (defaults where the file says nothing).
  core::ParamSet params;
  /// Pose of the robot's base.
  Pose pose;
  /// 1-based line of the entry (0 when made in code).
  int line = 0;
};

/// A named point or box-shaped area that a scene reads (targets, start and goal positions, spawn areas).
struct SceneMarker {
  enum class Kind { Point, Area };
  /// Unique name among markers.
  std::string name;
  Kind kind = Kind::Point;
  /// Point position or area centre, m.
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  /// Area full extents, m (zero for points).
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  /// 1-based line of the entry (0 when made in code).
  int line = 0;
};

// NOLINT below: the implicit move assignment copies `params` (YAML::Node has no move) and is
// therefore noexcept(false), so a throw from yaml-cpp propagates like any other instead of terminating.
/// A whole scene file, validated.
struct SceneDescription {  // NOLINT(bugprone-exception-escape)
  /// The file it came from (for error messages), or a label such as "<text>".
  std::string file;
  WorldSettings world;
  std::vector<BodySpec> bodies;
  /// 1-based line of each body entry, parallel to `bodies`.
  std::vector<int> bodyLines;
  std::vector<SceneRobot> robots;
  std::vector<SceneMarker> markers;
  /// The `cameras:` list (camera_scene_file.h).
  std::vector<SceneCamera> cameras;
  /// The `params:` mapping as written (applied with applySceneParams).
  YAML::Node params;

  /// The marker with this name, or nullptr.
  const SceneMarker* findMarker(const std::string& name) const;
  /// The marker with this name and kind; throws InputError naming the file when it is missing or
  /// has the wrong kind ("a marker the scene needs").
  const SceneMarker& requireMarker(const std::string& name, SceneMarker::Kind kind) const;
  /// Every marker whose name starts with `prefix`, in file order.
  std::vector<const SceneMarker*> markersWithPrefix(const std::string& prefix) const;
  /// Index of the body with this name in `bodies`, or −1.
  int findBody(const std::string& name) const;
};

/// Reads and validates a scene file; throws InputError (file, line, key) for any bad value.
SceneDescription loadSceneFile(const std::filesystem::path& path);
/// Validates scene text; `source` names it in errors.
SceneDescription parseSceneText(const std::string& text, const std::string& source);

/// Writes the file's `params:` into `params`, key by key (unknown keys and bad values throw
/// InputError with the file's line and the key `params.<key>`). Only keys that still hold their
/// default are overwritten, so values a run sets explicitly win over the scene file.
void applySceneParams(const SceneDescription& scene, core::ParamSet& params);

/// Adds every body and robot of the scene to a world. `adjust` may edit each robot's spec (for
/// example its collision filters) before it is built.
void buildWorld(const SceneDescription& scene, World& world, const std::function<void(RobotSpec&)>& adjust = {});

}  // namespace dojo::sim
