// Scene files: parsing and validation.
//
// 1. The YAML is parsed with yaml-cpp; every node keeps its mark, so each error names the file,
//    the 1-based line and the dotted key ("bodies[1].size").
// 2. Each entry's keys are checked against the known ones (with a "did you mean").
// 3. Numbers must be finite; sizes non-negative and of the length the shape needs; a body gives
//    either a positive mass or `static: true`; rotations are roll-pitch-yaw in degrees (applied
//    about x, then y, then z) or a non-zero quaternion [w, x, y, z], normalised unless it is
//    already unit to float rounding (then kept as written, so saved files read back exactly).
//    A convex_mesh lists 4 to 1000 vertices that are not all coplanar instead of a size; a
//    compound lists 1 to 256 pieces instead (each a shape with its size or vertices and a pose in
//    the body frame), and every piece must have volume.
// 4. Names are unique across bodies, robots and markers.
// 5. Robots name a builder of the registry; their parameters are validated against its ParamSpecs
//    and the robot is built once on the spot, so inconsistent values fail on load, not later.
#include "core/sim/scene_file.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "core/base/text_match.h"
#include "core/params/yaml_load.h"
#include "core/sim/compound_shape.h"
#include "core/sim/convex_hull.h"
#include "core/sim/robot_builder.h"

namespace dojo::sim {
namespace {

constexpr std::size_t kMaxHullPoints = 1000;

using core::InputError;
using core::InputLocation;

// Reads one scene file's nodes, remembering the file for error locations.
class Parser {
 public:
  explicit Parser(std::string file) : m_file(std::move(file)) {}

  InputLocation at(const YAML::Node& node, const std::string& key) const {
    InputLocation where{.file = m_file, .key = key};
    if (node.IsDefined() && node.Mark().line >= 0) {
      where.line = node.Mark().line + 1;
      where.column = node.Mark().column + 1;
    }
    return where;
  }

  // Refuses keys outside `known`.
  void checkKeys(const YAML::Node& map, const std::string& prefix, const std::vector<std::string>& known) const {
    for (const auto& item : map) {
      const std::string key = item.first.as<std::string>();
      bool ok = false;
      for (const auto& k : known) ok |= k == key;
      if (!ok) throw InputError(at(item.first, prefix + key), "unknown key" + core::didYouMean(key, known));
    }
  }

  double number(const YAML::Node& node, const std::string& key) const {
    double value = 0.0;
    try {
      if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "");
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(at(node, key), "expected a number");
    }
    if (!std::isfinite(value)) throw InputError(at(node, key), "must be a finite number");
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) throw InputError(at(node, key), "expected a string");
    return node.as<std::string>();
  }

