// Prismatic joints: limits hold against a pushing force, the position motor reaches its target
// and never pushes harder than its force limit, and the joint state reads back in metres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/sim/world.h"

namespace dojo::sim {
namespace {

// A fixed base with one link sliding along `axis`, in a world with `gravity`.
RobotSpec slider(const Eigen::Vector3f& axis, float mass, double maxForce, double maxSpeed = 5.0) {
  RobotSpec spec;
  spec.name = "slider";
  spec.baseShape = {ShapeKind::Box, Eigen::Vector3f(0.05f, 0.05f, 0.05f)};
  spec.links.push_back({.name = "carriage",
                        .shape = {ShapeKind::Box, Eigen::Vector3f(0.04f, 0.04f, 0.04f)},
                        .mass = mass,
                        .axis = axis,
                        .parentToJoint = Eigen::Vector3f(0, 0, -0.1f),
                        .lower = -0.05,
                        .upper = 0.10,
                        .maxForce = maxForce,
                        .maxSpeed = maxSpeed,
                        .prismatic = true});
  return spec;
}

TEST(PrismaticJoint, TheLinkSlidesAlongItsAxisAndReportsMetres) {
  World world(WorldSettings{.gravity = Eigen::Vector3f::Zero()});
  MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitX(), 1.0f, 50.0)));
  EXPECT_TRUE(robot.isPrismatic(0));
  const Eigen::Vector3f start = robot.linkPose(0).position;
  robot.resetJoint(0, 0.07);
  EXPECT_NEAR(robot.jointPosition(0), 0.07, 1e-6);
  EXPECT_NEAR((robot.linkPose(0).position - start - Eigen::Vector3f(0.07f, 0, 0)).norm(), 0.0, 1e-5);
  // A joint past its limit is clamped to it.
  robot.resetJoint(0, 1.0);
  EXPECT_NEAR(robot.jointPosition(0), 0.10, 1e-6);
}

TEST(PrismaticJoint, TheLimitHoldsUnderAPushingForce) {
  World world(WorldSettings{.gravity = Eigen::Vector3f::Zero()});
  // A weak motor (1 N) at the upper limit and a 200 N push beyond it every step.
  MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitX(), 0.5f, 1.0)));
  robot.resetJoint(0, 0.10);
  double furthest = 0.0;
  for (int i = 0; i < 480; ++i) {
    robot.addJointForce(0, 200.0);
    world.step();
    furthest = std::max(furthest, robot.jointPosition(0));
  }
  EXPECT_LT(furthest, 0.10 + 0.002);
  EXPECT_NEAR(robot.jointPosition(0), 0.10, 0.002);
  // The same push at the lower limit, the other way.
  robot.resetJoint(0, -0.05);
  double nearest = 0.0;
  for (int i = 0; i < 480; ++i) {
    robot.addJointForce(0, -200.0);
    world.step();
    nearest = std::min(nearest, robot.jointPosition(0));
  }
  EXPECT_GT(nearest, -0.05 - 0.002);
}

TEST(PrismaticJoint, AnAppliedForceLastsOneStep) {
  World world(WorldSettings{.gravity = Eigen::Vector3f::Zero()});
  MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitX(), 1.0f, 1e-6)));
  // 10 N on 1 kg (+ the motor's negligible force) for one step of 1/240 s: Δv = 10/240 m/s.
  robot.addJointForce(0, 10.0);
  world.step();
  const double after = robot.jointVelocity(0);
  EXPECT_NEAR(after, 10.0 / 240.0, 1e-3);
  world.step();
  EXPECT_NEAR(robot.jointVelocity(0), after, 1e-4);
}

TEST(PrismaticJoint, TheMotorReachesItsTargetAndHoldsAgainstGravity) {
  World world;
  // A vertical slider with a 2 kg link: 19.6 N of weight against a 100 N motor.
  MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitZ(), 2.0f, 100.0, 0.5)));
  robot.setMotorTarget(0, 0.08);
  EXPECT_NEAR(robot.motorTarget(0), 0.08, 1e-12);
  double fastest = 0.0;
  for (int i = 0; i < 240; ++i) {
    world.step();
    fastest = std::max(fastest, std::abs(robot.jointVelocity(0)));
  }
  EXPECT_NEAR(robot.jointPosition(0), 0.08, 0.0005);
  EXPECT_LE(fastest, 0.5 * 1.05);
  // Targets beyond the limits are clamped to them.
  robot.setMotorTarget(0, -1.0);
  EXPECT_NEAR(robot.motorTarget(0), -0.05, 1e-12);
  for (int i = 0; i < 240; ++i) world.step();
  EXPECT_NEAR(robot.jointPosition(0), -0.05, 0.001);
}

TEST(PrismaticJoint, TheMotorNeverPushesHarderThanItsMaxForce) {
  // Without gravity a 1 kg link driven by a saturated 2 N motor accelerates at most 2 m/s².
  {
    World world(WorldSettings{.gravity = Eigen::Vector3f::Zero()});
    MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitX(), 1.0f, 2.0, 10.0)));
    robot.resetJoint(0, -0.05);
    robot.setMotorTarget(0, 0.10);
    for (int i = 0; i < 48; ++i) world.step();      // 0.2 s
    const double expected = 0.5 * 2.0 * 0.2 * 0.2;  // 4 cm
    EXPECT_NEAR(robot.jointPosition(0) + 0.05, expected, 0.004);
    EXPECT_NEAR(robot.jointVelocity(0), 2.0 * 0.2, 0.02);
  }
  // Against gravity: 15 N cannot hold 2 kg (19.6 N) up, so it sinks to the lower limit; 25 N can.
  for (const double force : {15.0, 25.0}) {
    World world;
    MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitZ(), 2.0f, force)));
    robot.resetJoint(0, 0.05);
    for (int i = 0; i < 240; ++i) world.step();
    if (force < 19.62)
      EXPECT_NEAR(robot.jointPosition(0), -0.05, 0.002) << force;
    else
      EXPECT_NEAR(robot.jointPosition(0), 0.05, 0.001) << force;
  }
}

TEST(PrismaticJoint, SaveLoadRestoresTheSlide) {
  World world;
  MultiBodyRobot& robot = world.robot(world.addRobot(slider(Eigen::Vector3f::UnitZ(), 1.0f, 50.0)));
  robot.setMotorTarget(0, 0.09);
  for (int i = 0; i < 10; ++i) world.step();
  core::BinaryWriter out;
  world.saveState(out);
  for (int i = 0; i < 30; ++i) world.step();
  const double q = robot.jointPosition(0), v = robot.jointVelocity(0);
  core::BinaryReader in(out.bytes(), "test");
  world.loadState(in);
  for (int i = 0; i < 30; ++i) world.step();
  EXPECT_EQ(robot.jointPosition(0), q);
  EXPECT_EQ(robot.jointVelocity(0), v);
}

}  // namespace
}  // namespace dojo::sim
