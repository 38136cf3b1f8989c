// Scene files: a good file loads into the expected world; each kind of bad value is refused with
// the file, line and key.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/humanoid_upper_body.h"
#include "core/sim/scene_file.h"

namespace dojo::sim {
namespace {

const char* kGood = R"(gravity: [0, 0, -9.8]
time_step: 0.005
bodies:
  - {name: floor, shape: plane, size: [4, 4], static: true}
  - name: crate
    shape: box
    size: [0.1, 0.2, 0.3]
    mass: 2
    friction: 0.9
    restitution: 0.1
    color: [1, 0, 0]
    position: [1, 2, 3]
    rotation: {rpy_deg: [0, 0, 90]}
  - {name: ball, shape: sphere, size: 0.05, mass: 0.1, rotation: {quaternion: [2, 0, 0, 0]}}
robots:
  - {name: icub, builder: humanoid_upper_body, params: {forearm_length: 0.2}, position: [0, 0, 0.8]}
markers:
  - {name: goal, position: [0.1, 0.2, 0.3]}
  - {name: spawn, kind: area, position: [0, 0, 1], size: [1, 1, 0]}
params: {max_episode_steps: 12}
)";

// The error a bad scene text raises.
core::InputError errorOf(const std::string& text) {
  try {
    parseSceneText(text, "bad.yaml");
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return core::InputError({}, "none");
}

TEST(SceneFile, GoodFileLoadsEverything) {
  const SceneDescription scene = parseSceneText(kGood, "good.yaml");
  EXPECT_FLOAT_EQ(scene.world.gravity.z(), -9.8f);
  EXPECT_DOUBLE_EQ(scene.world.timeStep, 0.005);
  ASSERT_EQ(scene.bodies.size(), 3u);
  const BodySpec& crate = scene.bodies[1];
  EXPECT_EQ(crate.shape.kind, ShapeKind::Box);
  EXPECT_FLOAT_EQ(crate.mass, 2.0f);
  EXPECT_FLOAT_EQ(crate.material.friction, 0.9f);
  EXPECT_FLOAT_EQ(crate.color.w(), 1.0f);
  EXPECT_TRUE(crate.pose.position.isApprox(Eigen::Vector3f(1, 2, 3)));
  // Yaw 90° turns +x into +y.
  EXPECT_TRUE((crate.pose.orientation * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitY(), 1e-5f));
  EXPECT_EQ(scene.bodyLines[1], 5);
  EXPECT_FLOAT_EQ(scene.bodies[2].shape.size.x(), 0.05f);
  EXPECT_NEAR(scene.bodies[2].pose.orientation.norm(), 1.0f, 1e-6f);
  EXPECT_EQ(scene.bodies[0].mass, 0.0f);
  ASSERT_EQ(scene.robots.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.robots[0].params.number("forearm_length"), 0.2);
  ASSERT_EQ(scene.markers.size(), 2u);
  EXPECT_EQ(scene.requireMarker("spawn", SceneMarker::Kind::Area).size.x(), 1.0f);
  EXPECT_EQ(scene.markersWithPrefix("go").size(), 1u);
  EXPECT_EQ(scene.params["max_episode_steps"].as<int>(), 12);

  // It builds into a world with every body and the robot's links.
  World world(scene.world);
  buildWorld(scene, world);
  EXPECT_EQ(world.numBodies(), 3);
  ASSERT_EQ(world.numRobots(), 1);
  EXPECT_EQ(world.robot(0).numJoints(), 2 * kHumanoidLinksPerArm);
  EXPECT_EQ(world.visuals().size(), 3u + 1u + 2u * kHumanoidLinksPerArm);
}

TEST(SceneFile, TheShippedBimanualSceneLoads) {
  const SceneDescription scene = loadSceneFile(std::string(DOJO_SOURCE_DIR) + "/resources/scenes/bimanual_reach.yaml");
  EXPECT_GE(scene.findBody("table"), 0);
  EXPECT_GE(scene.findBody("object"), 0);
  EXPECT_EQ(scene.markersWithPrefix("right_target_").size(), 5u);
  EXPECT_EQ(scene.markersWithPrefix("left_target_").size(), 5u);
}

TEST(SceneFile, NegativeSizeNamesLineAndKey) {
  const auto e = errorOf("bodies:\n  - {name: a, shape: box, size: [1, -1, 1], static: true}\n");
  EXPECT_EQ(e.where().file, "bad.yaml");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().key, "bodies[0].size");
}

TEST(SceneFile, NanIsRefused) {
  const auto e = errorOf("bodies:\n  - {name: a, shape: sphere, size: 0.1, mass: .nan}\n");
  EXPECT_EQ(e.where().key, "bodies[0].mass");
  EXPECT_NE(e.message().find("finite"), std::string::npos);
  EXPECT_EQ(errorOf("gravity: [0, .nan, 0]\n").where().key, "gravity");
}

TEST(SceneFile, UnknownShapeSuggestsTheClosest) {
  const auto e = errorOf("bodies:\n  - name: a\n    shape: boks\n    size: [1, 1, 1]\n    static: true\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().key, "bodies[0].shape");
  EXPECT_NE(e.message().find("box"), std::string::npos);
}

TEST(SceneFile, DuplicateNamesAcrossSections) {
  const auto e = errorOf(
      "bodies:\n  - {name: a, shape: sphere, size: 0.1, mass: 1}\nmarkers:\n  - {name: a, position: [0, 0, 0]}\n");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().key, "markers[0].name");
  EXPECT_NE(e.message().find("duplicate"), std::string::npos);
}

TEST(SceneFile, MissingMarkerTheSceneNeeds) {
  const SceneDescription scene = parseSceneText("markers:\n  - {name: start, position: [0, 0, 0]}\n", "s.yaml");
  try {
    scene.requireMarker("goal", SceneMarker::Kind::Point);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, "s.yaml");
    EXPECT_NE(e.message().find("goal"), std::string::npos);
  }
  EXPECT_THROW(scene.requireMarker("start", SceneMarker::Kind::Area), core::InputError);
}