  bool flag(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      throw InputError(at(node, key), "expected true or false");
    }
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t count) const {
    if (!node.IsSequence() || node.size() != count)
      throw InputError(at(node, key), "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(number(node[i], key));
    return out;
  }

  Eigen::Vector3f vec3(const YAML::Node& node, const std::string& key) const {
    const auto v = numbers(node, key, 3);
    return Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  }

  Eigen::Quaternionf rotation(const YAML::Node& node, const std::string& key) const {
    // A bare list is roll, pitch, yaw in degrees; a mapping names its form.
    auto fromRpy = [&](const YAML::Node& n, const std::string& k) {
      const Eigen::Vector3f rpy = vec3(n, k) * static_cast<float>(std::numbers::pi / 180.0);
      return Eigen::Quaternionf(Eigen::AngleAxisf(rpy.z(), Eigen::Vector3f::UnitZ()) *
                                Eigen::AngleAxisf(rpy.y(), Eigen::Vector3f::UnitY()) *
                                Eigen::AngleAxisf(rpy.x(), Eigen::Vector3f::UnitX()));
    };
    if (node.IsSequence()) return fromRpy(node, key);
    if (!node.IsMap() || node.size() != 1)
      throw InputError(at(node, key), "expected {rpy_deg: [roll, pitch, yaw]} or {quaternion: [w, x, y, z]}");
    checkKeys(node, key + ".", {"rpy_deg", "quaternion"});
    if (node["rpy_deg"]) return fromRpy(node["rpy_deg"], key + ".rpy_deg");
    const auto q = numbers(node["quaternion"], key + ".quaternion", 4);
    Eigen::Quaternionf quat(static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2]),
                            static_cast<float>(q[3]));
    if (quat.norm() < 1e-6f) throw InputError(at(node["quaternion"], key + ".quaternion"), "must not be zero");
    // Unit quaternions (to float rounding) are kept bit for bit, so written files read back exactly.
    if (std::abs(quat.squaredNorm() - 1.0f) > 1e-6f) quat.normalize();
    return quat;
  }

  Pose pose(const YAML::Node& entry, const std::string& prefix) const {
    Pose p;
    if (entry["position"]) p.position = vec3(entry["position"], prefix + "position");
    if (entry["rotation"]) p.orientation = rotation(entry["rotation"], prefix + "rotation");
    return p;
  }

  // A name that no other body, robot or marker uses.
  std::string uniqueName(const YAML::Node& entry, const std::string& prefix) {
    if (!entry["name"]) throw InputError(at(entry, prefix + "name"), "missing name");
    std::string name = text(entry["name"], prefix + "name");
    if (name.empty()) throw InputError(at(entry["name"], prefix + "name"), "must not be empty");
    if (!m_names.insert(name).second)
      throw InputError(at(entry["name"], prefix + "name"), "duplicate name '" + name + "'");
    return name;
  }

  const std::string& file() const { return m_file; }

 private:
  std::string m_file;
  std::set<std::string> m_names;
};

ShapeKind shapeFrom(const Parser& p, const YAML::Node& node, const std::string& key) {
  const std::string name = p.text(node, key);
  const std::vector<std::string> names{"box", "sphere", "cylinder", "capsule", "plane", "convex_mesh", "compound"};
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<ShapeKind>(i);
  throw InputError(p.at(node, key), "unknown shape '" + name + "'" + core::didYouMean(name, names) +
                                        "; known: box, sphere, cylinder, capsule, plane, convex_mesh, compound");
}

// The size list of a shape: box [x, y, z], sphere [r] or r, cylinder/capsule [r, length], plane [x, y].
Eigen::Vector3f sizeFrom(const Parser& p, const YAML::Node& node, const std::string& key, ShapeKind kind) {
  std::vector<double> v;
  if (kind == ShapeKind::Sphere && node.IsScalar())
    v = {p.number(node, key)};
  else {
    const std::size_t count = kind == ShapeKind::Box ? 3 : kind == ShapeKind::Sphere ? 1 : 2;
    v = p.numbers(node, key, count);
  }
  for (double x : v)
    if (x < 0.0) throw InputError(p.at(node, key), "sizes must not be negative");
  if (kind != ShapeKind::Plane)
    if (v[0] <= 0.0) throw InputError(p.at(node, key), "the first size must be positive");
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) size[static_cast<Eigen::Index>(i)] = static_cast<float>(v[i]);
  return size;
}

// The points of a convex mesh: 4 to 1000 finite [x, y, z] that are not all in one plane.
Eigen::Matrix3Xf verticesFrom(const Parser& p, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() < 4 || node.size() > kMaxHullPoints)
    throw InputError(p.at(node, key),
                     "expected a list of 4 to " + std::to_string(kMaxHullPoints) + " points [x, y, z]");
  Eigen::Matrix3Xf vertices(3, static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i)
    vertices.col(static_cast<Eigen::Index>(i)) = p.vec3(node[i], key + "[" + std::to_string(i) + "]");
  if (!pointsSpanVolume(vertices))
    throw InputError(p.at(node, key), "the points are all in one plane; a convex mesh needs volume");
  return vertices;
}

