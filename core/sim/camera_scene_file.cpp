// The scene file's `cameras:` section.
//
// 1. Each entry is a mapping of `name` and CameraConfig keys; every value goes through the key's
//    ParamSpec (type and range), then validateCameraConfig checks the relations, each error at the
//    line of the offending key (or of the entry when the key is missing).
// 2. A mount names a drawable of the scene: a body, or "<robot>/<link>" and "<robot>/base", the
//    link names coming from the robot's builder (the same spec buildWorld adds).
// 3. Writing emits only the keys that differ from the defaults, numbers as formatParamValue's
//    shortest exact text, so a written file reads back to the same configs bit for bit.
#include "core/sim/camera_scene_file.h"

#include <algorithm>
#include <set>

#include "core/base/text_match.h"
#include "core/sim/robot_builder.h"
#include "core/sim/scene_file.h"

namespace dojo::sim {
namespace {

using core::InputError;
using core::InputLocation;

InputLocation locate(const YAML::Node& node, const std::string& file, const std::string& key) {
  InputLocation where{.file = file, .key = key};
  if (node.IsDefined() && node.Mark().line >= 0) {
    where.line = node.Mark().line + 1;
    where.column = node.Mark().column + 1;
  }
  return where;
}

// The names a mount may take in this scene: bodies, then each robot's base and links.
std::vector<std::string> drawableNames(const SceneDescription& scene) {
  std::vector<std::string> names;
  for (const BodySpec& body : scene.bodies) names.push_back(body.name);
  for (const SceneRobot& robot : scene.robots) {
    const RobotSpec spec = buildRobot(
        robotBuilderRegistry().find(robot.builder, {.file = scene.file, .line = robot.line}, "robot builder"),
        robot.params, robot.pose, robot.name, std::filesystem::path(scene.file).parent_path());
    names.push_back(robot.name + "/base");
    for (const LinkSpec& link : spec.links) names.push_back(robot.name + "/" + link.name);
  }
  return names;
}

// One camera entry.
SceneCamera cameraFrom(const YAML::Node& entry, const std::string& prefix, const std::string& file,
                       const std::vector<std::string>& mounts, std::set<std::string>& names) {
  if (!entry.IsMap()) throw InputError(locate(entry, file, prefix), "expected a mapping");
  SceneCamera camera;
  camera.line = locate(entry, file, "").line;

  // The name, unique in the scene.
  if (!entry["name"]) throw InputError(locate(entry, file, prefix + "name"), "missing name");
  if (!entry["name"].IsScalar()) throw InputError(locate(entry["name"], file, prefix + "name"), "expected a string");
  camera.name = entry["name"].as<std::string>();
  if (camera.name.empty()) throw InputError(locate(entry["name"], file, prefix + "name"), "must not be empty");
  if (!names.insert(camera.name).second)
    throw InputError(locate(entry["name"], file, prefix + "name"), "duplicate name '" + camera.name + "'");

  // Every other key is a CameraConfig parameter, checked by its spec.
  core::ParamSet set(core::paramSpecsOf<CameraConfig>());
  std::vector<std::string> known = set.keys();
  known.insert(known.begin(), "name");
  for (const auto& item : entry) {
    const std::string key = item.first.as<std::string>();
    if (key == "name") continue;
    const core::ParamSpec* spec = set.spec(key);
    if (!spec) throw InputError(locate(item.first, file, prefix + key), "unknown key" + core::didYouMean(key, known));
    const InputLocation where = locate(item.second.IsNull() ? item.first : item.second, file, prefix + key);
    set.set(key, core::ParamSet::valueFromYaml(*spec, item.second, where), where);
  }
  camera.config = core::configFrom<CameraConfig>(set);

  // Relations between values, then the mount.
  auto at = [&](const std::string& key) { return locate(entry[key] ? entry[key] : entry, file, prefix + key); };
  validateCameraConfig(camera.config, at);
  const std::string& mount = camera.config.mount;
  if (!mount.empty() && std::find(mounts.begin(), mounts.end(), mount) == mounts.end())
    throw InputError(at("mount"), "no body or robot link named '" + mount + "'" + core::didYouMean(mount, mounts));
  return camera;
}

// A parameter value in YAML: lists in flow style, floats as their shortest exact text.
void emitValue(YAML::Emitter& out, const core::ParamValue& value) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>)
          out << core::formatParamValue(x);
        else if constexpr (std::is_same_v<T, std::array<double, 3>> || std::is_same_v<T, std::vector<double>>) {
          out << YAML::Flow << YAML::BeginSeq;
          for (double e : x) out << core::formatParamValue(e);
          out << YAML::EndSeq;
        } else if constexpr (std::is_same_v<T, std::vector<long long>>) {
          out << YAML::Flow << YAML::BeginSeq;
          for (long long e : x) out << e;
          out << YAML::EndSeq;
        } else
          out << x;
      },
      value);
}

}  // namespace

std::vector<SceneCamera> parseSceneCameras(const YAML::Node& list, const SceneDescription& scene) {
  std::vector<SceneCamera> cameras;
  if (!list || list.IsNull()) return cameras;
  if (!list.IsSequence()) throw InputError(locate(list, scene.file, "cameras"), "expected a list");

  // Camera names must not clash with the scene's other names.
  std::set<std::string> names;
  for (const BodySpec& body : scene.bodies) names.insert(body.name);
  for (const SceneRobot& robot : scene.robots) names.insert(robot.name);
  for (const SceneMarker& marker : scene.markers) names.insert(marker.name);
  const std::vector<std::string> mounts = drawableNames(scene);
  for (std::size_t i = 0; i < list.size(); ++i)
    cameras.push_back(cameraFrom(list[i], "cameras[" + std::to_string(i) + "].", scene.file, mounts, names));
  return cameras;
}

void emitSceneCameras(YAML::Emitter& out, const std::vector<SceneCamera>& cameras) {
  if (cameras.empty()) return;
  out << YAML::Key << "cameras" << YAML::Value << YAML::Block << YAML::BeginSeq;
  for (const SceneCamera& camera : cameras) {
    // The name, then each key that differs from its default.
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << camera.name;
    const core::ParamSet set = core::paramSetOf(camera.config);
    for (const core::ParamSpec& spec : set.specs()) {
      const core::ParamValue& value = set.value(spec.key);
      if (value == spec.defaultValue) continue;
      out << YAML::Key << spec.key << YAML::Value;
      emitValue(out, value);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

std::vector<CameraSensor> makeSceneCameras(const SceneDescription& scene, const World& world) {
  std::vector<CameraSensor> sensors;
  sensors.reserve(scene.cameras.size());
  for (const SceneCamera& camera : scene.cameras) {
    try {
      sensors.emplace_back(world, camera.config, camera.name);
    } catch (const InputError& e) {
      throw InputError({.file = scene.file, .line = camera.line, .key = e.where().key}, e.message());
    }
  }
  return sensors;
}

}  // namespace dojo::sim
