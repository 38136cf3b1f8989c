// The inspector's view of an item: its properties as ParamSpecs, and setting one by key.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/sim/robot_builder.h"
#include "widgets/editor/scene_edits.h"

namespace dojo::widgets {

using core::ParamSpec;
using core::ParamType;
using core::ParamValue;

namespace {

using Vec3 = std::array<double, 3>;

// The double a float was written as (0.2f shows as 0.2, not 0.200000003).
double clean(float x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer - 1, x).ptr;
  *end = '\0';
  return std::strtod(buffer, nullptr);
}

Vec3 toArray(const Eigen::Vector3f& v) { return {clean(v.x()), clean(v.y()), clean(v.z())}; }
Eigen::Vector3f toVector(const Vec3& v) {
  return Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

// One spec whose default is the item's current value.
ParamSpec spec(std::string key, std::string label, std::string help, ParamType type, ParamValue value,
               std::string group, double min = -1e6, double max = 1e6, std::string unit = {}, double step = 0.0) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.help = std::move(help);
  s.type = type;
  s.defaultValue = std::move(value);
  s.group = std::move(group);
  s.min = min;
  s.max = max;
  s.unit = std::move(unit);
  s.step = step;
  return s;
}

// Name and pose, shared by every kind.
void addPoseSpecs(std::vector<ParamSpec>& specs, const core::Pose& pose, bool withRotation) {
  specs.push_back(spec("position", "Position", "Position of the centre (x forward, y left, z up), m.", ParamType::Vec3,
                       toArray(pose.position), "Pose", -100.0, 100.0, "m", 0.01));
  if (withRotation)
    specs.push_back(spec("rotation", "Rotation", "Roll, pitch and yaw about x, y, z (applied z-y-x), degrees.",
                         ParamType::Vec3, toArray(rpyDegrees(pose.orientation)), "Pose", -180.0, 180.0, "deg", 5.0));
}

std::vector<ParamSpec> bodySpecs(const sim::BodySpec& body) {
  std::vector<ParamSpec> specs;
  specs.push_back(spec("name", "Name", "Unique name of the body.", ParamType::String, body.name, "General"));
  // Convex meshes come from files and cannot be made here; the choice appears only for them.
  ParamSpec shape =
      spec("shape", "Shape", "Collision and drawing shape (convex meshes and compounds are read-only here).",
           ParamType::Enum, std::string(sim::shapeName(body.shape.kind)), "General");
  shape.choices = {"box", "sphere", "cylinder", "capsule", "plane"};
  if (body.shape.kind == sim::ShapeKind::ConvexMesh) shape.choices.push_back("convex_mesh");
  if (body.shape.kind == sim::ShapeKind::Compound) shape.choices.push_back("compound");
  specs.push_back(shape);
  specs.push_back(
      spec("size", "Size",
           "Box: full extents x, y, z; sphere: radius in x; cylinder and capsule: radius in x, length in y, m.",
           ParamType::Vec3, toArray(body.shape.size), "General", 0.0, 100.0, "m", 0.01));
  specs.push_back(spec("static", "Static", "A static body never moves (tables, floors).", ParamType::Bool,
                       body.mass <= 0.0f, "Physics"));
  specs.push_back(spec("mass", "Mass", "Mass of a dynamic body, kg (0 makes it static).", ParamType::Float,
                       clean(body.mass), "Physics", 0.0, 1e4, "kg", 0.05));
  specs.push_back(spec("friction", "Friction", "Coulomb friction coefficient, 0 to 10.", ParamType::Float,
                       clean(body.material.friction), "Physics", 0.0, 10.0, {}, 0.1));
  specs.push_back(spec("restitution", "Restitution", "Bounciness, 0 (none) to 1 (elastic).", ParamType::Float,
                       clean(body.material.restitution), "Physics", 0.0, 1.0, {}, 0.05));
  specs.push_back(spec("color", "Colour", "Red, green, blue, each 0 to 1.", ParamType::Vec3,
                       toArray(body.color.head<3>()), "Look", 0.0, 1.0, {}, 0.05));
  specs.push_back(spec("alpha", "Opacity", "Opacity, 0 (invisible) to 1 (opaque).", ParamType::Float,
                       clean(body.color.w()), "Look", 0.0, 1.0, {}, 0.05));
  addPoseSpecs(specs, body.pose, true);
  return specs;
}

std::vector<ParamSpec> markerSpecs(const sim::SceneMarker& marker) {
  std::vector<ParamSpec> specs;
  specs.push_back(
      spec("name", "Name", "Unique name the scene looks the marker up by.", ParamType::String, marker.name, "General"));
  ParamSpec kind = spec("kind", "Kind", "A point (target, start) or a box-shaped area (spawn area).", ParamType::Enum,
                        std::string(marker.kind == sim::SceneMarker::Kind::Area ? "area" : "point"), "General");
  kind.choices = {"point", "area"};
  specs.push_back(kind);
  core::Pose pose;
  pose.position = marker.position;
  addPoseSpecs(specs, pose, false);
  if (marker.kind == sim::SceneMarker::Kind::Area)
    specs.push_back(spec("size", "Size", "Full extents of the area in x, y, z, m.", ParamType::Vec3,
                         toArray(marker.size), "General", 0.0, 100.0, "m", 0.01));
  return specs;
}

// Body keys: edits a copy so that an inconsistent value leaves the body untouched.
void setBodyProperty(sim::BodySpec& body, const std::string& key, const ParamValue& value) {
  const core::InputLocation at{.key = key};
  sim::BodySpec b = body;
  if (key == "shape") {
    const auto& name = std::get<std::string>(value);
    const sim::ShapeKind kinds[] = {sim::ShapeKind::Box, sim::ShapeKind::Sphere, sim::ShapeKind::Cylinder,
                                    sim::ShapeKind::Capsule, sim::ShapeKind::Plane};
    bool found = false;
    for (auto k : kinds)
      if (name == sim::shapeName(k)) b.shape.kind = k, found = true;
    if (!found)
      throw core::InputError(at, "convex meshes and compounds come from scene files and cannot be chosen here");
    b.shape.vertices.resize(3, 0);
    b.shape.pieces.clear();
    if (b.shape.size.x() <= 0.0f) b.shape.size.x() = 0.05f;
  } else if (key == "size") {
    b.shape.size = toVector(std::get<Vec3>(value));
    if (b.shape.size.x() <= 0.0f) throw core::InputError(at, "the first size must be positive");
  } else if (key == "static") {
    b.mass = std::get<bool>(value) ? 0.0f : (body.mass > 0.0f ? body.mass : 1.0f);
  } else if (key == "mass") {
    b.mass = static_cast<float>(std::get<double>(value));
  } else if (key == "friction") {
    b.material.friction = static_cast<float>(std::get<double>(value));
  } else if (key == "restitution") {
    b.material.restitution = static_cast<float>(std::get<double>(value));
  } else if (key == "color") {
    b.color.head<3>() = toVector(std::get<Vec3>(value));
  } else if (key == "alpha") {
    b.color.w() = static_cast<float>(std::get<double>(value));
  } else if (key == "position") {
    b.pose.position = toVector(std::get<Vec3>(value));
  } else if (key == "rotation") {
    b.pose.orientation = fromRpyDegrees(toVector(std::get<Vec3>(value)));
  } else {
    throw core::InputError(at, "not a body property");
  }
  // A plane is always static; the collision group follows the mass.
  if (b.shape.kind == sim::ShapeKind::Plane && b.mass > 0.0f) throw core::InputError(at, "a plane must be static");
  b.collisionGroup = b.mass > 0.0f ? sim::collision::kObject : sim::collision::kStatic;
  body = b;
}

void setMarkerProperty(sim::SceneMarker& marker, const std::string& key, const ParamValue& value) {
  if (key == "kind") {
    const bool area = std::get<std::string>(value) == "area";
    marker.kind = area ? sim::SceneMarker::Kind::Area : sim::SceneMarker::Kind::Point;
    marker.size = area ? Eigen::Vector3f::Constant(0.2f) : Eigen::Vector3f::Zero();
  } else if (key == "position") {
    marker.position = toVector(std::get<Vec3>(value));
  } else if (key == "size" && marker.kind == sim::SceneMarker::Kind::Area) {
    marker.size = toVector(std::get<Vec3>(value));
  } else {
    throw core::InputError({.key = key}, "not a property of this marker");
  }
}

void setRobotProperty(sim::SceneRobot& robot, const std::string& key, const ParamValue& value,
                      const std::filesystem::path& folder) {
  if (key == "position") {
    robot.pose.position = toVector(std::get<Vec3>(value));
  } else if (key == "rotation") {
    robot.pose.orientation = fromRpyDegrees(toVector(std::get<Vec3>(value)));
  } else if (key.starts_with("params.")) {
    // Builder parameters: validated by the set, then by building once (consistency).
    core::ParamSet params = robot.params;
    params.set(key.substr(7), value, {.key = key});
    const auto& builder = sim::robotBuilderRegistry().find(robot.builder, {.key = "builder"}, "robot builder");
    try {
      sim::buildRobot(builder, params, robot.pose, robot.name, folder);
    } catch (const core::InputError& e) {
      throw core::InputError({.key = "params." + e.where().key}, e.message());
    }
    robot.params = params;
  } else {
    throw core::InputError({.key = key}, "not a robot property");
  }
}

}  // namespace

