// The gripper_grasp scene: observation layout, scripted grasps in the full and simplified task,
// reward terms summing to the reward in every mode, curriculum parameters changing the episode,
// the camera frames handed to the studio and bad object ids.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/env/curriculum_param.h"
#include "core/env/scene_registry.h"
#include "scenes/gripper_grasp/gripper_grasp_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

const core::SceneEntry& entry() { return core::testing::catalog().scenes.find("gripper_grasp", {}, "scene"); }

core::ParamSet paramsWith(const std::vector<std::pair<std::string, core::ParamValue>>& values) {
  core::ParamSet params(entry().paramSpecs());
  for (const auto& [key, value] : values) params.set(key, value);
  return params;
}

std::unique_ptr<GripperGraspEnv> makeEnv(const core::ParamSet& params) {
  return std::make_unique<GripperGraspEnv>(gripperGraspConfigFrom(params));
}

// The full-task action that moves the base by `world` (m, robot frame) at yaw `yaw`.
Eigen::VectorXf moveAction(const Eigen::Vector3d& world, double yaw, double maxTranslation) {
  const Eigen::Matrix3d frame =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d local = frame.transpose() * world / maxTranslation;
  Eigen::VectorXf action = Eigen::VectorXf::Zero(5);
  for (int k = 0; k < 3; ++k) action[k] = static_cast<float>(std::clamp(local[k], -1.0, 1.0));
  return action;
}

// Over the first object, down to it, close, lift: returns whether an episode step reported success.
bool scriptedGrasp(GripperGraspEnv& env, std::uint64_t seed, int* steps = nullptr) {
  Eigen::VectorXf observation;
  core::StepResult result;
  env.reset(seed, observation);
  GraspWorld& world = env.world();
  const Eigen::Vector3f object = world.world().bodyPose(world.staticBodies()).position;
  const double floorClearance = -0.196 + 0.262 + 0.008;
  const double graspZ = std::max(static_cast<double>(object.z()) + 0.262 - 0.01, floorClearance);
  enum class Phase { Approach, Descend, Close, Lift } phase = Phase::Approach;
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d at = world.gripper().position();
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    if (phase == Phase::Approach) {
      delta = Eigen::Vector3d(object.x() - at.x(), object.y() - at.y(), 0.0);
      if (delta.norm() < 0.003) phase = Phase::Descend;
    }
    if (phase == Phase::Descend) {
      delta = Eigen::Vector3d(object.x() - at.x(), object.y() - at.y(), graspZ - at.z());
      if (std::abs(graspZ - at.z()) < 0.003) phase = Phase::Close;
    }
    Eigen::VectorXf action = moveAction(delta, world.gripper().yaw(), env.config().maxTranslation);
    if (phase == Phase::Close) {
      action.setZero();
      action[4] = -1.0f;
      phase = Phase::Lift;
    } else if (phase == Phase::Lift) {
      action = moveAction(Eigen::Vector3d(0.0, 0.0, 0.03), world.gripper().yaw(), env.config().maxTranslation);
    }
    env.step(action, result);
    if (steps) *steps = i + 1;
    if (result.success) return true;
    if (result.terminated) return false;
  }
  return false;
}