// One compound piece: {shape, size | vertices, position, rotation}, with volume.
CompoundPiece pieceFrom(const Parser& p, const YAML::Node& entry, const std::string& prefix) {
  if (!entry.IsMap()) throw InputError(p.at(entry, prefix), "expected a mapping {shape, size or vertices, position}");
  p.checkKeys(entry, prefix, {"shape", "size", "vertices", "position", "rotation"});
  CompoundPiece piece;
  if (!entry["shape"]) throw InputError(p.at(entry, prefix + "shape"), "missing shape");
  piece.shape.kind = shapeFrom(p, entry["shape"], prefix + "shape");
  if (piece.shape.kind == ShapeKind::Plane || piece.shape.kind == ShapeKind::Compound)
    throw InputError(p.at(entry["shape"], prefix + "shape"), compoundPieceProblem(piece.shape));
  // The piece's geometry, as for a body of that shape, then its volume.
  const std::string geometry = piece.shape.kind == ShapeKind::ConvexMesh ? "vertices" : "size";
  const std::string other = piece.shape.kind == ShapeKind::ConvexMesh ? "size" : "vertices";
  if (entry[other])
    throw InputError(p.at(entry[other], prefix + other),
                     "a " + std::string(shapeName(piece.shape.kind)) + " piece takes " + geometry + ", not " + other);
  if (!entry[geometry]) throw InputError(p.at(entry, prefix + geometry), "missing " + geometry);
  if (piece.shape.kind == ShapeKind::ConvexMesh) {
    piece.shape.vertices = verticesFrom(p, entry["vertices"], prefix + "vertices");
    piece.shape.size = piece.shape.vertices.rowwise().maxCoeff() - piece.shape.vertices.rowwise().minCoeff();
  } else {
    piece.shape.size = sizeFrom(p, entry["size"], prefix + "size", piece.shape.kind);
  }
  if (const std::string problem = compoundPieceProblem(piece.shape); !problem.empty())
    throw InputError(p.at(entry[geometry], prefix + geometry), problem);
  piece.pose = p.pose(entry, prefix);
  return piece;
}

// The pieces of a compound body (1 to kMaxCompoundPieces) and their bounding box as its size.
void compoundFrom(const Parser& p, const YAML::Node& entry, const std::string& prefix, ShapeSpec& shape) {
  for (const char* key : {"size", "vertices"})
    if (entry[key])
      throw InputError(p.at(entry[key], prefix + key), std::string("a compound takes pieces, not ") + key);
  if (!entry["pieces"]) throw InputError(p.at(entry, prefix + "pieces"), "missing pieces");
  const YAML::Node pieces = entry["pieces"];
  if (!pieces.IsSequence() || pieces.size() < 1 || pieces.size() > kMaxCompoundPieces)
    throw InputError(p.at(pieces, prefix + "pieces"),
                     "expected a list of 1 to " + std::to_string(kMaxCompoundPieces) + " pieces");
  for (std::size_t i = 0; i < pieces.size(); ++i)
    shape.pieces.push_back(pieceFrom(p, pieces[i], prefix + "pieces[" + std::to_string(i) + "]."));
  const Eigen::Matrix3Xf points = compoundMesh(shape).vertices;
  shape.size = points.rowwise().maxCoeff() - points.rowwise().minCoeff();
}

