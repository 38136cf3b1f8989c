// urdf_reach: the spaces follow the URDF arm's moving joints, the reward is −distance (+ action
// term), a push through Env::applyPush moves the arm, and the task is learnable in principle
// (moving the joints towards the target lowers the distance).
#include <gtest/gtest.h>

#include "core/params/param_set.h"
#include "scenes/urdf_reach/urdf_reach_env.h"

namespace dojo::scenes {
namespace {

UrdfReachEnv makeEnv() { return UrdfReachEnv(UrdfReachConfig{}); }

int drawable(const core::Env& env, const std::string& name) {
  const auto bodies = env.renderDescription().bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(UrdfReach, SpacesFollowTheArmsMovingJoints) {
  UrdfReachEnv env = makeEnv();
  EXPECT_EQ(env.actionSpace().flatSize(), 4);        // shoulder, elbow, wrist, slide (the tool is welded)
  EXPECT_EQ(env.observationSpace().flatSize(), 14);  // 4 positions, 4 speeds, tip − target, target
  Eigen::VectorXf obs;
  env.reset(5, obs);
  core::StepResult out;
  env.step(Eigen::VectorXf::Zero(4), out);
  // At rest, the distance term is minus the tip-to-target distance in the observation.
  EXPECT_NEAR(out.rewardTerms[0], -out.observation.segment<3>(8).norm(), 1e-5);
  EXPECT_DOUBLE_EQ(out.rewardTerms[1], 0.0);
}

TEST(UrdfReach, PushThroughTheEnvMovesTheTool) {
  UrdfReachEnv pushed = makeEnv(), still = makeEnv();
  Eigen::VectorXf obs;
  pushed.reset(1, obs);
  still.reset(1, obs);
  const int tool = drawable(pushed, "arm/tool");
  ASSERT_GE(tool, 0);
  core::PoseSnapshot poses;
  core::StepResult out;
  for (int s = 0; s < 20; ++s) {
    pushed.poses(poses);
    ASSERT_TRUE(pushed.applyPush({.body = tool,
                                  .point = poses.poses[static_cast<std::size_t>(tool)].position,
                                  .force = Eigen::Vector3f(0, 150, 0)}));
    pushed.step(Eigen::VectorXf::Zero(4), out);
    still.step(Eigen::VectorXf::Zero(4), out);
  }
  core::PoseSnapshot a, b;
  pushed.poses(a);
  still.poses(b);
  EXPECT_GT(a.poses[static_cast<std::size_t>(tool)].position.y() - b.poses[static_cast<std::size_t>(tool)].position.y(),
            0.05f);
  // The target marker (last drawable) and indices past it cannot be pushed.
  const int target = drawable(pushed, "target");
  EXPECT_FALSE(pushed.applyPush({.body = target, .force = Eigen::Vector3f::UnitX()}));
  EXPECT_FALSE(pushed.applyPush({.body = target + 1, .force = Eigen::Vector3f::UnitX()}));
}

}  // namespace
}  // namespace dojo::scenes
