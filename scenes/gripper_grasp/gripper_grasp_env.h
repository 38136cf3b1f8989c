#pragma once
// The gripper_grasp scene: a WSG-50 gripper without an arm learns to pick objects from an
// eye-in-hand depth camera (gripper-spec, seed 001: Yazici 2020, after Breyer et al.).

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/base/rng.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "core/sim/random_object.h"
#include "scenes/gripper_grasp/grasp_task.h"
#include "scenes/gripper_grasp/grasp_world.h"
#include "scenes/gripper_grasp/gripper_grasp_config.h"

namespace dojo::scenes {

/// The most objects an episode holds (render slots).
inline constexpr int kMaxGraspObjects = 5;

/// The config a run's scene parameters describe, checked (object ids within the split).
GripperGraspConfig gripperGraspConfigFrom(const core::ParamSet& params);

/// The grasping env. Observation Box {C, H, W} (depth, depth_width or rgbd); action Box [−1, 1]⁵
/// (full) or [−1, 1]³ (simplified); reward terms time_penalty, grasp, lift, step, success (each
/// the spec's value, weights 1). The time limit comes from the env pipeline.
class GripperGraspEnv final : public core::Env {
 public:
  explicit GripperGraspEnv(const GripperGraspConfig& config);

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }
  bool definesSuccess() const override { return true; }

  /// Drops and settles the objects, adds the gripper at h0, randomizes the camera; redraws when
  /// the camera sees no object (up to max_reset_attempts).
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;
  /// Takes object_count, extent, start_height and lift_dist at the next reset.
  void setParams(const core::ParamSet& params) override;

  /// The random stream at the episode's start, its settings and the actions since: restore()
  /// rebuilds the episode and replays them, so a restored env continues bit for bit.
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Static bodies, kMaxGraspObjects object slots (unused ones far below the floor), gripper links.
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;
  /// The wrist camera's depth, mask (in renderDescription() order) and RGB (when rendered).
  void cameraFrames(std::vector<core::CameraFrame>& out) const override;

  /// The world of the current episode (tests, benchmarks, scripted policies).
  GraspWorld& world() { return *m_world; }
  const GripperGraspConfig& config() const { return m_config; }
  const GraspEpisodeSettings& episodeSettings() const { return m_settings; }
  /// The ids (random set) or block indices of this episode's objects.
  const std::vector<int>& episodeObjects() const { return m_objectIds; }
  /// The last rendered camera image.
  const sim::CameraImage& image() const { return m_image; }

 private:
  void startEpisode();
  void stepEpisode(const Eigen::VectorXf& action);
  void writeObservation(Eigen::VectorXf& observation) const;
  sim::BodySpec objectBody(int id, int slot);
  int mapDrawable(int worldIndex) const;

  GripperGraspConfig m_config;
  GraspScene m_scene;
  GraspEpisodeSettings m_settings;
  GraspEpisodeSettings m_nextSettings;
  std::unique_ptr<GraspWorld> m_world;
  GraspEpisodeState m_state;
  core::Rng m_rng;
  core::Rng::State m_episodeStart;
  bool m_hasEpisode = false;
  std::vector<int> m_objectIds;
  std::vector<float> m_actions;
  std::map<int, sim::RandomObject> m_objectCache;
  sim::CameraImage m_image;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;
  Eigen::VectorXd m_terms;
  std::vector<core::BodyVisual> m_slotVisuals;
  mutable std::vector<sim::Pose> m_worldPoses;
};

/// Adds `gripper_grasp` to the scene registry (with its curriculum declaration).
void registerGripperGrasp(core::SceneRegistry& registry);

}  // namespace dojo::scenes
