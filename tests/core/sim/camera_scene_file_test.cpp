// The scene file's cameras section: read, written back exactly, and each bad value refused with
// the file, line and key.
#include <gtest/gtest.h>

#include "core/sim/scene_file.h"
#include "core/sim/scene_file_writer.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

const char* kScene = R"(bodies:
  - {name: floor, shape: plane, size: [4, 4], static: true}
  - {name: gripper, shape: box, size: [0.05, 0.05, 0.05], mass: 1, position: [0, 0, 0.3]}
robots:
  - {name: icub, builder: humanoid_upper_body, position: [1, 0, 0.8]}
cameras:
  - {name: wrist, mount: gripper, position: [0, 0.0573, 0.0451], rotation: [0, 0, -0.1305, 0.9914]}
  - {name: palm_cam, mount: icub/left_palm, fx: 60.5, width: 32, height: 48, cx: 16, cy: 24, focal_jitter: 0}
  - {name: overview, position: [0.6, 0, 0.8], rotation: [0, 1, 0, 0], far: 5, near: 0.1, ambient: 1}
)";

// The error a scene text raises.
core::InputError errorOf(const std::string& text) {
  try {
    parseSceneText(text, "cams.yaml");
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return core::InputError({}, "");
}

// The scene above with the first camera entry replaced.
std::string withCamera(const std::string& entry) {
  std::string text = kScene;
  const auto begin = text.find("  - {name: wrist");
  const auto end = text.find('\n', begin);
  return text.replace(begin, end - begin, "  - " + entry);
}

TEST(CameraSceneFile, ReadsEveryCamera) {
  const SceneDescription scene = parseSceneText(kScene, "cams.yaml");
  ASSERT_EQ(scene.cameras.size(), 3u);
  const SceneCamera& wrist = scene.cameras[0];
  EXPECT_EQ(wrist.name, "wrist");
  EXPECT_EQ(wrist.line, 7);
  EXPECT_EQ(wrist.config.mount, "gripper");
  EXPECT_EQ(wrist.config.position[1], 0.0573);
  EXPECT_EQ(wrist.config.rotation[3], 0.9914);
  EXPECT_EQ(wrist.config.fx, 69.76);  // the default
  EXPECT_EQ(scene.cameras[1].config.width, 32);
  EXPECT_EQ(scene.cameras[1].config.focalJitter, 0.0);
  EXPECT_EQ(scene.cameras[2].config.far, 5.0);
}

TEST(CameraSceneFile, WritesBackExactly) {
  const SceneDescription scene = parseSceneText(kScene, "cams.yaml");
  const std::string text = sceneToYaml(scene);
  const SceneDescription again = parseSceneText(text, "again.yaml");
  ASSERT_EQ(again.cameras.size(), scene.cameras.size());
  for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
    EXPECT_EQ(again.cameras[i].name, scene.cameras[i].name);
    const core::ParamSet a = core::paramSetOf(scene.cameras[i].config);
    const core::ParamSet b = core::paramSetOf(again.cameras[i].config);
    for (const std::string& key : a.keys()) EXPECT_EQ(a.value(key), b.value(key)) << key;
  }
  // Only non-default keys are written, and writing again gives the same text.
  EXPECT_EQ(text.find("fy:"), std::string::npos) << text;
  EXPECT_EQ(sceneToYaml(again), text);
}

TEST(CameraSceneFile, BuildsSensorsOnTheWorld) {
  const SceneDescription scene = parseSceneText(kScene, "cams.yaml");
  World world(scene.world);
  buildWorld(scene, world);
  std::vector<CameraSensor> cameras = makeSceneCameras(scene, world);
  ASSERT_EQ(cameras.size(), 3u);
  EXPECT_EQ(cameras[0].mountIndex(), 1);
  EXPECT_EQ(cameras[0].name(), "wrist");
  CameraImage image;
  cameras[1].render(world, image);
  EXPECT_EQ(image.width, 32);
  EXPECT_EQ(image.height, 48);
}

TEST(CameraSceneFile, BadValuesNameLineAndKey) {
  struct Case {
    std::string entry;
    std::string key;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"{name: wrist, fx: -3}", "cameras[0].fx", "out of range"},
      {"{name: wrist, width: 0}", "cameras[0].width", "out of range"},
      {"{name: wrist, near: 0.5, far: 0.4}", "cameras[0].far", "greater than near"},
      {"{name: wrist, cx: 70}", "cameras[0].cx", "within the image width"},
      {"{name: wrist, rotation: [0, 0, 0, 0]}", "cameras[0].rotation", "must not be zero"},
      {"{name: wrist, rotation: [1, 0, 0]}", "cameras[0].rotation", "quaternion"},
      {"{name: wrist, focal_jitter: 200}", "cameras[0].focal_jitter", "out of range"},
      {"{name: wrist, translation_jitter: -0.1}", "cameras[0].translation_jitter", "out of range"},
      {"{name: wrist, fxx: 3}", "cameras[0].fxx", "did you mean 'fx'"},
      {"{name: wrist, mount: grippr}", "cameras[0].mount", "did you mean 'gripper'"},
      {"{name: wrist, mount: icub/left_plam}", "cameras[0].mount", "no body or robot link"},
      {"{name: floor}", "cameras[0].name", "duplicate name"},
      {"{name: overview}", "cameras[2].name", "duplicate name"},
      {"{fx: 50}", "cameras[0].name", "missing name"},
      {"{name: wrist, fx: abc}", "cameras[0].fx", "expected float"},
      {"{name: wrist, light_direction: [0, 0, 0]}", "cameras[0].light_direction", "must not be zero"},
  };
  for (const Case& c : cases) {
    const core::InputError e = errorOf(withCamera(c.entry));
    EXPECT_EQ(e.where().file, "cams.yaml") << c.entry;
    EXPECT_EQ(e.where().line, c.key == "cameras[2].name" ? 9 : 7) << c.entry << ": " << e.what();
    EXPECT_EQ(e.where().key, c.key) << c.entry << ": " << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.entry << ": " << e.what();
  }
  // The section itself must be a list.
  const core::InputError e = errorOf("cameras: {name: x}\n");
  EXPECT_EQ(e.where().key, "cameras");
  EXPECT_EQ(e.where().line, 1);
}

}  // namespace
}  // namespace dojo::sim
