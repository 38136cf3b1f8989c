// The gripper_grasp scene (gripper-spec §1–§3; seed 001: Yazici 2020).
//
// 1. Reset: the episode's settings (object count, extent, h0, lift distance) are taken from the
//    parameters, objects drawn (random ids of the split, or blocks with replacement) and dropped at
//    (U(−e, e), U(−e, e), 0.1) with a uniformly random orientation, one by one, then settled in a
//    gripper-free world; a fresh world of the scenery, the settled objects and the gripper at
//    (0, 0, h0), yaw 0, open, is built; the camera is randomized and renders. If the mask shows no
//    object the whole reset is redrawn (the seed's skip_empty_initial_state).
// 2. Step: the task's step (grasp_task.h), then a fresh image and observation.
// 3. Snapshots store the random stream at the episode's start, its settings and its actions;
//    restore() rebuilds the episode and replays them. Because every episode starts in a freshly
//    built world this is bit-exact, where saving Bullet's state could not restore its contact caches.
// 4. Drawing: static bodies, five object slots, gripper links. A slot without an object this
//    episode is parked 10 m below the origin; shapes are the episode's at the time of the call.
#include "scenes/gripper_grasp/gripper_grasp_env.h"

#include <cmath>

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"
#include "core/sim/camera_observation.h"