BodySpec bodyFrom(Parser& p, const YAML::Node& entry, const std::string& prefix) {
  if (!entry.IsMap()) throw InputError(p.at(entry, prefix), "expected a mapping");
  p.checkKeys(entry, prefix,
              {"name", "shape", "size", "vertices", "pieces", "mass", "static", "friction", "restitution", "color",
               "position", "rotation"});
  BodySpec body;
  body.name = p.uniqueName(entry, prefix);
  if (!entry["shape"]) throw InputError(p.at(entry, prefix + "shape"), "missing shape");
  body.shape.kind = shapeFrom(p, entry["shape"], prefix + "shape");
  // A convex mesh gives its points (its size becomes their bounding box), a compound its pieces;
  // every other shape a size.
  if (entry["pieces"] && body.shape.kind != ShapeKind::Compound)
    throw InputError(p.at(entry["pieces"], prefix + "pieces"), "only a compound has pieces");
  if (body.shape.kind == ShapeKind::Compound) {
    compoundFrom(p, entry, prefix, body.shape);
  } else if (body.shape.kind == ShapeKind::ConvexMesh) {
    if (entry["size"])
      throw InputError(p.at(entry["size"], prefix + "size"), "a convex_mesh takes vertices, not a size");
    if (!entry["vertices"]) throw InputError(p.at(entry, prefix + "vertices"), "missing vertices");
    body.shape.vertices = verticesFrom(p, entry["vertices"], prefix + "vertices");
    body.shape.size = body.shape.vertices.rowwise().maxCoeff() - body.shape.vertices.rowwise().minCoeff();
  } else {
    if (entry["vertices"])
      throw InputError(p.at(entry["vertices"], prefix + "vertices"), "only a convex_mesh has vertices");
    if (!entry["size"]) throw InputError(p.at(entry, prefix + "size"), "missing size");
    body.shape.size = sizeFrom(p, entry["size"], prefix + "size", body.shape.kind);
  }

  // Mass or static, exactly one.
  const bool isStatic = entry["static"] && p.flag(entry["static"], prefix + "static");
  if (entry["mass"]) {
    if (isStatic) throw InputError(p.at(entry["mass"], prefix + "mass"), "a static body has no mass; drop one of them");
    const double mass = p.number(entry["mass"], prefix + "mass");
    if (mass <= 0.0) throw InputError(p.at(entry["mass"], prefix + "mass"), "must be positive (or use static: true)");
    body.mass = static_cast<float>(mass);
  } else if (!isStatic) {
    throw InputError(p.at(entry, prefix + "mass"), "give a mass in kg or static: true");
  }
  if (body.shape.kind == ShapeKind::Plane && body.mass > 0.0f)
    throw InputError(p.at(entry, prefix + "static"), "a plane must be static");
  body.collisionGroup = body.mass > 0.0f ? collision::kObject : collision::kStatic;

  // Surface, colour and pose.
  if (entry["friction"]) {
    const double f = p.number(entry["friction"], prefix + "friction");
    if (f < 0.0 || f > 10.0) throw InputError(p.at(entry["friction"], prefix + "friction"), "must be in [0, 10]");
    body.material.friction = static_cast<float>(f);
  }
  if (entry["restitution"]) {
    const double r = p.number(entry["restitution"], prefix + "restitution");
    if (r < 0.0 || r > 1.0) throw InputError(p.at(entry["restitution"], prefix + "restitution"), "must be in [0, 1]");
    body.material.restitution = static_cast<float>(r);
  }
  if (entry["color"]) {
    const YAML::Node c = entry["color"];
    const std::size_t n = c.IsSequence() && c.size() == 3 ? 3 : 4;
    const auto v = p.numbers(c, prefix + "color", n);
    for (double x : v)
      if (x < 0.0 || x > 1.0) throw InputError(p.at(c, prefix + "color"), "components must be in [0, 1]");
    body.color = Eigen::Vector4f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                                 n == 4 ? static_cast<float>(v[3]) : 1.0f);
  }
  body.pose = p.pose(entry, prefix);
  return body;
}

