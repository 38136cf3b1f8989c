// LinkSpec::frameRotation: a link frame turned off its parent's, the axis in the link's frame; and
// a floating base's velocities, reset and exact state round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/binary_io.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

RobotSpec turnedArm() {
  // A fixed base and one capsule link whose frame is turned 90° about z: its local x (the hinge)
  // is the parent's y, its local z (the capsule) stays vertical.
  RobotSpec spec;
  spec.baseShape = {ShapeKind::Box, Eigen::Vector3f::Constant(0.1f)};
  spec.basePose.position = Eigen::Vector3f(0, 0, 1);
  LinkSpec link;
  link.name = "arm";
  link.shape = {ShapeKind::Capsule, Eigen::Vector3f(0.02f, 0.3f, 0)};
  link.mass = 0.5f;
  link.axis = Eigen::Vector3f::UnitX();
  link.frameRotation =
      Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(std::numbers::pi / 2), Eigen::Vector3f::UnitZ()));
  link.jointToCenter = Eigen::Vector3f(0, 0, 0.2f);
  link.collisionMask = 0;
  spec.links.push_back(link);
  return spec;
}

TEST(LinkFrameRotation, LinkFrameAndAxisFollowTheRotation) {
  World world;
  const int r = world.addRobot(turnedArm());
  MultiBodyRobot& robot = world.robot(r);
  // At zero angle the link's orientation is the frame rotation; its hinge is the world's y.
  const Pose pose = robot.linkPose(0);
  EXPECT_TRUE(pose.orientation.isApprox(turnedArm().links[0].frameRotation, 1e-5f));
  EXPECT_TRUE(robot.jointAxis(0).isApprox(Eigen::Vector3f::UnitY(), 1e-5f));
  // Turning the hinge by +90° about world y swings the centre from +z to +x.
  robot.resetJoint(0, std::numbers::pi / 2);
  EXPECT_TRUE(robot.linkPose(0).position.isApprox(Eigen::Vector3f(0.2f, 0, 1), 1e-4f))
      << robot.linkPose(0).position.transpose();
}

TEST(LinkFrameRotation, FloatingBaseVelocitiesResetAndStateRoundTrip) {
  World world;
  RobotSpec spec = turnedArm();
  spec.baseMass = 1.0f;
  const int r = world.addRobot(spec);
  MultiBodyRobot& robot = world.robot(r);
  for (int i = 0; i < 20; ++i) world.step();
  // Falling freely: every part moves down at g·t.
  std::vector<Eigen::Vector3f> linear, angular;
  robot.linkVelocities(linear, angular);
  ASSERT_EQ(linear.size(), 2u);
  const float expected = -9.81f * static_cast<float>(world.time());
  EXPECT_NEAR(linear[0].z(), expected, 0.05f);
  EXPECT_NEAR(linear[1].z(), expected, 0.05f);
  // The base state round-trips exactly and a reset puts the base at rest.
  core::BinaryWriter out;
  world.saveState(out);
  const Pose before = robot.linkPose(-1);
  world.step();
  core::BinaryReader in(out.bytes(), "state");
  world.loadState(in);
  EXPECT_EQ(robot.linkPose(-1).position, before.position);
  robot.resetBase(spec.basePose);
  robot.linkVelocities(linear, angular);
  EXPECT_EQ(linear[0].norm(), 0.0f);
  EXPECT_EQ(robot.linkPose(-1).position, spec.basePose.position);
}

}  // namespace
}  // namespace dojo::sim