namespace dojo::scenes {
namespace {

constexpr std::uint32_t kSnapshotVersion = 1;
constexpr float kHiddenDepth = -10.0f;
constexpr float kWidthScale = 0.1f;
constexpr float kMaxWidthChannel = 1.2f;

std::vector<core::RewardTermSpec> graspTerms() {
  return {
      {.key = "time_penalty",
       .label = "Time penalty",
       .help = "Shaped reward: −200 on every step but the success step.",
       .defaultWeight = 1.0},
      {.key = "grasp",
       .label = "Grasp",
       .help = "Shaped reward: +100 on every step a grasp is detected (closed, width above grasp_width).",
       .defaultWeight = 1.0},
      {.key = "lift",
       .label = "Lift",
       .help = "Shaped reward: 1000 · Δz while grasping, Δz the base's rise this step in m (at most 0.03).",
       .defaultWeight = 1.0},
      {.key = "step",
       .label = "Step cost",
       .help = "Sparse reward: −0.01 on every step but the success step.",
       .defaultWeight = 1.0},
      {.key = "success",
       .label = "Success",
       .help = "10000 (shaped) or 1 (sparse, simplified) on the step the grasp succeeds.",
       .defaultWeight = 1.0},
  };
}

// The observation box: depth channels in [0, far], colour in [0, 255], the width channel in [0, 1.2].
core::Space observationSpaceOf(const GripperGraspConfig& config, const sim::CameraConfig& camera) {
  const int h = camera.height;
  const int w = camera.width;
  const Eigen::Index plane = static_cast<Eigen::Index>(h) * w;
  std::vector<float> highs;
  if (config.observation == GraspObservation::Rgbd) highs = {255.0f, 255.0f, 255.0f};
  highs.push_back(static_cast<float>(camera.far));
  if (config.observation != GraspObservation::Depth) highs.push_back(kMaxWidthChannel);
  const int channels = static_cast<int>(highs.size());
  Eigen::VectorXf low = Eigen::VectorXf::Zero(plane * channels);
  Eigen::VectorXf high(plane * channels);
  for (int c = 0; c < channels; ++c) high.segment(c * plane, plane).setConstant(highs[static_cast<std::size_t>(c)]);
  return core::Space::box(low, high, {channels, h, w});
}

// A uniformly random orientation.
Eigen::Quaternionf randomOrientation(core::Rng& rng) {
  for (;;) {
    const Eigen::Vector4d q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    if (q.norm() > 1e-9) {
      const Eigen::Vector4d u = q / q.norm();
      return Eigen::Quaternionf(static_cast<float>(u[0]), static_cast<float>(u[1]), static_cast<float>(u[2]),
                                static_cast<float>(u[3]));
    }
  }
}

core::BodyVisual slotPlaceholder(int slot) {
  return {.name = "object_" + std::to_string(slot),
          .shape = core::BodyVisual::Shape::Box,
          .size = Eigen::Vector3f::Constant(0.03f),
          .color = Eigen::Vector4f(0.8f, 0.5f, 0.2f, 1.0f)};
}

void writeSettings(core::BinaryWriter& out, const GraspEpisodeSettings& s) {
  out.write<std::int32_t>(s.objectCount);
  out.write<double>(s.extent);
  out.write<double>(s.startHeight);
  out.write<double>(s.liftDist);
}

GraspEpisodeSettings readSettings(core::BinaryReader& in) {
  GraspEpisodeSettings s;
  s.objectCount = in.read<std::int32_t>();
  s.extent = in.read<double>();
  s.startHeight = in.read<double>();
  s.liftDist = in.read<double>();
  if (s.objectCount < 1 || s.objectCount > kMaxGraspObjects || !std::isfinite(s.extent) ||
      !std::isfinite(s.startHeight) || !std::isfinite(s.liftDist))
    in.corrupt("gripper_grasp episode settings");
  return s;
}

GraspEpisodeSettings settingsOf(const GripperGraspConfig& c) {
  return {.objectCount = c.objectCount, .extent = c.extent, .startHeight = c.startHeight, .liftDist = c.liftDist};
}

}  // namespace

GripperGraspConfig gripperGraspConfigFrom(const core::ParamSet& params) {
  GripperGraspConfig config = core::configFrom<GripperGraspConfig>(params);
  for (std::size_t i = 0; i < config.objectIds.size(); ++i)
    sim::requireObjectInSplit(config.objectIds[i], config.objectSplit, {.key = "scene.params.object_ids"});
  return config;
}

GripperGraspEnv::GripperGraspEnv(const GripperGraspConfig& config)
    : m_config(config),
      m_scene(loadGraspScene(config.sceneFile.empty() ? config.scene : config.sceneFile, config.solverIterations)),
      m_settings(settingsOf(config)),
      m_nextSettings(settingsOf(config)),
      m_world(std::make_unique<GraspWorld>(m_scene, std::vector<sim::BodySpec>{})),
      m_rng(0),
      m_observationSpace(observationSpaceOf(config, m_scene.description.cameras.front().config)),
      m_actionSpace(core::Space::box(Eigen::VectorXf::Constant(config.task == GraspTask::Full ? 5 : 3, -1.0f),
                                     Eigen::VectorXf::Constant(config.task == GraspTask::Full ? 5 : 3, 1.0f))),
      m_rewardTerms(graspTerms()),
      m_terms(Eigen::VectorXd::Zero(kGraspTermCount)) {
  for (int slot = 0; slot < kMaxGraspObjects; ++slot) m_slotVisuals.push_back(slotPlaceholder(slot));
  m_rewardWeights = Eigen::VectorXd::Ones(kGraspTermCount);
  m_episodeStart = m_rng.state();
  m_actions.reserve(static_cast<std::size_t>(config.maxEpisodeSteps) * 5);
  m_world->camera().render(m_world->world(), m_image, true);
}

sim::BodySpec GripperGraspEnv::objectBody(int id, int slot) {
  const std::string name = "object_" + std::to_string(slot);
  if (m_config.objectSet == sim::GraspObjectSet::Blocks)
    return sim::woodenBlockBody(static_cast<sim::WoodenBlock>(id), name);
  auto found = m_objectCache.find(id);
  if (found == m_objectCache.end()) found = m_objectCache.emplace(id, sim::generateRandomObject(id)).first;
  return sim::randomObjectBody(found->second, name);
}

void GripperGraspEnv::startEpisode() {
  // Draw, drop and settle, build the episode's world, look; redraw when no object is in view.
  const bool withRgb = m_config.renderRgb || m_config.observation == GraspObservation::Rgbd;
  const sim::ObjectIdRange range = sim::objectSplitRange(m_config.objectSplit);
  for (int attempt = 0; attempt < m_config.maxResetAttempts; ++attempt) {
    m_objectIds.clear();
    std::vector<sim::BodySpec> objects;
    for (int k = 0; k < m_settings.objectCount; ++k) {
      int id = 0;
      if (m_config.objectSet == sim::GraspObjectSet::Blocks)
        id = static_cast<int>(m_rng.integer(sim::kWoodenBlockCount));
      else if (!m_config.objectIds.empty())
        id = m_config.objectIds[m_rng.integer(m_config.objectIds.size())];
      else
        id = range.first + static_cast<int>(m_rng.integer(static_cast<std::uint64_t>(range.last - range.first + 1)));
      m_objectIds.push_back(id);
      sim::BodySpec body = objectBody(id, k);
      const double e = m_settings.extent;
      body.pose.position = m_scene.spawn + Eigen::Vector3f(static_cast<float>(m_rng.uniform(-e, e)),
                                                           static_cast<float>(m_rng.uniform(-e, e)), 0.0f);
      body.pose.orientation = randomOrientation(m_rng);
      objects.push_back(std::move(body));
    }
    const std::vector<sim::Pose> rest = settleObjects(
        m_scene, objects,
        {.drop = m_config.dropSteps, .settle = m_config.settleSteps, .restSpeed = m_config.settleRestSpeed});
    for (std::size_t k = 0; k < objects.size(); ++k) objects[k].pose = rest[k];
    m_world = std::make_unique<GraspWorld>(m_scene, objects);
    const double h0 =
        m_settings.startHeight + (m_config.task == GraspTask::Simplified ? m_config.simplifiedHeightOffset : 0.0);
    m_world->gripper().resetPose(Eigen::Vector3d(0.0, 0.0, h0), 0.0, true);
    m_world->camera().randomize(m_rng);
    m_world->camera().render(m_world->world(), m_image, withRgb);
    if (m_world->seesObject(m_image.mask)) break;
  }
  for (int slot = 0; slot < m_world->objects(); ++slot)
    m_slotVisuals[static_cast<std::size_t>(slot)] =
        m_world->world().visuals()[static_cast<std::size_t>(m_world->staticBodies() + slot)];
  m_state = {};
  m_actions.clear();
}

void GripperGraspEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  if (seed) m_rng.reseed(*seed);
  m_settings = m_nextSettings;
  m_episodeStart = m_rng.state();
  m_hasEpisode = true;
  startEpisode();
  writeObservation(observation);
}