core::ParamSet sceneItemProperties(const sim::SceneDescription& scene, const SceneItem& item) {
  if (!sceneItemExists(scene, item)) return {};
  const auto i = static_cast<std::size_t>(item.index);
  if (item.kind == SceneItem::Kind::Body) return core::ParamSet(bodySpecs(scene.bodies[i]));
  if (item.kind == SceneItem::Kind::Marker) return core::ParamSet(markerSpecs(scene.markers[i]));
  // Robots: name, builder (fixed) and base pose; the builder's own parameters are a second set.
  const sim::SceneRobot& robot = scene.robots[i];
  std::vector<ParamSpec> specs;
  specs.push_back(spec("name", "Name", "Unique name of the robot.", ParamType::String, robot.name, "General"));
  addPoseSpecs(specs, robot.pose, true);
  return core::ParamSet(specs);
}

core::ParamSet sceneRobotParams(const sim::SceneDescription& scene, const SceneItem& item) {
  if (item.kind != SceneItem::Kind::Robot || !sceneItemExists(scene, item)) return {};
  return scene.robots[static_cast<std::size_t>(item.index)].params;
}

void setSceneItemProperty(sim::SceneDescription& scene, const SceneItem& item, const std::string& key,
                          const ParamValue& value) {
  if (!sceneItemExists(scene, item)) return;
  // Values of the wrong type for the key are refused with the key, never thrown as bad_variant_access.
  try {
    if (key == "name") return renameSceneItem(scene, item, std::get<std::string>(value));
    const auto i = static_cast<std::size_t>(item.index);
    if (item.kind == SceneItem::Kind::Body) setBodyProperty(scene.bodies[i], key, value);
    if (item.kind == SceneItem::Kind::Robot)
      setRobotProperty(scene.robots[i], key, value, std::filesystem::path(scene.file).parent_path());
    if (item.kind == SceneItem::Kind::Marker) setMarkerProperty(scene.markers[i], key, value);
  } catch (const std::bad_variant_access&) {
    throw core::InputError({.key = key}, "value of the wrong type");
  }
}

}  // namespace dojo::widgets
