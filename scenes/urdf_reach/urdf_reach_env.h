#pragma once
// URDF reach: any robot a scene file builds (a URDF arm by default) moves a chosen link's origin to
// a target drawn in an area marker; every moving joint is one action (a position-target change).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "core/params/param_binding.h"
#include "core/sim/scene_file.h"
#include "core/sim/stability_bounds.h"
#include "core/sim/world.h"

namespace dojo::scenes {

/// The scene's constants, each described once.
struct UrdfReachConfig {
  /// Scene file with the robot (its first robot) and a `target_area` area marker; empty: the shipped
  /// resources/scenes/urdf_arm_reach.yaml.
  std::string sceneFile;
  /// The link whose frame origin reaches for the target.
  std::string tipLink = "tool";
  /// Largest change of a joint's position target per action, rad (prismatic: m), in [1e-3, 1].
  double actionScale = 0.08;
  /// Physics steps per action, in [1, 100].
  int frameSkip = 5;
  /// Distance at which the episode succeeds (and ends), m, in [1e-3, 1].
  double successDistance = 0.03;
  /// Time limit in actions, in [1, 100000].
  int maxEpisodeSteps = 150;

  /// Physics blow-up bounds (unstable_speed, unstable_angular_speed, unstable_distance; core/sim/stability_bounds.h).
  sim::StabilityBounds stability;

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(sceneFile, {.key = "scene_file",
                        .label = "Scene file",
                        .help = "Scene file with the robot and a target_area marker (empty: the shipped URDF arm).",
                        .group = "Scene"});
    b.field(tipLink, {.key = "tip_link",
                      .label = "Tip link",
                      .help = "Name of the link whose origin reaches for the target.",
                      .group = "Scene"});
    b.field(actionScale, {.key = "action_scale",
                          .label = "Action scale",
                          .help = "Largest joint target change per action, rad (prismatic joints: m).",
                          .min = 1e-3,
                          .max = 1.0,
                          .group = "Control",
                          .when = ApplyWhen::NextEpisode});
    b.field(frameSkip, {.key = "frame_skip",
                        .label = "Frame skip",
                        .help = "Physics steps per action.",
                        .min = 1,
                        .max = 100,
                        .group = "Control"});
    b.field(successDistance, {.key = "success_distance",
                              .label = "Success distance",
                              .help = "Tip-to-target distance that counts as reached (ends the episode), m.",
                              .min = 1e-3,
                              .max = 1.0,
                              .unit = "m",
                              .group = "Task",
                              .when = ApplyWhen::NextEpisode});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode length",
                              .help = "Time limit in actions.",
                              .min = 1,
                              .max = 100000,
                              .unit = "steps",
                              .group = "Task"});
    stability.describe(b);
  }
};

/// The reach task on the scene file's first robot.
class UrdfReachEnv final : public core::Env {
 public:
  explicit UrdfReachEnv(const UrdfReachConfig& config);

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override;
  bool definesSuccess() const override { return true; }
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;
  void setParams(const core::ParamSet& params) override;
  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;
  bool applyPush(const core::ExternalPush& push) override;

 private:
  Eigen::Vector3f tipPosition() const;
  void writeObservation(Eigen::VectorXf& observation) const;
  sim::MultiBodyRobot& robot() { return m_world->robot(0); }
  const sim::MultiBodyRobot& robot() const { return m_world->robot(0); }

  UrdfReachConfig m_config;
  sim::SceneDescription m_scene;
  std::unique_ptr<sim::World> m_world;
  std::vector<int> m_joints;
  int m_tip = -1;
  sim::SceneMarker m_area;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  core::Rng m_rng;
  Eigen::Vector3f m_target = Eigen::Vector3f::Zero();
  // A push for the physics steps of the next action (applyPush), cleared after it.
  std::optional<core::ExternalPush> m_push;
};

/// Registers `urdf_reach`.
void registerUrdfReach(core::SceneRegistry& registry);

}  // namespace dojo::scenes