SceneRobot robotFrom(Parser& p, const YAML::Node& entry, const std::string& prefix) {
  if (!entry.IsMap()) throw InputError(p.at(entry, prefix), "expected a mapping");
  p.checkKeys(entry, prefix, {"name", "builder", "params", "position", "rotation"});
  SceneRobot robot;
  robot.name = p.uniqueName(entry, prefix);
  robot.line = p.at(entry, "").line;
  if (!entry["builder"]) throw InputError(p.at(entry, prefix + "builder"), "missing builder");
  robot.builder = p.text(entry["builder"], prefix + "builder");
  const RobotBuilderEntry& builder =
      robotBuilderRegistry().find(robot.builder, p.at(entry["builder"], prefix + "builder"), "robot builder");
  robot.params = core::ParamSet(builder.paramSpecs());
  robot.params.setFromYaml(entry["params"], p.file(), prefix + "params.");
  robot.pose = p.pose(entry, prefix);
  // Build once so that inconsistent parameters fail here, with the entry's location.
  try {
    buildRobot(builder, robot.params, robot.pose, robot.name, std::filesystem::path(p.file()).parent_path());
  } catch (const InputError& e) {
    // Errors inside a file the builder read (a URDF) already name that file and line.
    if (!e.where().file.empty()) throw;
    const YAML::Node params = entry["params"];
    const YAML::Node node = params && params[e.where().key] ? params[e.where().key] : entry;
    throw InputError(p.at(node, prefix + "params." + e.where().key), e.message());
  }
  return robot;
}

SceneMarker markerFrom(Parser& p, const YAML::Node& entry, const std::string& prefix) {
  if (!entry.IsMap()) throw InputError(p.at(entry, prefix), "expected a mapping");
  p.checkKeys(entry, prefix, {"name", "kind", "position", "size"});
  SceneMarker marker;
  marker.name = p.uniqueName(entry, prefix);
  marker.line = p.at(entry, "").line;
  const std::string kind = entry["kind"] ? p.text(entry["kind"], prefix + "kind") : "point";
  if (kind == "area")
    marker.kind = SceneMarker::Kind::Area;
  else if (kind != "point")
    throw InputError(p.at(entry["kind"], prefix + "kind"), "unknown marker kind '" + kind + "'; known: point, area");
  if (!entry["position"]) throw InputError(p.at(entry, prefix + "position"), "missing position");
  marker.position = p.vec3(entry["position"], prefix + "position");
  if (marker.kind == SceneMarker::Kind::Area) {
    if (!entry["size"]) throw InputError(p.at(entry, prefix + "size"), "an area needs a size");
    marker.size = p.vec3(entry["size"], prefix + "size");
    if ((marker.size.array() < 0.0f).any())
      throw InputError(p.at(entry["size"], prefix + "size"), "sizes must not be negative");
  } else if (entry["size"]) {
    throw InputError(p.at(entry["size"], prefix + "size"), "a point has no size (use kind: area)");
  }
  return marker;
}

SceneDescription parseRoot(const YAML::Node& root, const std::string& source) {
  Parser p(source);
  SceneDescription scene;
  scene.file = source;
  if (!root.IsMap()) throw InputError(p.at(root, ""), "a scene file is a mapping (gravity, time_step, bodies, ...)");
  p.checkKeys(root, "",
              {"gravity", "time_step", "solver_iterations", "bodies", "robots", "markers", "params", "cameras"});

  // Physics settings.
  if (root["gravity"]) scene.world.gravity = p.vec3(root["gravity"], "gravity");
  if (root["time_step"]) {
    scene.world.timeStep = p.number(root["time_step"], "time_step");
    if (scene.world.timeStep < 1e-4 || scene.world.timeStep > 0.1)
      throw InputError(p.at(root["time_step"], "time_step"), "must be in [0.0001, 0.1] s");
  }
  if (root["solver_iterations"]) {
    const double iterations = p.number(root["solver_iterations"], "solver_iterations");
    if (iterations < 1 || iterations > 1000 || iterations != std::floor(iterations))
      throw InputError(p.at(root["solver_iterations"], "solver_iterations"), "must be an integer in [1, 1000]");
    scene.world.solverIterations = static_cast<int>(iterations);
  }

  // Lists of bodies, robots and markers.
  auto list = [&](const char* key) {
    const YAML::Node node = root[key];
    if (node && !node.IsNull() && !node.IsSequence()) throw InputError(p.at(node, key), "expected a list");
    return node;
  };
  const YAML::Node bodies = list("bodies");
  for (std::size_t i = 0; bodies && i < bodies.size(); ++i) {
    const std::string prefix = "bodies[" + std::to_string(i) + "].";
    scene.bodies.push_back(bodyFrom(p, bodies[i], prefix));
    scene.bodyLines.push_back(p.at(bodies[i], "").line);
  }
  const YAML::Node robots = list("robots");
  for (std::size_t i = 0; robots && i < robots.size(); ++i)
    scene.robots.push_back(robotFrom(p, robots[i], "robots[" + std::to_string(i) + "]."));
  const YAML::Node markers = list("markers");
  for (std::size_t i = 0; markers && i < markers.size(); ++i)
    scene.markers.push_back(markerFrom(p, markers[i], "markers[" + std::to_string(i) + "]."));
  scene.cameras = parseSceneCameras(root["cameras"], scene);

  if (root["params"] && !root["params"].IsNull() && !root["params"].IsMap())
    throw InputError(p.at(root["params"], "params"), "expected a mapping of key: value");
  if (root["params"]) scene.params = root["params"];
  return scene;
}

}  // namespace

