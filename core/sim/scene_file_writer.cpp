// Scene files: writing.
//
// 1. Numbers are written as the shortest decimal that reads back to the same float (or double),
//    so parse(write(scene)) equals the scene bit for bit.
// 2. Top level in block style; each body, robot and marker as one flow mapping per line.
// 3. Optional keys are written only when they differ from what the parser assumes when they are
//    missing (friction, restitution, colour, rotation, robot parameters at their defaults).
// 4. Rotations are written as {quaternion: [w, x, y, z]}; the parser keeps unit quaternions as
//    they are, so they read back exactly (others are normalised first, as the parser would).
// 5. Collision groups and masks are not part of the format: the parser derives them from the mass.
#include "core/sim/scene_file_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/base/atomic_file.h"
#include "core/sim/robot_builder.h"

namespace dojo::sim {
namespace {

// Shortest text whose parse (as double, then cast to float like the parser does) gives x.
std::string floatText(float x) {
  char buffer[48];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  std::string text(buffer, end);
  if (static_cast<float>(std::strtod(text.c_str(), nullptr)) == x) return text;
  // The shortest float text can sit on a rounding tie via double; nine digits never do.
  std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(x));
  return buffer;
}

// Shortest text that reads back as the same double; it keeps a '.' or exponent, so YAML sees a float.
std::string doubleText(double x) {
  char buffer[48];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  std::string text(buffer, end);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

template <typename Vector>
void emitFloats(YAML::Emitter& out, const Vector& v, int count) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < count; ++i) out << floatText(v[i]);
  out << YAML::EndSeq;
}

void emitPose(YAML::Emitter& out, const Pose& pose) {
  out << YAML::Key << "position" << YAML::Value;
  emitFloats(out, pose.position, 3);
  // Normalised like the parser does, so that what is written is what reads back.
  Eigen::Quaternionf q = pose.orientation;
  if (std::abs(q.squaredNorm() - 1.0f) > 1e-6f && q.norm() > 0.0f) q.normalize();
  if (q.coeffs() != Eigen::Quaternionf::Identity().coeffs()) {
    out << YAML::Key << "rotation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "quaternion"
        << YAML::Value;
    emitFloats(out, Eigen::Vector4f(q.w(), q.x(), q.y(), q.z()), 4);
    out << YAML::EndMap;
  }
}

void emitShape(YAML::Emitter& out, const ShapeSpec& shape);

// A compound's pieces, each one flow mapping {shape, size | vertices, position, rotation}.
void emitPieces(YAML::Emitter& out, const ShapeSpec& shape) {
  out << YAML::Key << "pieces" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const CompoundPiece& piece : shape.pieces) {
    out << YAML::Flow << YAML::BeginMap;
    emitShape(out, piece.shape);
    emitPose(out, piece.pose);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

// The size list in the form the parser expects for the shape, the vertex list of a hull or the
// pieces of a compound.
void emitShape(YAML::Emitter& out, const ShapeSpec& shape) {
  out << YAML::Key << "shape" << YAML::Value << shapeName(shape.kind);
  switch (shape.kind) {
    case ShapeKind::Box:
      out << YAML::Key << "size" << YAML::Value;
      emitFloats(out, shape.size, 3);
      break;
    case ShapeKind::Sphere:
      out << YAML::Key << "size" << YAML::Value << floatText(shape.size.x());
      break;
    case ShapeKind::Cylinder:
    case ShapeKind::Capsule:
    case ShapeKind::Plane:
      out << YAML::Key << "size" << YAML::Value;
      emitFloats(out, shape.size, 2);
      break;
    case ShapeKind::ConvexMesh:
      out << YAML::Key << "vertices" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index i = 0; i < shape.vertices.cols(); ++i) emitFloats(out, shape.vertices.col(i), 3);
      out << YAML::EndSeq;
      break;
    case ShapeKind::Compound:
      emitPieces(out, shape);
      break;
  }
}

void emitBody(YAML::Emitter& out, const BodySpec& body) {
  const BodySpec defaults;
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << body.name;
  emitShape(out, body.shape);
  if (body.mass > 0.0f)
    out << YAML::Key << "mass" << YAML::Value << floatText(body.mass);
  else
    out << YAML::Key << "static" << YAML::Value << true;
  if (body.material.friction != defaults.material.friction)
    out << YAML::Key << "friction" << YAML::Value << floatText(body.material.friction);
  if (body.material.restitution != defaults.material.restitution)
    out << YAML::Key << "restitution" << YAML::Value << floatText(body.material.restitution);
  if (body.color != defaults.color) {
    out << YAML::Key << "color" << YAML::Value;
    emitFloats(out, body.color, 4);
  }
  emitPose(out, body.pose);
  out << YAML::EndMap;
}

void emitParamValue(YAML::Emitter& out, const core::ParamValue& value) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>)
          out << doubleText(x);
        else if constexpr (std::is_same_v<T, std::array<double, 3>> || std::is_same_v<T, std::vector<double>>) {
          out << YAML::Flow << YAML::BeginSeq;
          for (double e : x) out << doubleText(e);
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

// A robot's parameters that differ from its builder's defaults.
void emitRobot(YAML::Emitter& out, const SceneRobot& robot) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << robot.name << YAML::Key << "builder"
      << YAML::Value << robot.builder;
  std::vector<const core::ParamSpec*> changed;
  for (const core::ParamSpec& spec : robot.params.specs())
    if (robot.params.value(spec.key) != spec.defaultValue) changed.push_back(&spec);
  if (!changed.empty()) {
    out << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const core::ParamSpec* spec : changed) {
      out << YAML::Key << spec->key << YAML::Value;
      emitParamValue(out, robot.params.value(spec->key));
    }
    out << YAML::EndMap;
  }
  emitPose(out, robot.pose);
  out << YAML::EndMap;
}

void emitMarker(YAML::Emitter& out, const SceneMarker& marker) {
  const bool area = marker.kind == SceneMarker::Kind::Area;
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << marker.name << YAML::Key << "kind"
      << YAML::Value << (area ? "area" : "point") << YAML::Key << "position" << YAML::Value;
  emitFloats(out, marker.position, 3);
  if (area) {
    out << YAML::Key << "size" << YAML::Value;
    emitFloats(out, marker.size, 3);
  }
  out << YAML::EndMap;
}

}  // namespace

std::string sceneToYaml(const SceneDescription& scene) {
  // Physics settings first, then the lists, then the scene's own parameters.
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "gravity" << YAML::Value;
  emitFloats(out, scene.world.gravity, 3);
  out << YAML::Key << "time_step" << YAML::Value << doubleText(scene.world.timeStep);
  out << YAML::Key << "solver_iterations" << YAML::Value << scene.world.solverIterations;
  auto list = [&](const char* key, const auto& items, auto emit) {
    if (items.empty()) return;
    out << YAML::Key << key << YAML::Value << YAML::Block << YAML::BeginSeq;
    for (const auto& item : items) emit(out, item);
    out << YAML::EndSeq;
  };
  list("bodies", scene.bodies, emitBody);
  list("robots", scene.robots, emitRobot);
  list("markers", scene.markers, emitMarker);
  emitSceneCameras(out, scene.cameras);
  if (scene.params && !scene.params.IsNull()) out << YAML::Key << "params" << YAML::Value << scene.params;
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error("scene '" + scene.file + "': cannot write YAML: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void saveSceneFile(const SceneDescription& scene, const std::filesystem::path& path) {
  core::writeFileAtomically(path, sceneToYaml(scene));
}

}  // namespace dojo::sim