void GripperGraspEnv::stepEpisode(const Eigen::VectorXf& action) {
  // The task's step, then what the camera sees now.
  m_actions.insert(m_actions.end(), action.data(), action.data() + action.size());
  if (m_config.task == GraspTask::Full)
    fullTaskStep(*m_world, m_config, m_settings, action, m_state, m_terms);
  else
    simplifiedTaskStep(*m_world, m_config, action, m_state, m_terms);
  const bool withRgb = m_config.renderRgb || m_config.observation == GraspObservation::Rgbd;
  m_world->camera().render(m_world->world(), m_image, withRgb);
}

void GripperGraspEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  if (!m_hasEpisode) throw std::logic_error("GripperGraspEnv::step() before reset()");
  const bool wasDone = m_state.done;
  stepEpisode(action);
  out.rewardTerms = m_terms;
  out.reward = weightedReward(m_terms);
  out.success = !wasDone && m_state.success;
  out.terminated = m_state.done;
  out.truncated = false;
  writeObservation(out.observation);
  // A world that blew up ends the episode (sim_unstable; VecEnv keeps the observation before it).
  if (m_world->world().findInstability(m_config.stability, out.instability)) out.truncated = true;
}

void GripperGraspEnv::writeObservation(Eigen::VectorXf& observation) const {
  // Camera channels, then the width channel (0 except pixel [0, 0] = width / 0.1).
  observation.resize(m_observationSpace.flatSize());
  const Eigen::Index plane = static_cast<Eigen::Index>(m_image.width) * m_image.height;
  const bool rgbd = m_config.observation == GraspObservation::Rgbd;
  sim::writeCameraObservation(m_image, rgbd ? sim::CameraObservation::Rgbd : sim::CameraObservation::Depth, {},
                              observation.data());
  if (m_config.observation == GraspObservation::Depth) return;
  const Eigen::Index offset = plane * (rgbd ? 4 : 1);
  observation.segment(offset, plane).setZero();
  observation[offset] =
      std::clamp(static_cast<float>(m_world->gripper().width()) / kWidthScale, 0.0f, kMaxWidthChannel);
}

void GripperGraspEnv::setParams(const core::ParamSet& params) {
  const GripperGraspConfig next = core::configFrom<GripperGraspConfig>(params);
  m_nextSettings = settingsOf(next);
  m_config.maxEpisodeSteps = next.maxEpisodeSteps;
  m_config.stability = next.stability;
}

std::string GripperGraspEnv::snapshot() const {
  // Layout: version, next settings, the stream now, then (if an episode runs) its start, settings, actions.
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  writeSettings(out, m_nextSettings);
  core::writeRngState(out, m_rng);
  out.write<std::uint8_t>(m_hasEpisode ? 1 : 0);
  if (m_hasEpisode) {
    core::Rng startRng;
    startRng.setState(m_episodeStart);
    core::writeRngState(out, startRng);
    writeSettings(out, m_settings);
    out.writeVector(m_actions);
  }
  return out.bytes();
}