const SceneMarker* SceneDescription::findMarker(const std::string& name) const {
  for (const SceneMarker& marker : markers)
    if (marker.name == name) return &marker;
  return nullptr;
}

const SceneMarker& SceneDescription::requireMarker(const std::string& name, SceneMarker::Kind kind) const {
  const SceneMarker* marker = findMarker(name);
  const char* kindName = kind == SceneMarker::Kind::Area ? "area" : "point";
  if (!marker)
    throw InputError({.file = file, .key = "markers"}, "the scene needs a marker '" + name + "' (" + kindName + ")");
  if (marker->kind != kind)
    throw InputError({.file = file, .line = marker->line, .key = "markers." + name},
                     std::string("must be of kind ") + kindName);
  return *marker;
}

std::vector<const SceneMarker*> SceneDescription::markersWithPrefix(const std::string& prefix) const {
  std::vector<const SceneMarker*> out;
  for (const SceneMarker& marker : markers)
    if (marker.name.rfind(prefix, 0) == 0) out.push_back(&marker);
  return out;
}

int SceneDescription::findBody(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

SceneDescription parseSceneText(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = core::loadYamlText(text, source);
  } catch (const YAML::Exception& e) {
    throw InputError({.file = source,
                      .line = e.mark.line >= 0 ? e.mark.line + 1 : 0,
                      .column = e.mark.column >= 0 ? e.mark.column + 1 : 0},
                     "not valid YAML: " + e.msg);
  }
  return parseRoot(root, source);
}

SceneDescription loadSceneFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({.file = path.string()}, "cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSceneText(text.str(), path.string());
}

void applySceneParams(const SceneDescription& scene, core::ParamSet& params) {
  if (!scene.params || scene.params.IsNull()) return;
  // Validate every key against the scene's specs, then take the ones the run left at default.
  core::ParamSet fromFile(params.specs());
  fromFile.setFromYaml(scene.params, scene.file, "params.");
  for (const auto& item : scene.params) {
    const std::string key = item.first.as<std::string>();
    const core::ParamSpec& spec = *params.spec(key);
    if (params.value(key) == spec.defaultValue) params.set(key, fromFile.value(key));
  }
}

void buildWorld(const SceneDescription& scene, World& world, const std::function<void(RobotSpec&)>& adjust) {
  for (const BodySpec& body : scene.bodies) world.addBody(body);
  for (const SceneRobot& robot : scene.robots) {
    RobotSpec spec = buildRobot(
        robotBuilderRegistry().find(robot.builder, {.file = scene.file, .line = robot.line}, "robot builder"),
        robot.params, robot.pose, robot.name, std::filesystem::path(scene.file).parent_path());
    if (adjust) adjust(spec);
    world.addRobot(spec);
  }
}

}  // namespace dojo::sim
