// URDF reach: a robot from a scene file (a URDF by default) reaches for a target.
//
// References: none to reproduce; the task is the usual joint-space reach (our own constants).
//
// 1. The world is the scene file's, its first robot the agent; robot contacts are switched off
//    (links collide with nothing), so a snapshot restores the trajectory bit for bit.
// 2. Actions: one per moving joint in link order, a ∈ [−1, 1] clipped, added × action_scale to the
//    joint's position target (clamped to its limits; continuous joints unclamped); then
//    frame_skip physics steps.
// 3. Observation: joint positions, joint velocities, tip − target (m) and the target (m).
// 4. Reward terms: `distance` = −‖tip − target‖ (weight 1) and `action` = −‖a‖² (weight 0.01);
//    success (and termination) when the distance is below success_distance.
// 5. Reset: joints at 0 (clamped into their limits) at rest, the target uniform in the
//    `target_area` marker; the seed reseeds the stream.
// 6. Pushes (the studio's Ctrl+drag) go to World::applyExternalForce before each physics step of
//    the next action; the target marker drawn last cannot be pushed.
#include "scenes/urdf_reach/urdf_reach_env.h"

#include <algorithm>
#include <cmath>

#include "core/base/binary_io.h"
#include "core/base/input_error.h"
#include "core/base/resource_dir.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {

namespace {

constexpr std::uint32_t kSnapshotVersion = 1;

const std::vector<core::RewardTermSpec> kTerms = {
    {.key = "distance", .label = "Distance", .help = "Minus the tip-to-target distance, m.", .defaultWeight = 1.0},
    {.key = "action", .label = "Action", .help = "Minus the squared action norm.", .defaultWeight = 0.01}};

sim::SceneDescription loadScene(const std::string& sceneFile) {
  return sim::loadSceneFile(sceneFile.empty() ? core::resourceDir() / "scenes/urdf_arm_reach.yaml"
                                              : core::resolveDataPath(sceneFile));
}

}  // namespace

UrdfReachEnv::UrdfReachEnv(const UrdfReachConfig& config) : m_config(config), m_scene(loadScene(config.sceneFile)) {
  // The world, without robot contacts; the moving joints, the tip and the target area.
  if (m_scene.robots.empty())
    throw core::InputError({.file = m_scene.file, .key = "robots"}, "the scene needs a robot");
  m_area = m_scene.requireMarker("target_area", sim::SceneMarker::Kind::Area);
  m_world = std::make_unique<sim::World>(m_scene.world);
  sim::buildWorld(m_scene, *m_world, [](sim::RobotSpec& spec) {
    spec.baseCollisionMask = 0;
    for (sim::LinkSpec& link : spec.links) link.collisionMask = 0;
  });
  for (int j = 0; j < robot().numJoints(); ++j)
    if (!robot().spec().links[static_cast<std::size_t>(j)].fixed) m_joints.push_back(j);
  if (m_joints.empty())
    throw core::InputError({.file = m_scene.file, .key = "robots"}, "the robot has no moving joint");
  m_tip = robot().findLink(config.tipLink);
  if (m_tip < 0) throw core::InputError({.key = "tip_link"}, "the robot has no link '" + config.tipLink + "'");

  const auto n = static_cast<Eigen::Index>(m_joints.size());
  m_actionSpace = core::Space::box(Eigen::VectorXf::Constant(n, -1.0f), Eigen::VectorXf::Constant(n, 1.0f));
  const Eigen::Index obs = 2 * n + 6;
  m_observationSpace = core::Space::box(Eigen::VectorXf::Constant(obs, -1e6f), Eigen::VectorXf::Constant(obs, 1e6f));
  m_rewardWeights = Eigen::VectorXd(2);
  for (std::size_t k = 0; k < kTerms.size(); ++k)
    m_rewardWeights[static_cast<Eigen::Index>(k)] = kTerms[k].defaultWeight;
}

const std::vector<core::RewardTermSpec>& UrdfReachEnv::rewardTerms() const { return kTerms; }

void UrdfReachEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  // Joints home at rest, a new target in the area.
  if (seed) m_rng.reseed(*seed);
  for (int j : m_joints) robot().resetJoint(j, 0.0);
  for (int k = 0; k < 3; ++k)
    m_target[k] = m_area.position[k] + static_cast<float>(m_rng.uniform(-0.5, 0.5)) * m_area.size[k];
  writeObservation(observation);
}

void UrdfReachEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  // Move the position targets, simulate, score.
  for (std::size_t k = 0; k < m_joints.size(); ++k) {
    const int j = m_joints[k];
    const double a = std::clamp(static_cast<double>(action[static_cast<Eigen::Index>(k)]), -1.0, 1.0);
    robot().setMotorTarget(j, robot().motorTarget(j) + a * m_config.actionScale);
  }
  // A push lasts the whole action: Bullet clears applied forces after every physics step.
  for (int s = 0; s < m_config.frameSkip; ++s) {
    if (m_push && s > 0) m_world->applyExternalForce(m_push->body, m_push->point, m_push->force);
    m_world->step();
  }
  m_push.reset();
  const double distance = (tipPosition() - m_target).norm();
  out.rewardTerms.resize(2);
  out.rewardTerms[0] = -distance;
  out.rewardTerms[1] = -static_cast<double>(action.cwiseMax(-1.0f).cwiseMin(1.0f).squaredNorm());
  out.reward = weightedReward(out.rewardTerms);
  out.success = distance < m_config.successDistance;
  out.terminated = out.success;
  out.truncated = false;
  writeObservation(out.observation);
  // A world that blew up ends the episode (sim_unstable; VecEnv keeps the observation before it).
  if (m_world->findInstability(m_config.stability, out.instability)) out.truncated = true;
}

void UrdfReachEnv::setParams(const core::ParamSet& params) {
  // Only the NextEpisode keys change; the world stays.
  const auto next = core::configFrom<UrdfReachConfig>(params);
  m_config.actionScale = next.actionScale;
  m_config.successDistance = next.successDistance;
  m_config.stability = next.stability;
}

Eigen::Vector3f UrdfReachEnv::tipPosition() const { return robot().linkPose(m_tip).position; }

void UrdfReachEnv::writeObservation(Eigen::VectorXf& observation) const {
  const auto n = static_cast<Eigen::Index>(m_joints.size());
  observation.resize(2 * n + 6);
  for (Eigen::Index k = 0; k < n; ++k) {
    observation[k] = static_cast<float>(robot().jointPosition(m_joints[static_cast<std::size_t>(k)]));
    observation[n + k] = static_cast<float>(robot().jointVelocity(m_joints[static_cast<std::size_t>(k)]));
  }
  observation.segment<3>(2 * n) = tipPosition() - m_target;
  observation.segment<3>(2 * n + 3) = m_target;
}

std::string UrdfReachEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  m_world->saveState(out);
  for (int k = 0; k < 3; ++k) out.write<float>(m_target[k]);
  core::writeRngState(out, m_rng);
  return out.bytes();
}

void UrdfReachEnv::restore(const std::string& snapshot) {
  core::BinaryReader in(snapshot, "urdf_reach snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("urdf_reach snapshot version");
  m_world->loadState(in);
  Eigen::Vector3f target;
  for (int k = 0; k < 3; ++k) target[k] = in.read<float>();
  if (!target.allFinite()) in.corrupt("target");
  core::Rng rng;
  core::readRngState(in, rng);
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_target = target;
  m_rng = rng;
  m_push.reset();
}

core::RenderDescription UrdfReachEnv::renderDescription() const {
  // The world's drawables, then the target as a small sphere.
  core::RenderDescription description;
  description.bodies = m_world->visuals();
  description.bodies.push_back({.name = "target",
                                .shape = core::BodyVisual::Shape::Sphere,
                                .size = Eigen::Vector3f(0.02f, 0.0f, 0.0f),
                                .color = Eigen::Vector4f(0.9f, 0.2f, 0.2f, 1.0f)});
  description.cameraTarget = m_area.position;
  description.cameraDistance = 1.6f;
  return description;
}

void UrdfReachEnv::poses(core::PoseSnapshot& out) const {
  m_world->poses(out.poses);
  core::Pose target;
  target.position = m_target;
  out.poses.push_back(target);
}

bool UrdfReachEnv::applyPush(const core::ExternalPush& push) {
  // Applied now for the first physics step, kept for the others of the next action.
  if (!m_world->applyExternalForce(push.body, push.point, push.force)) return false;
  m_push = push;
  return true;
}

void registerUrdfReach(core::SceneRegistry& registry) {
  registry.add({.id = "urdf_reach",
                .displayName = "URDF reach",
                .description = "A robot from a scene file (by default the URDF test arm) moves a link to a random "
                               "target; one action per moving joint.",
                .paramSpecs = [] { return core::paramSpecsOf<UrdfReachConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  return std::make_unique<UrdfReachEnv>(core::configFrom<UrdfReachConfig>(params));
                },
                .defaultAlgorithm = "ppo"});
}

}  // namespace dojo::scenes
