// The bimanual reach scene: observation layout, joint limits, holding still, the reward formula,
// termination, reachability of the targets, determinism, snapshots and the two independent hands
// of the batch env.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/env/env_factory.h"
#include "core/env/scene_registry.h"
#include "core/sim/humanoid_upper_body.h"
#include "scenes/bimanual_reach/bimanual_grasp.h"
#include "scenes/bimanual_reach/bimanual_reach_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const core::SceneEntry& entry() { return core::testing::catalog().scenes.find("bimanual_reach", {}, "scene"); }

std::unique_ptr<BimanualReachEnv> makeEnv(core::ParamSet params = core::ParamSet(entry().paramSpecs())) {
  sim::SceneDescription scene;
  const BimanualReachConfig config = bimanualConfigFrom(params, scene);
  return std::make_unique<BimanualReachEnv>(scene, config);
}

TEST(BimanualReach, RewardFormula) {
  EXPECT_DOUBLE_EQ(reachReward(0.0, 0.65), 1.0);
  EXPECT_NEAR(reachReward(0.325, 0.65), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(reachReward(0.65, 0.65), -1.0);
  EXPECT_NEAR(reachReward(0.1625, 0.65), 0.25, 1e-12);
  EXPECT_NEAR(reachReward(0.4875, 0.65), -0.25, 1e-12);
  EXPECT_NEAR(reachReward(0.05, 0.65), std::pow(1.0 - 0.1 / 0.65, 2), 1e-12);
}

TEST(BimanualReach, PopulationCodePeaksAtTheNearestNeuron) {
  float code[9];
  populationCode(0.5, 0.0, 1.0, 9, 1.0, code);
  EXPECT_FLOAT_EQ(code[4], 1.0f);
  EXPECT_NEAR(code[3], std::exp(-0.5), 1e-6);
  EXPECT_FLOAT_EQ(code[3], code[5]);
  populationCode(0.0, 0.0, 1.0, 9, 1.0, code);
  EXPECT_FLOAT_EQ(code[0], 1.0f);
  EXPECT_LT(code[8], 1e-6f);
}

TEST(BimanualReach, ObservationHas31EntriesInTheirRanges) {
  auto env = makeEnv();
  ASSERT_EQ(env->observationSpace().flatSize(), 31);
  ASSERT_EQ(env->actionSpace().flatSize(), 4);
  Eigen::VectorXf obs;
  env->reset(3, obs);
  ASSERT_EQ(obs.size(), 31);
  EXPECT_TRUE(env->observationSpace().contains(obs));
  EXPECT_TRUE((obs.head(4).array().abs() <= 1.0f).all());
  EXPECT_TRUE((obs.tail(27).array() >= 0.0f).all() && (obs.tail(27).array() <= 1.0f).all());
  // Each coordinate's code has a clear peak (the target lies inside the coding range).
  for (int k = 0; k < 3; ++k) EXPECT_GT(obs.segment(4 + 9 * k, 9).maxCoeff(), 0.6f) << k;
  // The angles are the rescaled joint angles.
  const ArmAngles q = env->world().angles(Hand::Right);
  const ArmAngles& lo = env->world().lowerLimits();
  const ArmAngles& hi = env->world().upperLimits();
  for (std::size_t j = 0; j < 4; ++j)
    EXPECT_NEAR(obs[static_cast<Eigen::Index>(j)], 2.0 * (q[j] - lo[j]) / (hi[j] - lo[j]) - 1.0, 1e-5);
  // The scene's limits are the iCub's.
  EXPECT_NEAR(lo[0], -95 * kDeg, 1e-9);
  EXPECT_NEAR(hi[1], 160 * kDeg, 1e-9);
  EXPECT_NEAR(lo[2], -37 * kDeg, 1e-9);
  EXPECT_NEAR(hi[3], 106 * kDeg, 1e-9);
}

TEST(BimanualReach, JointLimitsAreRespected) {
  auto env = makeEnv();
  Eigen::VectorXf obs;
  core::StepResult result;
  env->reset(1, obs);
  core::Rng rng(4);
  const ArmAngles& lo = env->world().lowerLimits();
  const ArmAngles& hi = env->world().upperLimits();
  for (int i = 0; i < 200; ++i) {
    // Long pushes to either end of every joint.
    Eigen::VectorXf action(4);
    for (int j = 0; j < 4; ++j) action[j] = ((i / 25 + j) % 2 == 0) ? 1.0f : -1.0f;
    env->step(action, result);
    const ArmAngles q = env->world().angles(Hand::Right);
    for (std::size_t j = 0; j < 4; ++j) {
      ASSERT_GE(q[j], lo[j] - 0.5 * kDeg) << "joint " << j << " step " << i;
      ASSERT_LE(q[j], hi[j] + 0.5 * kDeg) << "joint " << j << " step " << i;
    }
    ASSERT_TRUE(env->observationSpace().contains(result.observation));
  }
}

TEST(BimanualReach, HeldArmDoesNotSag) {
  auto env = makeEnv();
  Eigen::VectorXf obs;
  core::StepResult result;
  env->reset(1, obs);
  // Stretch the arm forward (largest gravity torque) and hold it there for 2 s.
  const ArmAngles held{-85 * kDeg, 10 * kDeg, 0.0, 20 * kDeg};
  env->world().resetArm(Hand::Right, held);
  const Eigen::VectorXf zero = Eigen::VectorXf::Zero(4);
  for (int i = 0; i < 20; ++i) {
    env->step(zero, result);
    const ArmAngles q = env->world().angles(Hand::Right);
    for (std::size_t j = 0; j < 4; ++j) ASSERT_NEAR(q[j], held[j], 1.0 * kDeg) << "joint " << j << " step " << i;
  }
}

TEST(BimanualReach, ActionMovesTheTargetsByAtMostMaxDelta) {
  auto env = makeEnv();
  Eigen::VectorXf obs;
  core::StepResult result;
  env->reset(2, obs);
  const ArmAngles before = env->world().targets(Hand::Right);
  Eigen::VectorXf action(4);
  action << 0.5f, -3.0f, 1.0f, 0.0f;  // the second is clipped to −1
  env->step(action, result);
  const ArmAngles after = env->world().targets(Hand::Right);
  EXPECT_NEAR(after[0] - before[0], 5 * kDeg, 1e-6) << "0.5 · 10°";
  EXPECT_NEAR(after[2] - before[2], 10 * kDeg, 1e-6);
  EXPECT_NEAR(after[3], before[3], 1e-9);
  // Roll starts near 10° and cannot go below its 0° limit.
  EXPECT_GE(after[1], 0.0);
}

TEST(BimanualReach, EveryTargetIsReachableFromTheStartPoseByGreedySteps) {
  // Kinematics only: from the start pose, each step takes the best of the joint changes
  // {−10°, −5°, 0, 5°, 10°}⁴ (clamped to the limits); a target outside the arm's workspace, or one
  // the myopic reward leads into a dead end, would stay far away.
  auto env = makeEnv();
  BimanualWorld& world = env->world();
  const std::vector<double>& start = env->task().config().startPoseDeg;
  for (Hand hand : {Hand::Left, Hand::Right}) {
    core::ParamSet params(entry().paramSpecs());
    sim::SceneDescription scene;
    const BimanualReachConfig config = bimanualConfigFrom(params, scene);
    ArmReachTask task(world, hand, scene, config);
    ASSERT_EQ(task.targetSet().size(), 5u);
    for (const Eigen::Vector3f& target : task.targetSet()) {
      ArmAngles q{};
      for (std::size_t j = 0; j < 4; ++j) q[j] = start[j] * kDeg;
      double best = 1e9;
      for (int t = 0; t < 15; ++t) {
        ArmAngles next = q;
        for (int c = 0; c < 625; ++c) {
          ArmAngles candidate = q;
          for (std::size_t j = 0, code = static_cast<std::size_t>(c); j < 4; ++j, code /= 5)
            candidate[j] = std::clamp(q[j] + (static_cast<double>(code % 5) - 2.0) * 5.0 * kDeg, world.lowerLimits()[j],
                                      world.upperLimits()[j]);
          world.resetArm(hand, candidate);
          const double d = (world.palmPosition(hand) - target).norm();
          if (d < best) {
            best = d;
            next = candidate;
          }
        }
        q = next;
      }
      EXPECT_LT(best, 0.015) << (hand == Hand::Left ? "left" : "right") << " target " << target.transpose();
    }
  }
}

TEST(BimanualReach, TerminatesWithinToleranceAndRewardMatchesDistance) {
  auto env = makeEnv();
  Eigen::VectorXf obs;
  core::StepResult result;
  env->reset(5, obs);
  const Eigen::VectorXf zero = Eigen::VectorXf::Zero(4);
  env->step(zero, result);
  EXPECT_FALSE(result.terminated);
  EXPECT_NEAR(result.rewardTerms[0], reachReward(env->task().distance(), 0.65), 1e-12);
  EXPECT_DOUBLE_EQ(result.reward, result.rewardTerms[0]);
  // A target right at the palm ends the episode with success and nearly full reward.
  env->task().setTarget(env->world().palmPosition(Hand::Right) + Eigen::Vector3f(0.005f, 0, 0));
  env->step(zero, result);
  EXPECT_TRUE(result.terminated);
  EXPECT_TRUE(result.success);
  EXPECT_GT(result.rewardTerms[0], 0.95);
}

TEST(BimanualReach, ResetIsDeterministicAndStartsAtTheStartPose) {
  auto a = makeEnv();
  auto b = makeEnv();
  Eigen::VectorXf oa, ob;
  core::StepResult ra, rb;
  a->reset(9, oa);
  b->reset(9, ob);
  EXPECT_EQ(oa, ob);
  const ArmAngles q = a->world().angles(Hand::Right);
  const double start[4] = {-10, 10, 0, 30};
  for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(q[j], start[j] * kDeg, 1.0 * kDeg + 1e-9);
  core::Rng rng(1);
  for (int i = 0; i < 40; ++i) {
    const Eigen::VectorXf action = a->actionSpace().sample(rng);
    a->step(action, ra);
    b->step(action, rb);
    ASSERT_EQ(ra.observation, rb.observation);
    ASSERT_EQ(ra.reward, rb.reward);
  }
  // After moving, a reset brings the arm back.
  a->reset(9, oa);
  EXPECT_EQ(oa, ob);
}

TEST(BimanualReach, SnapshotRestoreReproducesTheTrajectory) {
  auto env = makeEnv();
  Eigen::VectorXf obs;
  core::StepResult result;
  env->reset(11, obs);
  core::Rng rng(2);
  for (int i = 0; i < 7; ++i) env->step(env->actionSpace().sample(rng), result);
  const std::string snapshot = env->snapshot();
  const core::Rng::State actions = rng.state();
  auto run = [&](BimanualReachEnv& e) {
    std::vector<Eigen::VectorXf> out;
    for (int i = 0; i < 40; ++i) {
      e.step(e.actionSpace().sample(rng), result);
      out.push_back(result.observation);
      if (i % 15 == 14) {
        e.reset(std::nullopt, obs);
        out.push_back(obs);
      }
    }
    return out;
  };
  const auto original = run(*env);
  auto fresh = makeEnv();
  fresh->restore(snapshot);
  rng.setState(actions);
  EXPECT_EQ(run(*fresh), original);
  EXPECT_THROW(fresh->restore(snapshot.substr(0, 30)), core::InputError);
}

TEST(BimanualReach, SampledTargetsLieInTheSampleArea) {
  core::ParamSet params(entry().paramSpecs());
  params.set("target_mode", std::string("sampled"));
  auto env = makeEnv(params);
  Eigen::VectorXf obs;
  env->reset(1, obs);
  std::set<float> xs;
  for (int i = 0; i < 20; ++i) {
    env->reset(std::nullopt, obs);
    const Eigen::Vector3f t = env->task().target();
    EXPECT_NEAR(t.x(), 0.245f, 0.04f + 1e-6f);
    EXPECT_NEAR(t.y(), -0.09f, 0.03f + 1e-6f);
    EXPECT_NEAR(t.z(), 0.90f, 0.13f + 1e-6f);
    xs.insert(t.x());
  }
  EXPECT_GT(xs.size(), 15u);
}

TEST(BimanualReach, BatchEnvRunsTwoIndependentHands) {
  auto env = core::makeAgentBatchEnv(entry(), core::ParamSet(entry().paramSpecs()), {}, 2);
  ASSERT_EQ(env->numBehaviours(), 2);
  EXPECT_EQ(env->behaviour(0).name, "left_hand");
  EXPECT_EQ(env->behaviour(1).name, "right_hand");
  EXPECT_EQ(env->behaviour(1).observationSpace.flatSize(), 31);
  auto& batchEnv = dynamic_cast<BimanualReachBatchEnv&>(*env);
  env->reset(4);
  // The left hand of world 0 gets a target at its palm: only its episode ends.
  env->batch(0).actions.setZero();
  env->batch(1).actions.setZero();
  batchEnv.task(0, 0).setTarget(batchEnv.world(0).palmPosition(Hand::Left));
  const ArmAngles rightBefore = batchEnv.world(0).angles(Hand::Right);
  env->step();
  ASSERT_EQ(env->batch(0).finishedEpisodes.size(), 1u);
  EXPECT_EQ(env->batch(0).finishedEpisodes[0].agent, 0);
  EXPECT_TRUE(env->batch(0).finishedEpisodes[0].success);
  EXPECT_TRUE(env->batch(0).terminated[0]);
  EXPECT_TRUE(env->batch(1).finishedEpisodes.empty());
  const ArmAngles rightAfter = batchEnv.world(0).angles(Hand::Right);
  for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(rightAfter[j], rightBefore[j], 0.5 * kDeg);
  // The right hands truncate after 30 steps (one already taken).
  int truncated = 0;
  for (int i = 1; i < 30; ++i) {
    env->step();
    for (const auto& summary : env->batch(1).finishedEpisodes) {
      EXPECT_EQ(summary.length, 30);
      EXPECT_TRUE(summary.truncated);
      ++truncated;
    }
  }
  EXPECT_EQ(truncated, 2);
  // The drawing has every body and link plus two target spheres.
  const core::RenderDescription description = env->renderDescription();
  EXPECT_EQ(description.bodies.size(), 2u + 1u + 2u * sim::kHumanoidLinksPerArm + 2u);
  core::PoseSnapshot poses;
  env->poses(poses);
  EXPECT_EQ(poses.poses.size(), description.bodies.size());
}

TEST(BimanualGrasp, PalmJacobianMatchesFiniteDifferences) {
  sim::SceneDescription scene;
  bimanualConfigFrom(core::ParamSet(entry().paramSpecs()), scene);
  BimanualWorld world(scene, WorldMode::Reach);
  const ArmAngles q{-50 * kDeg, 20 * kDeg, 30 * kDeg, 60 * kDeg};
  world.resetArm(Hand::Right, q);
  const Eigen::Matrix<double, 3, 4> J = palmJacobian(world, Hand::Right);
  for (std::size_t j = 0; j < 4; ++j) {
    const double h = 1e-2;
    ArmAngles plus = q, minus = q;
    plus[j] += h;
    minus[j] -= h;
    world.resetArm(Hand::Right, plus);
    const Eigen::Vector3f a = world.palmPosition(Hand::Right);
    world.resetArm(Hand::Right, minus);
    const Eigen::Vector3f b = world.palmPosition(Hand::Right);
    const Eigen::Vector3d numeric = ((a - b) / (2 * h)).cast<double>();
    EXPECT_LT((numeric - J.col(static_cast<Eigen::Index>(j))).norm(), 2e-3) << "joint " << j;
  }
}

TEST(BimanualGrasp, ScriptedGraspLiftsTheBoxWithAnIdealReach) {
  // An ideal reach policy (a Jacobian step towards the pre-grasp target) isolates the script:
  // squeeze, lift at least 5 cm and hold for 2 s.
  sim::SceneDescription scene;
  const BimanualReachConfig config = bimanualConfigFrom(core::ParamSet(entry().paramSpecs()), scene);
  BimanualGrasp grasp(withObject(scene, Eigen::Vector3f(0.10f, 0.16f, 0.10f), 0.22f, 0.0f), config, {});
  const auto targets = grasp.pregraspTargets();
  EXPECT_NEAR(targets[0].y() - targets[1].y(), 0.16f + 2 * 0.03f + 0.02f, 1e-4f);
  auto ideal = [&](Hand hand) {
    return [&, hand](const Eigen::VectorXf&, Eigen::VectorXf& action) {
      const Eigen::Matrix<double, 3, 4> J = palmJacobian(grasp.world(), hand);
      const Eigen::Vector3d error =
          (targets[static_cast<std::size_t>(hand)] - grasp.world().palmPosition(hand)).cast<double>();
      const Eigen::Vector4d dq =
          J.transpose() * (J * J.transpose() + 1e-4 * Eigen::Matrix3d::Identity()).ldlt().solve(error);
      action = (dq / (10 * kDeg)).cwiseMax(-1.0).cwiseMin(1.0).cast<float>();
    };
  };
  const GraspResult result = grasp.run(ideal(Hand::Left), ideal(Hand::Right));
  EXPECT_LT(result.reachDistance[0], 0.02);
  EXPECT_LT(result.reachDistance[1], 0.02);
  EXPECT_TRUE(result.success) << result.failure << ", rise " << result.finalRise;
  EXPECT_GE(result.finalRise, 0.05);
}

}  // namespace
}  // namespace dojo::scenes
