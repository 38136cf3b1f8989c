// Scene checks: each kind of warning from a tiny scene, clean scenes give none (the shipped
// bimanual scene included), and the order is stable.
#include <gtest/gtest.h>

#include "core/base/atomic_file.h"
#include "core/sim/scene_checks.h"

namespace dojo::sim {
namespace {

std::vector<SceneWarning> check(const std::string& text, const SceneCheckOptions& options = {}) {
  return checkScene(parseSceneText(text, "check.yaml"), options);
}

const char* kFloor = "  - {name: floor, shape: plane, size: [2, 2], static: true}\n";

TEST(SceneChecks, RestingIsFineButOverlapIsFlaggedWithItsDepth) {
  // A box resting on the floor and a table, a ball resting on the table.
  EXPECT_TRUE(check(std::string("bodies:\n") + kFloor +
                    "  - {name: box, shape: box, size: [0.2, 0.2, 0.2], mass: 1, position: [0, 0, 0.1]}\n"
                    "  - {name: table, shape: box, size: [1, 1, 0.1], static: true, position: [1, 0, 0.05]}\n"
                    "  - {name: ball, shape: sphere, size: 0.1, mass: 1, position: [1, 0, 0.2]}\n")
                  .empty());
  // Sunk 12 mm into the floor, and two static boxes overlapping (not flagged).
  const auto warnings = check(std::string("bodies:\n") + kFloor +
                              "  - {name: box, shape: box, size: [0.2, 0.2, 0.2], mass: 1, position: [0, 0, 0.088]}\n"
                              "  - {name: a, shape: box, size: [1, 1, 1], static: true, position: [3, 0, 0.5]}\n"
                              "  - {name: b, shape: box, size: [1, 1, 1], static: true, position: [3.5, 0, 0.5]}\n");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].kind, SceneWarning::Kind::Overlap);
  EXPECT_EQ(warnings[0].names, (std::vector<std::string>{"floor", "box"}));
  EXPECT_EQ(warnings[0].message, "floor and box overlap by 12 mm at the start");
}

TEST(SceneChecks, RobotOverlapNamesTheRobot) {
  // The humanoid's torso (0.12 × 0.18 × 0.30 at the base) inside a dynamic crate.
  const auto warnings = check(
      "bodies:\n  - {name: crate, shape: box, size: [0.2, 0.2, 0.2], mass: 1, position: [0, 0, 1.05]}\n"
      "robots:\n  - {name: icub, builder: humanoid_upper_body, position: [0, 0, 1]}\n");
  ASSERT_FALSE(warnings.empty());
  EXPECT_EQ(warnings[0].kind, SceneWarning::Kind::Overlap);
  EXPECT_EQ(warnings[0].names, (std::vector<std::string>{"crate", "icub"}));
  EXPECT_NE(warnings[0].message.find("crate and icub ("), std::string::npos) << warnings[0].message;
}

TEST(SceneChecks, OutsideTheWorkspaceOrItsMarker) {
  const std::string bodies = std::string("bodies:\n") + kFloor +
                             "  - {name: far, shape: sphere, size: 0.1, mass: 1, position: [6, 0, 3]}\n"
                             "  - {name: near, shape: sphere, size: 0.1, mass: 1, position: [1, 0, 3]}\n";
  auto warnings = check(bodies);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].kind, SceneWarning::Kind::OutsideWorkspace);
  EXPECT_EQ(warnings[0].names, std::vector<std::string>{"far"});
  EXPECT_NE(warnings[0].message.find("(6.00, 0.00, 3.00)"), std::string::npos) << warnings[0].message;
  // A workspace marker replaces the default box: now "near" is outside and "far" inside.
  warnings = check(bodies + "markers:\n  - {name: workspace, kind: area, position: [6, 0, 3], size: [1, 1, 1]}\n");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].names, std::vector<std::string>{"near"});
  // Options move the default box too.
  SceneCheckOptions options;
  options.workspaceMax = Eigen::Vector3f(10, 10, 10);
  EXPECT_TRUE(check(bodies, options).empty());
}

TEST(SceneChecks, MassRatioBetweenTouchingDynamicBodies) {
  // A 50 kg crate on a 0.1 kg box, 1 mm apart; a light ball far away touches nothing.
  const std::string text = std::string("bodies:\n") + kFloor +
                           "  - {name: box, shape: box, size: [0.2, 0.2, 0.2], mass: 0.1, position: [0, 0, 0.1]}\n"
                           "  - {name: crate, shape: box, size: [0.4, 0.4, 0.4], mass: 50, position: [0, 0, 0.401]}\n"
                           "  - {name: ball, shape: sphere, size: 0.1, mass: 0.001, position: [1, 1, 0.1]}\n";
  auto warnings = check(text);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].kind, SceneWarning::Kind::MassRatio);
  EXPECT_EQ(warnings[0].names, (std::vector<std::string>{"box", "crate"}));
  EXPECT_EQ(
      warnings[0].message,
      "crate (50 kg) and box (0.1 kg) touch with a mass ratio of 500 (limit 100); the contact may jitter or sink");
  SceneCheckOptions options;
  options.maxMassRatio = 1000.0f;
  EXPECT_TRUE(check(text, options).empty());
}

TEST(SceneChecks, KindsComeInAStableOrder) {
  const auto warnings = check(std::string("bodies:\n") + kFloor +
                              "  - {name: heavy, shape: box, size: [0.2, 0.2, 0.2], mass: 500, position: [0, 0, 0.1]}\n"
                              "  - {name: light, shape: box, size: [0.2, 0.2, 0.2], mass: 1, position: [0, 0, 0.25]}\n"
                              "  - {name: lost, shape: sphere, size: 0.1, mass: 1, position: [7, 0, 0.5]}\n");
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0].kind, SceneWarning::Kind::Overlap);
  EXPECT_EQ(warnings[1].kind, SceneWarning::Kind::OutsideWorkspace);
  EXPECT_EQ(warnings[2].kind, SceneWarning::Kind::MassRatio);
  EXPECT_EQ(warnings[0].names, (std::vector<std::string>{"heavy", "light"}));
}

TEST(SceneChecks, TheShippedBimanualSceneHasNoWarnings) {
  const auto warnings =
      checkScene(loadSceneFile(std::string(DOJO_SOURCE_DIR) + "/resources/scenes/bimanual_reach.yaml"));
  for (const auto& w : warnings) ADD_FAILURE() << w.message;
}

TEST(SceneChecks, TheReadmeExampleLoadsWithoutWarnings) {
  // The first yaml block of core/sim/README.md, convex mesh included.
  const std::string readme = core::readWholeFile(std::string(DOJO_SOURCE_DIR) + "/core/sim/README.md");
  const std::size_t start = readme.find("```yaml\n") + 8;
  const std::string text = readme.substr(start, readme.find("```", start) - start);
  const SceneDescription scene = parseSceneText(text, "README.md");
  ASSERT_GE(scene.findBody("wedge"), 0);
  EXPECT_EQ(scene.bodies[static_cast<std::size_t>(scene.findBody("wedge"))].shape.vertices.cols(), 6);
  for (const auto& w : checkScene(scene)) ADD_FAILURE() << w.message;
}

}  // namespace
}  // namespace dojo::sim
