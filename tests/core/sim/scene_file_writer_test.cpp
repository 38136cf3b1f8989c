// Scene file writer: what it writes reads back to an equal description (the shipped scene, one
// with every shape built in code, and a file saved with saveSceneFile).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/atomic_file.h"
#include "core/sim/robot_builder.h"
#include "core/sim/scene_file_writer.h"

namespace dojo::sim {
namespace {

// Field-by-field equality of two descriptions (exact floats), with a message naming the field.
void expectSameScene(const SceneDescription& a, const SceneDescription& b) {
  EXPECT_EQ(a.world.gravity, b.world.gravity);
  EXPECT_EQ(a.world.timeStep, b.world.timeStep);
  EXPECT_EQ(a.world.solverIterations, b.world.solverIterations);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const BodySpec& x = a.bodies[i];
    const BodySpec& y = b.bodies[i];
    SCOPED_TRACE("body " + x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape.kind, y.shape.kind);
    EXPECT_EQ(x.shape.size, y.shape.size);
    ASSERT_EQ(x.shape.vertices.cols(), y.shape.vertices.cols());
    EXPECT_EQ(x.shape.vertices, y.shape.vertices);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.material.friction, y.material.friction);
    EXPECT_EQ(x.material.restitution, y.material.restitution);
    EXPECT_EQ(x.color, y.color);
    EXPECT_EQ(x.pose.position, y.pose.position);
    EXPECT_EQ(x.pose.orientation.coeffs(), y.pose.orientation.coeffs());
    EXPECT_EQ(x.collisionGroup, y.collisionGroup);
    EXPECT_EQ(x.collisionMask, y.collisionMask);
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    SCOPED_TRACE("robot " + a.robots[i].name);
    EXPECT_EQ(a.robots[i].name, b.robots[i].name);
    EXPECT_EQ(a.robots[i].builder, b.robots[i].builder);
    EXPECT_EQ(a.robots[i].pose.position, b.robots[i].pose.position);
    EXPECT_EQ(a.robots[i].pose.orientation.coeffs(), b.robots[i].pose.orientation.coeffs());
    for (const std::string& key : a.robots[i].params.keys())
      EXPECT_TRUE(a.robots[i].params.value(key) == b.robots[i].params.value(key)) << key;
  }
  ASSERT_EQ(a.markers.size(), b.markers.size());
  for (std::size_t i = 0; i < a.markers.size(); ++i) {
    SCOPED_TRACE("marker " + a.markers[i].name);
    EXPECT_EQ(a.markers[i].name, b.markers[i].name);
    EXPECT_EQ(a.markers[i].kind, b.markers[i].kind);
    EXPECT_EQ(a.markers[i].position, b.markers[i].position);
    EXPECT_EQ(a.markers[i].size, b.markers[i].size);
  }
  EXPECT_EQ(YAML::Dump(a.params), YAML::Dump(b.params));
}

TEST(SceneFileWriter, TheShippedBimanualSceneRoundTrips) {
  const SceneDescription scene = loadSceneFile(std::string(DOJO_SOURCE_DIR) + "/resources/scenes/bimanual_reach.yaml");
  const std::string text = sceneToYaml(scene);
  const SceneDescription back = parseSceneText(text, "written.yaml");
  expectSameScene(scene, back);
  // Writing is stable: the second generation is the same text.
  EXPECT_EQ(sceneToYaml(back), text);
  // Readable: shortest numbers, one entry per line.
  EXPECT_NE(text.find("time_step: 0.004166667\n"), std::string::npos) << text;
  EXPECT_NE(text.find("{name: icub, builder: humanoid_upper_body, position: [0, 0, 0.85]}"), std::string::npos) << text;
  EXPECT_NE(text.find("  - {name: right_target_1, kind: point, position: [0.265, -0.085, 0.976]}\n"), std::string::npos)
      << text;
}

