// The grasping task's step (gripper-spec §1.2 moves, §1.6 episodes, §3 rewards).
//
// Full task:
// 1. grip < 0 closes an open gripper, grip > 0 opens a closed one; such a step simulates 0.2 s and
//    does not move. Otherwise the gripper moves by (dx, dy, dz)·max_translation in its own frame
//    (z down; the norm clipped to max_translation) and dyaw·max_yaw (the code clips positive yaw
//    only: min(dyaw, max_yaw)), then simulates 0.1 s.
// 2. A grasp is detected while closed with width > grasp_width. Success: a grasp held without a
//    break while the base rose more than lift_dist above where the grasp began.
// 3. Shaped terms: time_penalty −200 every step, grasp +100 and lift 1000·min(Δz, 0.03) while a
//    grasp is detected (Δz the base's rise this step); the success step returns only success
//    = 10 000 (as the code does; the seed's eq. 6.3 would subtract 200). Sparse: step −0.01, and
//    success = 1 alone on the success step.
// Simplified task:
// 4. Each step moves (dx, dy)·max_translation (norm clipped) and dyaw·max_yaw plus a scripted
//    descent. Below close_height it closes (0.2 s); with a grasp it lifts lift_steps × lift_step;
//    still grasped: success (term success = 1). No grasp after closing, or a step that descended
//    less than stall_distance, ends the episode as a failure.
#include "scenes/gripper_grasp/grasp_task.h"

#include <algorithm>

namespace dojo::scenes {
namespace {

constexpr double kShapedStep = -200.0;
constexpr double kShapedGrasp = 100.0;
constexpr double kLiftGain = 1000.0;
constexpr double kMaxLift = 0.03;
constexpr double kShapedSuccess = 10000.0;
constexpr double kSparseStep = -0.01;
constexpr double kSparseSuccess = 1.0;

double clip1(float value) { return std::clamp(static_cast<double>(value), -1.0, 1.0); }

// A translation with its norm clipped to `limit`.
Eigen::Vector3d clipNorm(Eigen::Vector3d v, double limit) {
  const double norm = v.norm();
  if (norm > limit) v *= limit / norm;
  return v;
}

}  // namespace

bool graspDetected(const GraspWorld& world, const GripperGraspConfig& config) {
  return world.gripper().closeCommanded() && world.gripper().width() > config.graspWidth;
}

void fullTaskStep(GraspWorld& world, const GripperGraspConfig& config, const GraspEpisodeSettings& settings,
                  const Eigen::VectorXf& action, GraspEpisodeState& state, Eigen::VectorXd& terms) {
  terms.setZero();
  sim::Wsg50Gripper& gripper = world.gripper();
  const double zBefore = gripper.position().z();

  // Gripper command or move.
  const double grip = clip1(action[4]);
  if (grip < 0.0 && !gripper.closeCommanded()) {
    gripper.close();
    world.simulate(config.gripperSubsteps);
  } else if (grip > 0.0 && gripper.closeCommanded()) {
    gripper.open();
    world.simulate(config.gripperSubsteps);
  } else {
    const Eigen::Vector3d delta =
        clipNorm(Eigen::Vector3d(clip1(action[0]), clip1(action[1]), clip1(action[2])) * config.maxTranslation,
                 config.maxTranslation);
    const double yaw = std::min(clip1(action[3]) * config.maxYaw, config.maxYaw);
    gripper.moveInGripperFrame(delta, yaw);
    world.simulate(config.actionSubsteps);
  }

  // Grasp, lift and success.
  const double zAfter = gripper.position().z();
  const bool grasp = graspDetected(world, config);
  if (grasp && !state.holding) {
    state.holding = true;
    state.holdStartZ = zAfter;
  } else if (!grasp) {
    state.holding = false;
  }
  const bool success = state.holding && zAfter - state.holdStartZ > settings.liftDist;
  if (success) {
    state.done = true;
    state.success = true;
    terms[kSuccessTerm] = config.reward == GraspReward::Shaped ? kShapedSuccess : kSparseSuccess;
    return;
  }
  if (config.reward == GraspReward::Sparse) {
    terms[kStepTerm] = kSparseStep;
    return;
  }
  terms[kTimePenalty] = kShapedStep;
  if (grasp) {
    terms[kGraspTerm] = kShapedGrasp;
    terms[kLiftTerm] = kLiftGain * std::min(zAfter - zBefore, kMaxLift);
  }
}

void simplifiedTaskStep(GraspWorld& world, const GripperGraspConfig& config, const Eigen::VectorXf& action,
                        GraspEpisodeState& state, Eigen::VectorXd& terms) {
  terms.setZero();
  sim::Wsg50Gripper& gripper = world.gripper();
  const double zBefore = gripper.position().z();

  // The agent's x, y, yaw plus the scripted descent (gripper frame: +z is down).
  Eigen::Vector3d delta =
      clipNorm(Eigen::Vector3d(clip1(action[0]), clip1(action[1]), 0.0) * config.maxTranslation, config.maxTranslation);
  delta.z() = config.descent;
  gripper.moveInGripperFrame(delta, std::min(clip1(action[2]) * config.maxYaw, config.maxYaw));
  world.simulate(config.actionSubsteps);
  const double zAfter = gripper.position().z();

  // Low enough: close, and lift when something is between the fingers.
  if (zAfter < config.closeHeight) {
    state.done = true;
    gripper.close();
    world.simulate(config.gripperSubsteps);
    if (!graspDetected(world, config)) return;
    for (int k = 0; k < config.liftSteps; ++k) {
      gripper.moveInGripperFrame(Eigen::Vector3d(0.0, 0.0, -config.liftStep), 0.0);
      world.simulate(config.actionSubsteps);
    }
    state.success = graspDetected(world, config);
    if (state.success) terms[kSuccessTerm] = 1.0;
    return;
  }
  // Stalled on something above the close height.
  if (zBefore - zAfter < config.stallDistance) state.done = true;
}

}  // namespace dojo::scenes
