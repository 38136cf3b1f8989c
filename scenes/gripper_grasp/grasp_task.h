#pragma once
// One step of the full and the simplified grasping task (gripper-spec §1.2, §1.6, §3): the action
// turned into gripper motion, the physics, grasp detection, success and the reward terms.

#include <Eigen/Core>

#include "scenes/gripper_grasp/grasp_world.h"
#include "scenes/gripper_grasp/gripper_grasp_config.h"

namespace dojo::scenes {

/// The reward terms, in rewardTerms() order; each value is already the spec's reward, so the default
/// weights are all 1 and the reward is their sum.
enum GraspTerm : int { kTimePenalty = 0, kGraspTerm, kLiftTerm, kStepTerm, kSuccessTerm, kGraspTermCount };

/// What an episode carries from step to step.
struct GraspEpisodeState {
  /// The full task's success test: a grasp held since the base was at this height.
  bool holding = false;
  double holdStartZ = 0.0;
  /// The episode ended (success or a simplified failure).
  bool done = false;
  bool success = false;
};

/// The curriculum-driven values an episode starts with (kept in snapshots).
struct GraspEpisodeSettings {
  int objectCount = 5;
  double extent = 0.1;
  double startHeight = 0.25;
  double liftDist = 0.1;
};

/// True while the fingers are closed on something: close commanded and width > grasp_width.
bool graspDetected(const GraspWorld& world, const GripperGraspConfig& config);

/// One full-task step of `action` (Box [−1, 1]⁵: dx, dy, dz, dyaw, grip); writes the terms.
void fullTaskStep(GraspWorld& world, const GripperGraspConfig& config, const GraspEpisodeSettings& settings,
                  const Eigen::VectorXf& action, GraspEpisodeState& state, Eigen::VectorXd& terms);

/// One simplified-task step of `action` (Box [−1, 1]³: dx, dy, dyaw) with the scripted descent,
/// close and lift; writes the terms.
void simplifiedTaskStep(GraspWorld& world, const GripperGraspConfig& config, const Eigen::VectorXf& action,
                        GraspEpisodeState& state, Eigen::VectorXd& terms);

}  // namespace dojo::scenes
