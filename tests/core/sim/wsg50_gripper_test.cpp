// The WSG-50 gripper: geometry of the spec (finger boxes, gap, fingertip depth), opening and
// closing to the spec's width, holding its pose against gravity, moving in x, y, z and yaw,
// squeezing an object, and the builder's registration and checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/scene_file.h"
#include "core/sim/wsg50_gripper.h"

namespace dojo::sim {
namespace {

// A world at the spec's 240 Hz and 150 iterations with a gripper whose base link starts at `at`.
struct GripperWorld {
  World world{WorldSettings{.solverIterations = 150}};
  Wsg50GripperConfig config;
  int robot = -1;

  explicit GripperWorld(const Eigen::Vector3f& at = Eigen::Vector3f(0, 0, 0.4f)) {
    Pose pose;
    pose.position = at;
    robot = world.addRobot(buildWsg50Gripper(config, pose, "wsg"));
  }
  MultiBodyRobot& arm() { return world.robot(robot); }
  void run(int steps) {
    for (int i = 0; i < steps; ++i) world.step();
  }
};

TEST(Wsg50Gripper, GeometryFollowsTheSpec) {
  GripperWorld g;
  Wsg50Gripper gripper(g.arm(), g.config);
  const MultiBodyRobot& arm = g.arm();
  // Fingers 0.02 × 0.02 × 0.15 m, inner faces 0.104 m apart, tips 0.262 m below the base link.
  const Pose left = arm.linkPose(kGripperLeftFinger), right = arm.linkPose(kGripperRightFinger);
  EXPECT_EQ(arm.spec().links[kGripperLeftFinger].shape.size, Eigen::Vector3f(0.02f, 0.02f, 0.15f));
  EXPECT_NEAR((left.position.y() - 0.01f) - (right.position.y() + 0.01f), 0.104f, 1e-5f);
  EXPECT_NEAR(left.position.z() - 0.075f, 0.4f - 0.262f, 1e-5f);
  EXPECT_NEAR(gripper.width(), 0.10, 1e-9);
  // The base link is at the pose; the gripper frame points down.
  const Pose frame = gripper.gripperFramePose();
  EXPECT_NEAR((frame.position - Eigen::Vector3f(0, 0, 0.4f)).norm(), 0.0f, 1e-5f);
  EXPECT_NEAR((frame.orientation * Eigen::Vector3f::UnitZ() - Eigen::Vector3f(0, 0, -1)).norm(), 0.0f, 1e-5f);
  // Six motored joints: four prismatic, one revolute (yaw).
  for (int j : {kGripperX, kGripperY, kGripperZ, kGripperLeftFinger, kGripperRightFinger})
    EXPECT_TRUE(arm.isPrismatic(j)) << j;
  EXPECT_FALSE(arm.isPrismatic(kGripperYaw));
}

TEST(Wsg50Gripper, ItOpensAndClosesToTheSpecsWidth) {
  GripperWorld g;
  Wsg50Gripper gripper(g.arm(), g.config);
  // Closing takes the spec's 0.2 s (48 steps) to reach w ≈ 0 (below the 5 mm grasp threshold).
  gripper.close();
  EXPECT_TRUE(gripper.closeCommanded());
  g.run(48);
  EXPECT_LT(gripper.width(), 0.005);
  EXPECT_NEAR(gripper.width(), 0.0, 0.001);
  gripper.open();
  g.run(48);
  EXPECT_NEAR(gripper.width(), 0.10, 0.001);
  // The fingers stop at their limits: q = −0.01 each opens to 0.12.
  g.arm().setMotorTarget(kGripperLeftFinger, -1.0);
  g.arm().setMotorTarget(kGripperRightFinger, -1.0);
  g.run(48);
  EXPECT_NEAR(gripper.width(), 0.12, 0.001);
}

TEST(Wsg50Gripper, ItHoldsItsPoseAgainstGravity) {
  GripperWorld g;
  Wsg50Gripper gripper(g.arm(), g.config);
  gripper.resetPose({0.05, -0.03, -0.1}, 0.3, true);
  g.run(480);  // 2 s
  EXPECT_NEAR((gripper.position() - Eigen::Vector3d(0.05, -0.03, -0.1)).norm(), 0.0, 1e-4);
  EXPECT_NEAR(gripper.yaw(), 0.3, 1e-4);
  EXPECT_NEAR(gripper.width(), 0.10, 1e-4);
  // With servos too weak for its weight (1.45 kg), it sinks to the end of the z slide.
  Wsg50GripperConfig weak;
  weak.maxForce = 5.0;
  World world;
  Pose pose;
  pose.position = Eigen::Vector3f(0, 0, 0.4f);
  MultiBodyRobot& arm = world.robot(world.addRobot(buildWsg50Gripper(weak, pose, "weak")));
  for (int i = 0; i < 480; ++i) world.step();
  EXPECT_NEAR(arm.jointPosition(kGripperZ), -1.0, 0.01);
}

TEST(Wsg50Gripper, ItMovesInXYZAndYaw) {
  GripperWorld g;
  Wsg50Gripper gripper(g.arm(), g.config);
  // One spec action: at most 3 cm and 0.15 rad, then 24 steps (0.1 s).
  const Eigen::Vector3d steps[] = {{0.03, 0, 0}, {0.03, 0.03, 0}, {0.03, 0.03, -0.03}, {0, 0.03, -0.03}};
  double yaw = 0.0;
  for (const Eigen::Vector3d& target : steps) {
    yaw += 0.15;
    gripper.setTarget(target, yaw);
    g.run(24);
    EXPECT_NEAR((gripper.position() - target).norm(), 0.0, 5e-4);
    EXPECT_NEAR(gripper.yaw(), yaw, 5e-3);
  }
  // The base link's world position follows the joint positions.
  EXPECT_NEAR((g.arm().jointPivot(kGripperYaw) - Eigen::Vector3f(0, 0.03f, 0.37f)).norm(), 0.0f, 1e-3f);
  // Yaw turns the fingers about the vertical.
  const Eigen::Vector3f across = g.arm().linkPose(kGripperLeftFinger).position - g.arm().jointPivot(kGripperYaw);
  EXPECT_NEAR(std::atan2(-across.x(), across.y()), 0.6f, 5e-3f);
}

TEST(Wsg50Gripper, MovesInTheGripperFramePointDown) {
  GripperWorld g;
  Wsg50Gripper gripper(g.arm(), g.config);
  gripper.resetPose({0, 0, 0}, std::numbers::pi / 2, true);
  // Turned 90° about +z: the gripper's x is the robot's y, its y the robot's x, its z points down.
  gripper.moveInGripperFrame({0.02, 0.01, 0.03}, 0.1);
  g.run(48);
  EXPECT_NEAR((gripper.position() - Eigen::Vector3d(0.01, 0.02, -0.03)).norm(), 0.0, 5e-4);
  EXPECT_NEAR(gripper.yaw(), std::numbers::pi / 2 - 0.1, 5e-3);
}

TEST(Wsg50Gripper, ItSqueezesABoxAndLiftsIt) {
  GripperWorld g(Eigen::Vector3f(0, 0, 0.3f));
  g.world.addBody({.name = "floor",
                   .shape = {ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)},
                   .material = {.friction = 1.0f},
                   .collisionGroup = collision::kStatic});
  BodySpec cube{.name = "cube",
                .shape = {ShapeKind::Box, Eigen::Vector3f(0.03f, 0.03f, 0.03f)},
                .material = {.friction = 1.0f},
                .mass = 0.02f};
  cube.pose.position = Eigen::Vector3f(0, 0, 0.015f);
  const int box = g.world.addBody(cube);
  Wsg50Gripper gripper(g.arm(), g.config);
  // Down until the fingertips are 1 cm above the floor (base link at 0.272 m), close, lift 10 cm.
  gripper.setTarget({0, 0, 0.272 - 0.3}, 0.0);
  g.run(96);
  gripper.close();
  g.run(48);
  // Stopped by the 3 cm cube: w = 0.10 − (0.104 − 0.03) ≈ 0.026 m, well above the 5 mm threshold.
  EXPECT_NEAR(gripper.width(), 0.10 - (0.104 - 0.03), 0.004);
  gripper.setTarget({0, 0, 0.272 - 0.3 + 0.1}, 0.0);
  g.run(96);
  EXPECT_GT(g.world.bodyPose(box).position.z(), 0.015f + 0.09f);
  EXPECT_GT(gripper.width(), 0.005);
}

TEST(Wsg50Gripper, ItIsRegisteredForSceneFilesAndChecksItsParameters) {
  const SceneDescription scene = parseSceneText(
      "solver_iterations: 150\nrobots:\n  - {name: wsg, builder: wsg50_gripper, params: {max_force: 80}, position: [0, "
      "0, 0.25]}\n",
      "grip.yaml");
  World world(scene.world);
  buildWorld(scene, world);
  ASSERT_EQ(world.numRobots(), 1);
  EXPECT_EQ(world.robot(0).spec().links[kGripperZ].maxForce, 80.0);
  Wsg50Gripper gripper(world.robot(0), Wsg50GripperConfig{});
  EXPECT_NEAR(gripper.width(), 0.10, 1e-9);
  // Inconsistent values are refused with the parameter's key and the entry's line.
  auto keyOf = [](const std::string& params) {
    try {
      parseSceneText("robots:\n  - {name: wsg, builder: wsg50_gripper, params: {" + params + "}}\n", "bad.yaml");
    } catch (const core::InputError& e) {
      return std::to_string(e.where().line) + " " + e.where().key;
    }
    return std::string("no error");
  };
  EXPECT_EQ(keyOf("finger_limits: [0.05, -0.01]"), "2 robots[0].params.finger_limits");
  EXPECT_EQ(keyOf("finger_closed: 0.08"), "2 robots[0].params.finger_closed");
  EXPECT_EQ(keyOf("fingertip_depth: 0.1"), "2 robots[0].params.fingertip_depth");
  EXPECT_EQ(keyOf("palm_size: [0.05]"), "2 robots[0].params.palm_size");
  // Binding the command API to another robot is refused.
  World other;
  RobotSpec single;
  single.links.push_back({.name = "only"});
  EXPECT_THROW(Wsg50Gripper(other.robot(other.addRobot(single)), Wsg50GripperConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace dojo::sim