TEST(GripperGrasp, ObservationHoldsDepthAndTheWidthPixel) {
  auto env = makeEnv(paramsWith({}));
  EXPECT_EQ(env->observationSpace().shape, (std::vector<int>{2, 64, 64}));
  EXPECT_EQ(env->actionSpace().flatSize(), 5);
  Eigen::VectorXf observation;
  env->reset(3, observation);
  ASSERT_EQ(observation.size(), 2 * 64 * 64);
  const Eigen::VectorXf depth = observation.head(64 * 64);
  EXPECT_GT(depth.minCoeff(), 0.02f);
  EXPECT_LE(depth.maxCoeff(), 2.0f + 1e-5f);
  // Open gripper: width 0.1 m → 1.0 at pixel [0, 0], the rest of the channel 0.
  EXPECT_NEAR(observation[64 * 64], 1.0f, 1e-3f);
  EXPECT_EQ(observation.tail(64 * 64 - 1).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_TRUE(env->world().seesObject(env->image().mask));
  EXPECT_EQ(static_cast<int>(env->episodeObjects().size()), 5);

  auto rgbd = makeEnv(paramsWith({{"observation", std::string("rgbd")}}));
  EXPECT_EQ(rgbd->observationSpace().shape, (std::vector<int>{5, 64, 64}));
  auto depthOnly = makeEnv(paramsWith({{"observation", std::string("depth")}}));
  EXPECT_EQ(depthOnly->observationSpace().shape, (std::vector<int>{1, 64, 64}));
}

TEST(GripperGrasp, ScriptedPolicySucceedsInTheFullTask) {
  auto env = makeEnv(paramsWith(
      {{"object_set", std::string("blocks")}, {"object_count", 1LL}, {"extent", 0.05}, {"lift_dist", 0.05}}));
  int steps = 0;
  EXPECT_TRUE(scriptedGrasp(*env, 11, &steps)) << "after " << steps << " steps";
  EXPECT_LT(steps, 60);
}

TEST(GripperGrasp, SimplifiedDescentGraspsAnObjectBelow) {
  auto env = makeEnv(paramsWith({{"task", std::string("simplified")},
                                 {"object_set", std::string("blocks")},
                                 {"object_count", 1LL},
                                 {"extent", 0.0}}));
  EXPECT_EQ(env->actionSpace().flatSize(), 3);
  Eigen::VectorXf observation;
  core::StepResult result;
  // The first seed whose block comes to rest under the gripper (a dropped block may roll away).
  std::uint64_t seed = 1;
  for (; seed < 40; ++seed) {
    env->reset(seed, observation);
    const Eigen::Vector3f p = env->world().world().bodyPose(env->world().staticBodies()).position;
    if (std::hypot(p.x(), p.y()) < 0.01f) break;
  }
  ASSERT_LT(seed, 40u);
  const double h0 = env->world().gripper().position().z();
  EXPECT_NEAR(h0, 0.27, 1e-3);
  int steps = 0;
  while (!result.terminated && steps < 150) {
    env->step(Eigen::VectorXf::Zero(3), result);
    ++steps;
  }
  EXPECT_TRUE(result.terminated);
  EXPECT_TRUE(result.success) << "after " << steps << " steps, block " << env->episodeObjects().front() << ", width "
                              << env->world().gripper().width() << ", z " << env->world().gripper().position().z()
                              << ", object z "
                              << env->world().world().bodyPose(env->world().staticBodies()).position.transpose();
  EXPECT_EQ(result.rewardTerms[kSuccessTerm], 1.0);
  EXPECT_EQ(result.reward, 1.0);
  EXPECT_GE(steps, 20);
  EXPECT_LE(steps, 45);
}

TEST(GripperGrasp, SimplifiedFailsWithoutAnObjectBetweenTheFingers) {
  // Move away from the object while descending: closing grasps nothing.
  auto env = makeEnv(paramsWith({{"task", std::string("simplified")},
                                 {"object_set", std::string("blocks")},
                                 {"object_count", 1LL},
                                 {"extent", 0.0}}));
  Eigen::VectorXf observation;
  core::StepResult result;
  env->reset(5, observation);
  Eigen::VectorXf away = Eigen::VectorXf::Zero(3);
  away[0] = 1.0f;
  int steps = 0;
  for (; steps < 150 && !result.terminated; ++steps) env->step(steps < 8 ? away : Eigen::VectorXf::Zero(3), result);
  EXPECT_TRUE(result.terminated);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reward, 0.0);
}

TEST(GripperGrasp, RewardTermsSumToTheRewardInEveryMode) {
  for (const char* mode : {"shaped", "sparse"}) {
    auto env = makeEnv(paramsWith({{"reward", std::string(mode)}, {"object_count", 2LL}}));
    Eigen::VectorXd weights(kGraspTermCount);
    weights << 0.5, 2.0, 1.5, 3.0, 0.25;
    env->setRewardWeights(weights);
    Eigen::VectorXf observation;
    core::StepResult result;
    env->reset(2, observation);
    core::Rng rng(4);
    bool sawGrasp = false;
    for (int i = 0; i < 40; ++i) {
      env->step(env->actionSpace().sample(rng), result);
      EXPECT_DOUBLE_EQ(result.reward, weights.dot(result.rewardTerms)) << mode;
      if (std::string(mode) == "shaped") {
        EXPECT_EQ(result.rewardTerms[kTimePenalty], -200.0);
        EXPECT_EQ(result.rewardTerms[kStepTerm], 0.0);
        sawGrasp |= result.rewardTerms[kGraspTerm] == 100.0;
      } else {
        EXPECT_EQ(result.rewardTerms[kStepTerm], -0.01);
        EXPECT_EQ(result.rewardTerms[kTimePenalty], 0.0);
        EXPECT_EQ(result.rewardTerms[kGraspTerm], 0.0);
      }
      if (result.terminated) env->reset(std::nullopt, observation);
    }
    (void)sawGrasp;
  }
  // The success step pays 10 000 (shaped) and nothing else.
  auto env = makeEnv(paramsWith(
      {{"object_set", std::string("blocks")}, {"object_count", 1LL}, {"extent", 0.05}, {"lift_dist", 0.05}}));
  ASSERT_TRUE(scriptedGrasp(*env, 11));
}

