// World and MultiBodyRobot: gravity, motors that hold and move with bounded speed, limits, poses
// and exact save/restore.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/humanoid_upper_body.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

RobotSpec humanoid() {
  Pose pose;
  pose.position = Eigen::Vector3f(0, 0, 1);
  return buildHumanoidUpperBody({}, pose, "h");
}

TEST(World, ADroppedBallFallsAndRestsOnThePlane) {
  World world;
  world.addBody(
      {.name = "floor", .shape = {ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)}, .collisionGroup = collision::kStatic});
  BodySpec ball{.name = "ball", .shape = {ShapeKind::Sphere, Eigen::Vector3f(0.1f, 0, 0)}, .mass = 1.0f};
  ball.pose.position = Eigen::Vector3f(0, 0, 1);
  const int b = world.addBody(ball);
  for (int i = 0; i < 60; ++i) world.step();
  // Free fall for 0.25 s: about g t²/2 = 0.31 m.
  EXPECT_NEAR(world.bodyPose(b).position.z(), 1.0 - 0.5 * 9.81 * 0.25 * 0.25, 0.02);
  for (int i = 0; i < 480; ++i) world.step();
  EXPECT_NEAR(world.bodyPose(b).position.z(), 0.1, 0.01);
  EXPECT_EQ(world.findBody("ball"), b);
  EXPECT_EQ(world.findBody("nothing"), -1);
}

TEST(World, MotorsHoldAgainstGravityWithoutSag) {
  World world;
  const int r = world.addRobot(humanoid());
  MultiBodyRobot& robot = world.robot(r);
  // Arm stretched forward: the largest gravity torque on the shoulder.
  const double pose[4] = {-90 * kDeg, 10 * kDeg, 0.0, 15 * kDeg};
  for (int j = 0; j < 4; ++j) robot.resetJoint(humanoidLink(1, j), pose[j]);
  for (int i = 0; i < 480; ++i) world.step();
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(robot.jointAngle(humanoidLink(1, j)), pose[j], 1.0 * kDeg) << j;
}

TEST(World, MotorSpeedAndLimitsAreRespected) {
  World world;
  MultiBodyRobot& robot = world.robot(world.addRobot(humanoid()));
  const int pitch = humanoidLink(0, 0);
  robot.resetJoint(pitch, 0.0);
  robot.setMotorTarget(pitch, -200 * kDeg);  // clamped to the −95° limit
  EXPECT_NEAR(robot.motorTarget(pitch), -95 * kDeg, 1e-9);
  double fastest = 0.0, lowest = 0.0;
  for (int i = 0; i < 480; ++i) {
    world.step();
    fastest = std::max(fastest, std::abs(robot.jointVelocity(pitch)));
    lowest = std::min(lowest, robot.jointAngle(pitch));
  }
  EXPECT_LE(fastest, 120 * kDeg * 1.05);
  EXPECT_GE(lowest, -95 * kDeg - 0.5 * kDeg);
  EXPECT_NEAR(robot.jointAngle(pitch), -95 * kDeg, 0.5 * kDeg);
  // 95° at 120°/s takes 0.79 s; after 0.25 s it is about a third of the way.
  robot.resetJoint(pitch, 0.0);
  robot.setMotorTarget(pitch, -95 * kDeg);
  for (int i = 0; i < 60; ++i) world.step();
  EXPECT_NEAR(robot.jointAngle(pitch), -30 * kDeg, 3 * kDeg);
}

TEST(World, PosesFollowVisualsAndSaveLoadIsExact) {
  World world;
  world.addBody({.name = "box", .shape = {ShapeKind::Box, Eigen::Vector3f(0.1f, 0.1f, 0.1f)}, .mass = 1.0f});
  MultiBodyRobot& robot = world.robot(world.addRobot(humanoid()));
  std::vector<Pose> poses;
  world.poses(poses);
  EXPECT_EQ(poses.size(), world.visuals().size());
  robot.setMotorTarget(humanoidLink(1, 0), -60 * kDeg);
  robot.setMotorTarget(humanoidLink(1, 3), 80 * kDeg);
  for (int i = 0; i < 30; ++i) world.step();
  core::BinaryWriter out;
  world.saveState(out);
  std::vector<Pose> expected;
  for (int i = 0; i < 60; ++i) world.step();
  world.poses(expected);

  core::BinaryReader in(out.bytes(), "test");
  world.loadState(in);
  EXPECT_TRUE(in.atEnd());
  for (int i = 0; i < 60; ++i) world.step();
  world.poses(poses);
  ASSERT_EQ(poses.size(), expected.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].position, expected[i].position) << i;
    EXPECT_EQ(poses[i].orientation.coeffs(), expected[i].orientation.coeffs()) << i;
  }
  core::BinaryReader shortIn(out.bytes().substr(0, 20), "short");
  EXPECT_THROW(world.loadState(shortIn), core::InputError);
}

TEST(World, ArmsMirrorEachOther) {
  World world;
  MultiBodyRobot& robot = world.robot(world.addRobot(humanoid()));
  const double pose[4] = {-50 * kDeg, 20 * kDeg, 30 * kDeg, 60 * kDeg};
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 4; ++j) robot.resetJoint(humanoidLink(side, j), pose[j]);
  const Eigen::Vector3f left = robot.linkPose(humanoidLink(0, 4)).position;
  const Eigen::Vector3f right = robot.linkPose(humanoidLink(1, 4)).position;
  EXPECT_NEAR(left.x(), right.x(), 1e-5f);
  EXPECT_NEAR(left.y(), -right.y(), 1e-5f);
  EXPECT_NEAR(left.z(), right.z(), 1e-5f);
  // Pitch forward raises the hand in front of the body; more yaw turns it inwards.
  EXPECT_GT(right.x(), 0.15f);
  robot.resetJoint(humanoidLink(1, 2), 60 * kDeg);
  EXPECT_GT(robot.linkPose(humanoidLink(1, 4)).position.y(), right.y() + 0.02f);
}

}  // namespace
}  // namespace dojo::sim