void GripperGraspEnv::restore(const std::string& snapshot) {
  // Parse everything first, then rebuild the episode and replay its actions.
  core::BinaryReader in(snapshot, "gripper_grasp snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("gripper_grasp snapshot version");
  const GraspEpisodeSettings next = readSettings(in);
  core::Rng now;
  core::readRngState(in, now);
  const auto hasEpisode = in.read<std::uint8_t>();
  if (hasEpisode > 1) in.corrupt("gripper_grasp episode flag");
  core::Rng start;
  GraspEpisodeSettings settings;
  std::vector<float> actions;
  if (hasEpisode == 1) {
    core::readRngState(in, start);
    settings = readSettings(in);
    actions = in.readVector<float>();
    if (actions.size() % static_cast<std::size_t>(m_actionSpace.flatSize()) != 0) in.corrupt("gripper_grasp actions");
  }
  if (!in.atEnd()) in.corrupt("trailing bytes");

  m_nextSettings = next;
  m_hasEpisode = hasEpisode == 1;
  if (m_hasEpisode) {
    m_rng.setState(start.state());
    m_episodeStart = start.state();
    m_settings = settings;
    startEpisode();
    const auto dim = static_cast<std::size_t>(m_actionSpace.flatSize());
    Eigen::VectorXf action(static_cast<Eigen::Index>(dim));
    for (std::size_t at = 0; at < actions.size(); at += dim) {
      for (std::size_t j = 0; j < dim; ++j) action[static_cast<Eigen::Index>(j)] = actions[at + j];
      stepEpisode(action);
    }
  }
  m_rng.setState(now.state());
}

int GripperGraspEnv::mapDrawable(int worldIndex) const {
  if (worldIndex < 0) return -1;
  const int objectsEnd = m_world->staticBodies() + m_world->objects();
  return worldIndex < objectsEnd ? worldIndex : worldIndex + (kMaxGraspObjects - m_world->objects());
}

core::RenderDescription GripperGraspEnv::renderDescription() const {
  const std::vector<core::BodyVisual> visuals = m_world->world().visuals();
  const auto statics = static_cast<std::size_t>(m_world->staticBodies());
  const auto robotFrom = statics + static_cast<std::size_t>(m_world->objects());
  core::RenderDescription description;
  description.bodies.assign(visuals.begin(), visuals.begin() + static_cast<std::ptrdiff_t>(statics));
  description.bodies.insert(description.bodies.end(), m_slotVisuals.begin(), m_slotVisuals.end());
  description.bodies.insert(description.bodies.end(), visuals.begin() + static_cast<std::ptrdiff_t>(robotFrom),
                            visuals.end());
  description.cameraTarget = Eigen::Vector3f(0.0f, 0.0f, -0.1f);
  description.cameraDistance = 0.9f;
  return description;
}

void GripperGraspEnv::poses(core::PoseSnapshot& out) const {
  m_world->world().poses(m_worldPoses);
  const int statics = m_world->staticBodies();
  const int objects = m_world->objects();
  const int robotParts = static_cast<int>(m_worldPoses.size()) - statics - objects;
  out.poses.resize(static_cast<std::size_t>(statics + kMaxGraspObjects + robotParts));
  for (int i = 0; i < static_cast<int>(m_worldPoses.size()); ++i)
    out.poses[static_cast<std::size_t>(mapDrawable(i))] = m_worldPoses[static_cast<std::size_t>(i)];
  for (int slot = objects; slot < kMaxGraspObjects; ++slot) {
    sim::Pose hidden;
    hidden.position = Eigen::Vector3f(0.0f, 0.0f, kHiddenDepth);
    out.poses[static_cast<std::size_t>(statics + slot)] = hidden;
  }
}

void GripperGraspEnv::cameraFrames(std::vector<core::CameraFrame>& out) const {
  out.resize(1);
  core::CameraFrame& frame = out.front();
  const sim::CameraSample& sample = m_world->camera().sample();
  frame.name = m_scene.description.cameras.front().name;
  frame.width = m_image.width;
  frame.height = m_image.height;
  frame.nearPlane = static_cast<float>(sample.intrinsics.near);
  frame.farPlane = static_cast<float>(sample.intrinsics.far);
  frame.depth = m_image.depth;
  frame.rgb = m_image.rgb;
  frame.mask.resize(m_image.mask.size());
  for (std::size_t i = 0; i < m_image.mask.size(); ++i) frame.mask[i] = mapDrawable(m_image.mask[i]);
}

void registerGripperGrasp(core::SceneRegistry& registry) {
  registry.add(
      {.id = "gripper_grasp",
       .displayName = "Gripper grasping (WSG-50, eye-in-hand depth)",
       .description = "A WSG-50 gripper without an arm picks procedural objects or wooden blocks from the "
                      "floor or a tray with an eye-in-hand 64 × 64 depth camera, full (5-D) or simplified "
                      "(scripted descent) task with a workspace curriculum; reproduces Yazici 2020 "
                      "(after Breyer et al.).",
       .paramSpecs = [] { return core::paramSpecsOf<GripperGraspConfig>(); },
       .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
         return std::make_unique<GripperGraspEnv>(gripperGraspConfigFrom(params));
       },
       .defaultAlgorithm = "sac",
       .curriculum =
           {{.key = "extent", .atZero = 0.01, .atOne = 0.10},
            {.key = "start_height", .atZero = 0.15, .atOne = 0.25},
            {.key = "lift_dist", .atZero = 0.01, .atOne = 0.10},
            {.key = "object_count", .atZero = 3.0, .atOne = 5.0, .rounding = core::CurriculumRounding::HalfEven}}});
}

}  // namespace dojo::scenes