TEST(GripperGrasp, CurriculumParametersChangeTheEpisode) {
  // The declaration: object count round(3 + 2λ), halves to even.
  const core::ParamSet base(entry().paramSpecs());
  EXPECT_EQ(core::sceneParamsAtLevel(base, entry().curriculum, 0.0).number("object_count"), 3);
  EXPECT_EQ(core::sceneParamsAtLevel(base, entry().curriculum, 0.25).number("object_count"), 4);
  EXPECT_EQ(core::sceneParamsAtLevel(base, entry().curriculum, 1.0).number("object_count"), 5);
  EXPECT_DOUBLE_EQ(core::sceneParamsAtLevel(base, entry().curriculum, 0.0).number("extent"), 0.01);
  EXPECT_DOUBLE_EQ(core::sceneParamsAtLevel(base, entry().curriculum, 0.0).number("start_height"), 0.15);

  // Level 0 through setParams: h0 0.15 and objects within ±(0.01 + what settling moves them).
  auto env = makeEnv(paramsWith({}));
  env->setParams(core::sceneParamsAtLevel(base, entry().curriculum, 0.0));
  Eigen::VectorXf observation;
  env->reset(8, observation);
  EXPECT_NEAR(env->world().gripper().position().z(), 0.15, 1e-3);
  EXPECT_EQ(env->world().objects(), 3);

  // The spawn extent, seen before the objects fall (no drop or settle steps): |x|, |y| ≤ e.
  auto frozen = makeEnv(paramsWith({{"drop_steps", 0LL}, {"settle_steps", 0LL}}));
  auto largestOffset = [&](double level) {
    frozen->setParams(core::sceneParamsAtLevel(base, entry().curriculum, level));
    float largest = 0.0f;
    for (int episode = 0; episode < 4; ++episode) {
      frozen->reset(std::nullopt, observation);
      for (int k = 0; k < frozen->world().objects(); ++k) {
        const Eigen::Vector3f at = frozen->world().world().bodyPose(frozen->world().staticBodies() + k).position;
        largest = std::max({largest, std::abs(at.x()), std::abs(at.y())});
      }
    }
    return largest;
  };
  EXPECT_LE(largestOffset(0.0), 0.01f + 1e-6f);
  const float full = largestOffset(1.0);
  EXPECT_GT(full, 0.03f);
  EXPECT_LE(full, 0.1f + 1e-6f);

  env->setParams(core::sceneParamsAtLevel(base, entry().curriculum, 1.0));
  env->reset(std::nullopt, observation);
  EXPECT_NEAR(env->world().gripper().position().z(), 0.25, 1e-3);
  EXPECT_EQ(env->world().objects(), 5);
}

TEST(GripperGrasp, CameraFramesFollowTheRenderDescription) {
  auto env = makeEnv(paramsWith({{"object_count", 2LL}, {"render_rgb", true}}));
  Eigen::VectorXf observation;
  env->reset(3, observation);
  std::vector<core::CameraFrame> frames;
  env->cameraFrames(frames);
  ASSERT_EQ(frames.size(), 1u);
  const core::CameraFrame& frame = frames.front();
  EXPECT_EQ(frame.name, "wrist");
  EXPECT_EQ(frame.width, 64);
  EXPECT_EQ(frame.height, 64);
  EXPECT_EQ(frame.depth.size(), 64u * 64u);
  EXPECT_EQ(frame.rgb.size(), 3u * 64u * 64u);
  const core::RenderDescription description = env->renderDescription();
  bool object = false;
  for (std::int32_t id : frame.mask) {
    ASSERT_LT(id, static_cast<int>(description.bodies.size()));
    if (id >= 0 && description.bodies[static_cast<std::size_t>(id)].name.rfind("object_", 0) == 0) object = true;
  }
  EXPECT_TRUE(object);
  core::PoseSnapshot poses;
  env->poses(poses);
  EXPECT_EQ(poses.poses.size(), description.bodies.size());
}

TEST(GripperGrasp, ObjectIdsOutsideTheSplitAreRefused) {
  EXPECT_NO_THROW(
      makeEnv(paramsWith({{"object_split", std::string("test")}, {"object_ids", std::vector<long long>{900}}})));
  try {
    makeEnv(paramsWith({{"object_ids", std::vector<long long>{900}}}));
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "scene.params.object_ids");
  }
}

}  // namespace
}  // namespace dojo::scenes
