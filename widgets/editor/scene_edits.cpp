#include "widgets/editor/scene_edits.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "core/sim/robot_builder.h"

namespace dojo::widgets {

using sim::SceneDescription;

int sceneItemCount(const SceneDescription& scene, SceneItem::Kind kind) {
  switch (kind) {
    case SceneItem::Kind::Body:
      return static_cast<int>(scene.bodies.size());
    case SceneItem::Kind::Robot:
      return static_cast<int>(scene.robots.size());
    case SceneItem::Kind::Marker:
      return static_cast<int>(scene.markers.size());
    case SceneItem::Kind::None:
      break;
  }
  return 0;
}

bool sceneItemExists(const SceneDescription& scene, const SceneItem& item) {
  return item.valid() && item.index < sceneItemCount(scene, item.kind);
}

std::string sceneItemName(const SceneDescription& scene, const SceneItem& item) {
  if (!sceneItemExists(scene, item)) return {};
  const auto i = static_cast<std::size_t>(item.index);
  switch (item.kind) {
    case SceneItem::Kind::Body:
      return scene.bodies[i].name;
    case SceneItem::Kind::Robot:
      return scene.robots[i].name;
    case SceneItem::Kind::Marker:
      return scene.markers[i].name;
    case SceneItem::Kind::None:
      break;
  }
  return {};
}

SceneItem findSceneItem(const SceneDescription& scene, const std::string& name) {
  for (auto kind : {SceneItem::Kind::Body, SceneItem::Kind::Robot, SceneItem::Kind::Marker})
    for (int i = 0; i < sceneItemCount(scene, kind); ++i)
      if (sceneItemName(scene, {kind, i}) == name) return {kind, i};
  return {};
}

std::string uniqueSceneName(const SceneDescription& scene, const std::string& base) {
  if (!findSceneItem(scene, base).valid()) return base;
  // Strip a numeric suffix so that copies of box_2 become box_3, not box_2_2.
  std::string stem = base;
  const auto underscore = stem.rfind('_');
  if (underscore != std::string::npos && underscore + 1 < stem.size() &&
      std::all_of(stem.begin() + static_cast<long>(underscore) + 1, stem.end(),
                  [](unsigned char c) { return std::isdigit(c); }))
    stem.resize(underscore);
  for (int n = 2;; ++n) {
    const std::string name = stem + "_" + std::to_string(n);
    if (!findSceneItem(scene, name).valid()) return name;
  }
}

namespace {

// The default body of each palette shape, resting on z = groundZ.
sim::BodySpec paletteBody(PaletteKind kind, const Eigen::Vector3f& position, float groundZ) {
  sim::BodySpec body;
  body.mass = 0.2f;
  body.collisionGroup = sim::collision::kObject;
  float halfHeight = 0.05f;
  switch (kind) {
    case PaletteKind::Sphere:
      body.shape = {.kind = sim::ShapeKind::Sphere, .size = {0.05f, 0.0f, 0.0f}};
      body.color = {0.85f, 0.45f, 0.20f, 1.0f};
      break;
    case PaletteKind::Cylinder:
      body.shape = {.kind = sim::ShapeKind::Cylinder, .size = {0.04f, 0.12f, 0.0f}};
      body.color = {0.30f, 0.70f, 0.40f, 1.0f};
      halfHeight = 0.06f;
      break;
    case PaletteKind::Capsule:
      body.shape = {.kind = sim::ShapeKind::Capsule, .size = {0.03f, 0.10f, 0.0f}};
      body.color = {0.70f, 0.35f, 0.70f, 1.0f};
      halfHeight = 0.08f;
      break;
    default:
      body.shape = {.kind = sim::ShapeKind::Box, .size = {0.1f, 0.1f, 0.1f}};
      body.color = {0.80f, 0.70f, 0.25f, 1.0f};
      break;
  }
  body.pose.position = {position.x(), position.y(), groundZ + halfHeight};
  return body;
}

}  // namespace

SceneItem addPaletteItem(SceneDescription& scene, PaletteKind kind, const Eigen::Vector3f& position,
                         const std::string& builder, float groundZ) {
  // Markers: a point just above the ground, or a 0.2 m spawn area standing on it.
  if (kind == PaletteKind::Marker || kind == PaletteKind::SpawnArea) {
    sim::SceneMarker marker;
    const bool area = kind == PaletteKind::SpawnArea;
    marker.name = uniqueSceneName(scene, area ? "spawn_area" : "marker");
    marker.kind = area ? sim::SceneMarker::Kind::Area : sim::SceneMarker::Kind::Point;
    marker.size = area ? Eigen::Vector3f::Constant(0.2f) : Eigen::Vector3f::Zero();
    marker.position = {position.x(), position.y(), groundZ + (area ? 0.1f : 0.0f)};
    scene.markers.push_back(marker);
    return {SceneItem::Kind::Marker, static_cast<int>(scene.markers.size()) - 1};
  }
  // Robots: the builder's defaults, base at the ground point.
  if (kind == PaletteKind::Robot) {
    const sim::RobotBuilderEntry& entry =
        sim::robotBuilderRegistry().find(builder, {.key = "builder"}, "robot builder");
    sim::SceneRobot robot;
    robot.name = uniqueSceneName(scene, entry.id);
    robot.builder = entry.id;
    robot.params = core::ParamSet(entry.paramSpecs());
    robot.pose.position = {position.x(), position.y(), groundZ};
    scene.robots.push_back(std::move(robot));
    return {SceneItem::Kind::Robot, static_cast<int>(scene.robots.size()) - 1};
  }
  // Bodies: a small dynamic shape named after its kind.
  static const char* const kNames[] = {"box", "sphere", "cylinder", "capsule"};
  sim::BodySpec body = paletteBody(kind, position, groundZ);
  body.name = uniqueSceneName(scene, kNames[static_cast<int>(kind)]);
  scene.bodies.push_back(body);
  scene.bodyLines.resize(scene.bodies.size() - 1);
  scene.bodyLines.push_back(0);
  return {SceneItem::Kind::Body, static_cast<int>(scene.bodies.size()) - 1};
}

float supportHeight(const SceneDescription& scene, float x, float y) {
  float top = 0.0f;
  for (const sim::BodySpec& body : scene.bodies) {
    if (body.mass > 0.0f || body.shape.kind != sim::ShapeKind::Box) continue;
    const Eigen::Vector3f half = 0.5f * body.shape.size;
    const Eigen::Vector3f& c = body.pose.position;
    if (std::abs(x - c.x()) <= half.x() && std::abs(y - c.y()) <= half.y()) top = std::max(top, c.z() + half.z());
  }
  return top;
}

void deleteSceneItem(SceneDescription& scene, const SceneItem& item) {
  if (!sceneItemExists(scene, item)) return;
  const auto i = static_cast<long>(item.index);
  switch (item.kind) {
    case SceneItem::Kind::Body:
      scene.bodies.erase(scene.bodies.begin() + i);
      if (i < static_cast<long>(scene.bodyLines.size())) scene.bodyLines.erase(scene.bodyLines.begin() + i);
      break;
    case SceneItem::Kind::Robot:
      scene.robots.erase(scene.robots.begin() + i);
      break;
    case SceneItem::Kind::Marker:
      scene.markers.erase(scene.markers.begin() + i);
      break;
    case SceneItem::Kind::None:
      break;
  }
}

SceneItem duplicateSceneItem(SceneDescription& scene, const SceneItem& item, const Eigen::Vector3f& offset) {
  if (!sceneItemExists(scene, item)) return {};
  const auto i = static_cast<std::size_t>(item.index);
  const std::string name = uniqueSceneName(scene, sceneItemName(scene, item));
  // Copy, rename, shift, append; the copy has no file line.
  switch (item.kind) {
    case SceneItem::Kind::Body: {
      sim::BodySpec copy = scene.bodies[i];
      scene.bodies.push_back(copy);
      scene.bodyLines.resize(scene.bodies.size() - 1);
      scene.bodyLines.push_back(0);
      break;
    }
    case SceneItem::Kind::Robot: {
      sim::SceneRobot copy = scene.robots[i];
      copy.line = 0;
      scene.robots.push_back(copy);
      break;
    }
    case SceneItem::Kind::Marker: {
      sim::SceneMarker copy = scene.markers[i];
      copy.line = 0;
      scene.markers.push_back(copy);
      break;
    }
    case SceneItem::Kind::None:
      return {};
  }
  const SceneItem added{item.kind, sceneItemCount(scene, item.kind) - 1};
  renameSceneItem(scene, added, name);
  core::Pose pose = sceneItemPose(scene, added);
  pose.position += offset;
  setSceneItemPose(scene, added, pose);
  return added;
}

void renameSceneItem(SceneDescription& scene, const SceneItem& item, const std::string& name) {
  if (!sceneItemExists(scene, item)) return;
  if (name.empty()) throw core::InputError({.key = "name"}, "must not be empty");
  const SceneItem other = findSceneItem(scene, name);
  if (other.valid() && !(other == item))
    throw core::InputError({.key = "name"}, "another item is named '" + name + "'");
  const auto i = static_cast<std::size_t>(item.index);
  // Cameras riding on a renamed body (its name) or robot ("<robot>/<link>") follow it.
  const std::string before = item.kind == SceneItem::Kind::Body    ? scene.bodies[i].name
                             : item.kind == SceneItem::Kind::Robot ? scene.robots[i].name + "/"
                                                                   : std::string();
  for (sim::SceneCamera& camera : scene.cameras) {
    std::string& mount = camera.config.mount;
    if (item.kind == SceneItem::Kind::Body && mount == before) mount = name;
    if (item.kind == SceneItem::Kind::Robot && mount.rfind(before, 0) == 0)
      mount = name + "/" + mount.substr(before.size());
  }
  if (item.kind == SceneItem::Kind::Body) scene.bodies[i].name = name;
  if (item.kind == SceneItem::Kind::Robot) scene.robots[i].name = name;
  if (item.kind == SceneItem::Kind::Marker) scene.markers[i].name = name;
}

core::Pose sceneItemPose(const SceneDescription& scene, const SceneItem& item) {
  if (!sceneItemExists(scene, item)) return {};
  const auto i = static_cast<std::size_t>(item.index);
  if (item.kind == SceneItem::Kind::Body) return scene.bodies[i].pose;
  if (item.kind == SceneItem::Kind::Robot) return scene.robots[i].pose;
  core::Pose pose;
  pose.position = scene.markers[i].position;
  return pose;
}

void setSceneItemPose(SceneDescription& scene, const SceneItem& item, const core::Pose& pose) {
  if (!sceneItemExists(scene, item)) return;
  const auto i = static_cast<std::size_t>(item.index);
  const core::Pose clean{pose.position, pose.orientation.normalized()};
  if (item.kind == SceneItem::Kind::Body) scene.bodies[i].pose = clean;
  if (item.kind == SceneItem::Kind::Robot) scene.robots[i].pose = clean;
  if (item.kind == SceneItem::Kind::Marker) scene.markers[i].position = pose.position;
}

Eigen::Vector3f rpyDegrees(const Eigen::Quaternionf& q) {
  // z-y-x Euler angles: yaw about z, then pitch about y, then roll about x.
  const Eigen::Matrix3f r = q.normalized().toRotationMatrix();
  const float pitch = std::asin(std::clamp(-r(2, 0), -1.0f, 1.0f));
  float roll = std::atan2(r(2, 1), r(2, 2));
  float yaw = std::atan2(r(1, 0), r(0, 0));
  // At gimbal lock put the whole turn into yaw.
  if (std::abs(r(2, 0)) > 0.99999f) {
    roll = 0.0f;
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  constexpr float kDeg = 180.0f / std::numbers::pi_v<float>;
  return Eigen::Vector3f(roll, pitch, yaw) * kDeg;
}

Eigen::Quaternionf fromRpyDegrees(const Eigen::Vector3f& rpy) {
  const Eigen::Vector3f r = rpy * (std::numbers::pi_v<float> / 180.0f);
  return Eigen::Quaternionf(Eigen::AngleAxisf(r.z(), Eigen::Vector3f::UnitZ()) *
                            Eigen::AngleAxisf(r.y(), Eigen::Vector3f::UnitY()) *
                            Eigen::AngleAxisf(r.x(), Eigen::Vector3f::UnitX()));
}

}  // namespace dojo::widgets