TEST(SceneFile, OtherBadValues) {
  // Unknown key, mass and static together, no mass, bad robot builder and parameter, zero quaternion,
  // a point with a size, a time step out of range, broken YAML.
  EXPECT_EQ(errorOf("bodies:\n  - {name: a, shape: box, size: [1, 1, 1], static: true, frition: 1}\n").where().key,
            "bodies[0].frition");
  EXPECT_EQ(errorOf("bodies:\n  - {name: a, shape: box, size: [1, 1, 1], static: true, mass: 1}\n").where().key,
            "bodies[0].mass");
  EXPECT_EQ(errorOf("bodies:\n  - {name: a, shape: box, size: [1, 1, 1]}\n").where().key, "bodies[0].mass");
  EXPECT_EQ(errorOf("robots:\n  - {name: r, builder: humanoid}\n").where().key, "robots[0].builder");
  const auto param =
      errorOf("robots:\n  - name: r\n    builder: humanoid_upper_body\n    params:\n      forearm_length: -1\n");
  EXPECT_EQ(param.where().key, "robots[0].params.forearm_length");
  EXPECT_EQ(param.where().line, 5);
  const auto limits =
      errorOf("robots:\n  - name: r\n    builder: humanoid_upper_body\n    params:\n      elbow_limits: [90, 10]\n");
  EXPECT_EQ(limits.where().key, "robots[0].params.elbow_limits");
  EXPECT_EQ(limits.where().line, 5);
  EXPECT_EQ(errorOf("bodies:\n  - {name: a, shape: sphere, size: 1, mass: 1, rotation: {quaternion: [0, 0, 0, 0]}}\n")
                .where()
                .key,
            "bodies[0].rotation.quaternion");
  EXPECT_EQ(errorOf("markers:\n  - {name: m, position: [0, 0, 0], size: [1, 1, 1]}\n").where().key, "markers[0].size");
  EXPECT_EQ(errorOf("time_step: 5\n").where().key, "time_step");
  EXPECT_GT(errorOf("bodies: [\n").where().line, 0);
}

TEST(SceneFile, SceneParamsFillOnlyDefaults) {
  const SceneDescription scene = parseSceneText("params: {steps: 12, gain: 2.5}\n", "p.yaml");
  core::ParamSet params({{.key = "steps", .help = "h", .type = core::ParamType::Int, .defaultValue = 30LL},
                         {.key = "gain", .help = "h", .defaultValue = 1.0}});
  params.set("gain", 4.0);
  applySceneParams(scene, params);
  EXPECT_EQ(std::get<long long>(params.value("steps")), 12);
  EXPECT_DOUBLE_EQ(params.number("gain"), 4.0);
  core::ParamSet other({{.key = "x", .help = "h", .defaultValue = 1.0}});
  EXPECT_THROW(applySceneParams(scene, other), core::InputError);
}

TEST(SceneFile, RefusesAKeyGivenTwice) {
  try {
    parseSceneText("bodies:\n  - {name: crate, shape: box, mass: 1.0, mass: 2.0}\n", "s.yaml");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, "s.yaml");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().key, "bodies[0].mass");
    EXPECT_NE(std::string(e.what()).find("duplicate key 'mass'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dojo::sim