// A description made in code with one body of every shape, odd floats and rotations.
SceneDescription everyShape() {
  SceneDescription scene;
  scene.file = "<code>";
  scene.world.gravity = Eigen::Vector3f(0.1f, -0.2f, -9.80665f);
  scene.world.timeStep = 1.0 / 300.0;
  scene.world.solverIterations = 33;
  auto add = [&](const std::string& name, ShapeKind kind, Eigen::Vector3f size, float mass) {
    BodySpec body;
    body.name = name;
    body.shape.kind = kind;
    body.shape.size = size;
    body.mass = mass;
    body.collisionGroup = mass > 0.0f ? collision::kObject : collision::kStatic;
    body.pose.position = Eigen::Vector3f(1.0f / 3.0f, -2.0f / 7.0f, 1e-7f);
    body.pose.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f(1, 2, 3).normalized()));
    scene.bodies.push_back(body);
    return &scene.bodies.back();
  };
  add("floor", ShapeKind::Plane, Eigen::Vector3f(4, 3, 0), 0.0f)->pose = Pose{};
  add("crate", ShapeKind::Box, Eigen::Vector3f(0.1f, 0.2f, 1.0f / 3.0f), 1.5f)->material = {.friction = 0.123f,
                                                                                            .restitution = 0.9f};
  add("ball", ShapeKind::Sphere, Eigen::Vector3f(0.05f, 0, 0), 0.01f)->color = Eigen::Vector4f(0.1f, 0.2f, 0.3f, 0.4f);
  add("pipe", ShapeKind::Cylinder, Eigen::Vector3f(0.02f, 0.7f, 0), 0.3f);
  add("pill", ShapeKind::Capsule, Eigen::Vector3f(0.03f, 0.1f, 0), 0.2f);
  BodySpec* rock = add("rock", ShapeKind::ConvexMesh, Eigen::Vector3f::Zero(), 0.4f);
  rock->shape.vertices.resize(3, 5);
  rock->shape.vertices << 0, 0.1f, 0, 0, 1.0f / 7.0f, 0, 0, 0.1f, 0, 0, 0, 0, 0.1f, 0.05f, 0.03f;
  rock->shape.size = rock->shape.vertices.rowwise().maxCoeff() - rock->shape.vertices.rowwise().minCoeff();
  SceneMarker goal{.name = "goal", .position = Eigen::Vector3f(0.1f, 0.2f, 0.3f)};
  SceneMarker area{.name = "spawn",
                   .kind = SceneMarker::Kind::Area,
                   .position = Eigen::Vector3f(0, 0, 1),
                   .size = Eigen::Vector3f(1, 0.5f, 0)};
  scene.markers = {goal, area};
  // A robot with a changed float, a changed list and a changed vector parameter.
  SceneRobot robot{.name = "icub", .builder = "humanoid_upper_body"};
  robot.params = core::ParamSet(robotBuilderRegistry().find("humanoid_upper_body", {}, "").paramSpecs());
  robot.params.set("forearm_length", 0.1 + 0.2);
  robot.params.set("elbow_limits", std::vector<double>{20.0, 99.5});
  robot.params.set("torso_size", std::array<double, 3>{0.1, 0.2, 0.3});
  robot.pose.position = Eigen::Vector3f(0, 0, 0.8f);
  scene.robots = {robot};
  scene.params = YAML::Load("{max_episode_steps: 12, target_mode: sampled}");
  return scene;
}

TEST(SceneFileWriter, EveryShapeBuiltInCodeRoundTrips) {
  const SceneDescription scene = everyShape();
  const std::string text = sceneToYaml(scene);
  expectSameScene(scene, parseSceneText(text, "written.yaml"));
  EXPECT_NE(text.find("static: true"), std::string::npos) << text;
  EXPECT_NE(text.find("shape: convex_mesh, vertices: [[0, 0, 0], [0.1, 0, 0], "), std::string::npos) << text;
  EXPECT_NE(
      text.find(
          "params: {forearm_length: 0.30000000000000004, torso_size: [0.1, 0.2, 0.3], elbow_limits: [20.0, 99.5]}"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("quaternion: ["), std::string::npos) << text;
}

TEST(SceneFileWriter, NamesThatLookLikeOtherYamlAreQuoted) {
  SceneDescription scene;
  for (const char* name : {"true", "null", "~", "12", "a: b", "[x]", "#tag", "it's", "x, y"}) {
    BodySpec body{.name = name, .mass = 1.0f};
    scene.bodies.push_back(body);
    scene.markers.push_back({.name = std::string("m ") + name});
  }
  // A non-unit quaternion is written normalised (as the parser would read it).
  scene.bodies[0].pose.orientation = Eigen::Quaternionf(2, 0, 0, 2);
  const SceneDescription back = parseSceneText(sceneToYaml(scene), "written.yaml");
  ASSERT_EQ(back.bodies.size(), scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) EXPECT_EQ(back.bodies[i].name, scene.bodies[i].name);
  for (std::size_t i = 0; i < scene.markers.size(); ++i) EXPECT_EQ(back.markers[i].name, scene.markers[i].name);
  EXPECT_TRUE(back.bodies[0].pose.orientation.coeffs().isApprox(Eigen::Quaternionf(2, 0, 0, 2).normalized().coeffs()));
  EXPECT_EQ(sceneToYaml(back), sceneToYaml(scene));
}

TEST(SceneFileWriter, SavedFileLoadsBackAndReportsBadPaths) {
  const auto dir = std::filesystem::temp_directory_path() / ("dojo_scene_writer_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "saved.yaml";
  const SceneDescription scene = loadSceneFile(std::string(DOJO_SOURCE_DIR) + "/resources/scenes/bimanual_reach.yaml");
  saveSceneFile(scene, path);
  expectSameScene(scene, loadSceneFile(path));
  EXPECT_EQ(core::readWholeFile(path), sceneToYaml(scene));
  // Only the file itself is left (no temp files), and a path in a missing folder names the file.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  try {
    saveSceneFile(scene, dir / "missing" / "x.yaml");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dojo::sim
