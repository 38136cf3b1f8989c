// The crawler arena: ML-Agents' Crawler task (crawler spec §1.5–1.7, §2) on N robots in one world.
//
// 1. One Bullet world holds the floor (an infinite plane) and N crawlers. Robot parts collide with
//    static bodies only, so agents pass through each other; in a shared world they stand on a
//    square grid agent_spacing apart only for viewing.
// 2. A decision sets every joint's target and every leg part's strength from the action, then runs
//    decision_period physics steps. After each physics step the floor contacts are read from the
//    dispatcher and every running agent adds its per-step terms (vel_look = m·l, the seed's
//    encourage and body_pos penalties), tests the target (goal) and the fall (body or an upper leg
//    on the floor, −1, episode over).
// 3. Exact restores: every part always overlaps the plane in the broadphase, so the pairs are
//    created once, in construction order (updatePairs), and never change; the contact cache is
//    cleared at every decision and reset, so a decision depends only on the saved state.
// 4. The target is a 1 m cube tested analytically against the parts (sphere and capsules), not a
//    collider: it never pushes the crawler.
#include "scenes/crawler/crawler_arena.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "core/base/input_error.h"
#include "core/base/resource_dir.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSaveVersion = 1;
constexpr float kTargetHalf = 0.5f;
// A part touches the floor when a contact point is within this distance, m.
constexpr float kContactMargin = 0.01f;
// The downward ray's reach, m (observation 6).
constexpr float kRayLength = 10.0f;

// Part p (0 body, then leg0 upper, leg0 lower, …) as a robot link index (−1: the base).
int partLink(int part) {
  if (part == 0) return -1;
  return sim::crawlerLink((part - 1) / 2, 1 + (part - 1) % 2);
}
// The observed parent of part p (−2: the orientation frame O).
int partParent(int part) {
  if (part == 0) return -2;
  return (part - 1) % 2 == 0 ? 0 : part - 1;
}

void putQuaternion(const Eigen::Quaternionf& q, Eigen::Ref<Eigen::VectorXf> out, int& k) {
  out[k++] = q.x();
  out[k++] = q.y();
  out[k++] = q.z();
  out[k++] = q.w();
}
void putVector(const Eigen::Vector3f& v, Eigen::Ref<Eigen::VectorXf> out, int& k) {
  for (int i = 0; i < 3; ++i) out[k++] = v[i];
}

// The horizontal unit vector from `from` to `to`, or `fallback` flattened when they coincide.
Eigen::Vector3f horizontalDirection(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                    const Eigen::Vector3f& fallback) {
  Eigen::Vector3f d = to - from;
  d.z() = 0.0f;
  if (d.norm() < 1e-6f) d = Eigen::Vector3f(fallback.x(), fallback.y(), 0.0f);
  if (d.norm() < 1e-6f) d = Eigen::Vector3f::UnitX();
  return d.normalized();
}

// Distance from a point to an axis-aligned box.
float pointBoxDistance(const Eigen::Vector3f& p, const Eigen::Vector3f& centre, float half) {
  const Eigen::Vector3f d = ((p - centre).cwiseAbs().array() - half).cwiseMax(0.0f).matrix();
  return d.norm();
}

float lerp(double low, double high, float action) {
  const double t = (std::clamp(action, -1.0f, 1.0f) + 1.0) * 0.5;
  return static_cast<float>(low + (high - low) * t);
}
}  // namespace

std::vector<core::RewardTermSpec> crawlerRewardTerms() {
  return {{.key = "vel_look",
           .label = "Speed × facing",
           .help = "Σ over the decision's physics steps of m·l: m the speed match to v_t towards the target, "
                   "l = (facing·f̂ + 1)/2 (each in [0, 1]).",
           .defaultWeight = 1.0},
          {.key = "encourage",
           .label = "Encourage",
           .help = "Seed preset: −0.5/MaxStep per physics step (MaxStep in physics steps); 0 otherwise.",
           .defaultWeight = 1.0},
          {.key = "body_pos",
           .label = "Body position",
           .help = "Seed preset: −0.5/MaxStep per physics step while the body_pos condition holds; 0 otherwise.",
           .defaultWeight = 1.0},
          {.key = "goal",
           .label = "Goal",
           .help = "Touching the target: +1 (ML-Agents) or goal_reward (seed, +500).",
           .defaultWeight = 1.0},
          {.key = "fall",
           .label = "Fall",
           .help = "−1 when the body or an upper leg touches the floor (the episode ends).",
           .defaultWeight = 1.0}};
}

sim::SceneDescription loadCrawlerScene(const std::string& sceneFile) {
  return sim::loadSceneFile(sceneFile.empty() ? core::resourceDir() / "scenes/crawler.yaml"
                                              : core::resolveDataPath(sceneFile));
}

CrawlerArena::CrawlerArena(const sim::SceneDescription& scene, const CrawlerSceneConfig& config, int numAgents)
    : m_config(config) {
  // The timing preset decides the world's physics settings.
  sim::WorldSettings settings = scene.world;
  if (config.timing == CrawlerTiming::MlAgents) {
    settings.timeStep = 1.0 / 75.0;
    settings.solverIterations = 12;
    settings.gravity = Eigen::Vector3f(0.0f, 0.0f, -9.81f * 1.5f);
  } else if (config.timing == CrawlerTiming::Seed) {
    settings.timeStep = 0.02;
    settings.solverIterations = 12;
    settings.gravity = Eigen::Vector3f(0.0f, 0.0f, -9.81f);
  }
  m_world = std::make_unique<sim::World>(settings);

  // The floor and the other bodies; the crawler is the file's first robot.
  for (const sim::BodySpec& body : scene.bodies) m_world->addBody(body);
  m_floor = scene.findBody("floor");
  if (m_floor < 0 || scene.bodies[static_cast<std::size_t>(m_floor)].shape.kind != sim::ShapeKind::Plane)
    throw core::InputError({.file = scene.file, .key = "bodies"}, "the crawler scene needs a plane body named 'floor'");
  m_floorHeight = scene.bodies[static_cast<std::size_t>(m_floor)].pose.position.z();
  if (scene.robots.empty() || scene.robots.front().builder != "crawler")
    throw core::InputError({.file = scene.file, .key = "robots"},
                           "the crawler scene's first robot must use the 'crawler' builder");
  const sim::SceneRobot& entry = scene.robots.front();
  m_robotConfig = core::configFrom<sim::CrawlerConfig>(entry.params);
  m_startPose = entry.pose;
  m_targetCentre = scene.requireMarker("target_area", sim::SceneMarker::Kind::Area).position;

  // N crawlers on a square grid, the drive gain computed for this world's step.
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(numAgents))));
  m_agents.resize(static_cast<std::size_t>(numAgents));
  for (int i = 0; i < numAgents; ++i) {
    Agent& agent = m_agents[static_cast<std::size_t>(i)];
    const float spacing = static_cast<float>(config.agentSpacing);
    const int column = i % side;
    const int row = i / side;
    agent.origin = Eigen::Vector3f(spacing * static_cast<float>(column), spacing * static_cast<float>(row), 0.0f);
    sim::Pose pose = m_startPose;
    pose.position += agent.origin;
    sim::RobotSpec spec = sim::buildCrawler(m_robotConfig, pose, entry.name + std::to_string(i));
    spec.positionGain =
        sim::crawlerPositionGain(m_robotConfig.driveSpring, m_robotConfig.driveDamper, settings.timeStep);
    m_world->addRobot(spec);
    agent.strength.fill(1.0);
  }
  m_world->updatePairs();
}

void CrawlerArena::setConfig(const CrawlerSceneConfig& config) {
  // Timing, decision period and layout were fixed at construction.
  const CrawlerSceneConfig old = m_config;
  m_config = config;
  m_config.timing = old.timing;
  m_config.decisionPeriod = old.decisionPeriod;
  m_config.agentSpacing = old.agentSpacing;
  m_config.worldMode = old.worldMode;
  m_config.sceneFile = old.sceneFile;
}

void CrawlerArena::respawnTarget(Agent& agent) {
  // Uniform in the disc of radius target_radius around the arena's target-area centre.
  const double r = m_config.targetRadius * std::sqrt(agent.rng.uniform());
  const double a = 2.0 * std::numbers::pi * agent.rng.uniform();
  agent.target = agent.origin + m_targetCentre +
                 Eigen::Vector3f(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), 0.0f);
  agent.target.z() = m_floorHeight + kTargetHalf;
}

void CrawlerArena::resetAgent(int index, const std::uint64_t* seed) {
  // Start pose with a random yaw, legs straight and at rest, full strength, a new target and speed.
  Agent& agent = m_agents[static_cast<std::size_t>(index)];
  if (seed) agent.rng.reseed(*seed);
  sim::MultiBodyRobot& robot = m_world->robot(index);
  sim::Pose pose = m_startPose;
  pose.position += agent.origin;
  const double yaw = agent.rng.uniform(-std::numbers::pi, std::numbers::pi);
  pose.orientation = Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ()) * m_startPose.orientation;
  robot.resetBase(pose);
  agent.strength.fill(1.0);
  for (int j = 0; j < robot.numJoints(); ++j) {
    robot.setMaxForce(j, m_robotConfig.maxForce);
    robot.resetJoint(j, 0.0);
  }
  agent.speed = m_config.randomSpeed ? agent.rng.uniform(0.1, m_config.targetSpeed) : m_config.targetSpeed;
  respawnTarget(agent);
  agent.done = false;
  m_world->clearContactCache();
}

bool CrawlerArena::touchesTarget(int index) const {
  // The body sphere, then five points along each leg capsule's axis, against the cube.
  const sim::MultiBodyRobot& robot = m_world->robot(index);
  const Eigen::Vector3f& target = m_agents[static_cast<std::size_t>(index)].target;
  const auto bodyRadius = static_cast<float>(m_robotConfig.bodyRadius);
  if (pointBoxDistance(robot.linkPose(-1).position, target, kTargetHalf) <= bodyRadius) return true;
  const auto legRadius = static_cast<float>(m_robotConfig.legRadius);
  for (int part = 1; part < kCrawlerParts; ++part) {
    const int link = partLink(part);
    const sim::Pose pose = robot.linkPose(link);
    const float half = 0.5f * robot.spec().links[static_cast<std::size_t>(link)].shape.size.y();
    const Eigen::Vector3f axis = pose.orientation * Eigen::Vector3f::UnitZ();
    for (int s = 0; s < 5; ++s) {
      const float t = -half + half * 0.5f * static_cast<float>(s);
      if (pointBoxDistance(pose.position + t * axis, target, kTargetHalf) <= legRadius) return true;
    }
  }
  return false;
}

void CrawlerArena::accumulate(int index, CrawlerStepOutcome& out) {
  // One physics step's terms for a running agent.
  Agent& agent = m_agents[static_cast<std::size_t>(index)];
  const sim::MultiBodyRobot& robot = m_world->robot(index);
  const std::vector<std::uint8_t>& touching = m_touching[static_cast<std::size_t>(index)];
  const sim::Pose body = robot.linkPose(-1);
  robot.linkVelocities(m_linear, m_angular);
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (int part = 0; part < kCrawlerParts; ++part) mean += m_linear[static_cast<std::size_t>(partLink(part) + 1)];
  mean /= static_cast<float>(kCrawlerParts);
  const Eigen::Vector3f forward = body.orientation * Eigen::Vector3f::UnitX();
  const Eigen::Vector3f f = horizontalDirection(body.position, agent.target, forward);
  const double vt = agent.speed;

  // vel_look = m·l.
  double m = 0.0;
  if (m_config.speedTerm == CrawlerSpeedTerm::MlAgents) {
    const double error = std::min(static_cast<double>((mean - f * static_cast<float>(vt)).norm()), vt) / vt;
    m = std::pow(1.0 - error * error, 2);
  } else {
    m = std::pow(1.0 - static_cast<double>(mean.squaredNorm()) / vt, 2);
  }
  const double l = (static_cast<double>(f.dot(forward)) + 1.0) * 0.5;
  out.terms[kVelLook] += m * l;

  // The seed's per-step penalties.
  const bool seed = m_config.rewardPreset == CrawlerRewardPreset::Seed;
  const double perStep = 0.5 / (static_cast<double>(m_config.maxEpisodeSteps) * m_config.decisionPeriod);
  if (seed) {
    out.terms[kEncourage] -= perStep;
    bool below = true;
    if (m_config.bodyPos == CrawlerBodyPos::BodyBelow)
      below = body.position.z() - m_floorHeight < static_cast<float>(m_config.bodyPosHeight);
    else if (m_config.bodyPos == CrawlerBodyPos::BodyContact)
      below = touching[0] != 0;
    if (below) out.terms[kBodyPos] -= perStep;
  }

  // The goal: respawn (ML-Agents) or end the episode (seed).
  if (touchesTarget(index)) {
    out.goal = true;
    out.terms[kGoal] += seed ? m_config.goalReward : 1.0;
    if (seed) {
      out.terminated = true;
      agent.done = true;
      return;
    }
    respawnTarget(agent);
  }

  // A fall: the body or an upper leg on the floor.
  bool fell = touching[0] != 0;
  for (int leg = 0; leg < sim::kCrawlerLegs; ++leg)
    fell = fell || touching[static_cast<std::size_t>(sim::crawlerLink(leg, 1) + 1)] != 0;
  if (fell) {
    out.terms[kFall] -= 1.0;
    out.terminated = true;
    agent.done = true;
  }
}

void CrawlerArena::step(const Eigen::MatrixXf& actions, std::vector<CrawlerStepOutcome>& outcomes) {
  // Targets and strengths from each action column (crawler spec §1.4, §1.6).
  const int n = numAgents();
  outcomes.assign(static_cast<std::size_t>(n), CrawlerStepOutcome{});
  const double yawLimit = m_robotConfig.hipYawLimitDeg * std::numbers::pi / 180.0;
  for (int i = 0; i < n; ++i) {
    sim::MultiBodyRobot& robot = m_world->robot(i);
    Agent& agent = m_agents[static_cast<std::size_t>(i)];
    agent.done = false;
    const auto a = actions.col(i);
    for (int leg = 0; leg < sim::kCrawlerLegs; ++leg) {
      const int yaw = sim::crawlerLink(leg, 0), upper = yaw + 1, lower = yaw + 2;
      const auto& liftLink = robot.spec().links[static_cast<std::size_t>(upper)];
      const auto& kneeLink = robot.spec().links[static_cast<std::size_t>(lower)];
      robot.setMotorTarget(upper, lerp(liftLink.lower, liftLink.upper, a[2 * leg]));
      robot.setMotorTarget(yaw, lerp(-yawLimit, yawLimit, a[2 * leg + 1]));
      robot.setMotorTarget(lower, lerp(kneeLink.lower, kneeLink.upper, a[8 + leg]));
      const double upperStrength = (std::clamp(a[12 + leg], -1.0f, 1.0f) + 1.0) * 0.5;
      const double lowerStrength = (std::clamp(a[16 + leg], -1.0f, 1.0f) + 1.0) * 0.5;
      agent.strength[static_cast<std::size_t>(2 * leg)] = upperStrength;
      agent.strength[static_cast<std::size_t>(2 * leg + 1)] = lowerStrength;
      robot.setMaxForce(yaw, upperStrength * m_robotConfig.maxForce);
      robot.setMaxForce(upper, upperStrength * m_robotConfig.maxForce);
      robot.setMaxForce(lower, lowerStrength * m_robotConfig.maxForce);
    }
  }

  // decision_period physics steps; each running agent scores every one.
  m_world->clearContactCache();
  for (int s = 0; s < m_config.decisionPeriod; ++s) {
    m_world->step();
    m_world->touchingParts(m_floor, kContactMargin, m_touching);
    for (int i = 0; i < n; ++i)
      if (!m_agents[static_cast<std::size_t>(i)].done) accumulate(i, outcomes[static_cast<std::size_t>(i)]);
  }
}

void CrawlerArena::observe(int index, Eigen::Ref<Eigen::VectorXf> out) const {
  // Frame O: at the body centre, level, facing the target (x forward, y left, z up).
  const Agent& agent = m_agents[static_cast<std::size_t>(index)];
  const sim::MultiBodyRobot& robot = m_world->robot(index);
  const sim::Pose body = robot.linkPose(-1);
  const Eigen::Vector3f forward = body.orientation * Eigen::Vector3f::UnitX();
  const Eigen::Vector3f f = horizontalDirection(body.position, agent.target, forward);
  Eigen::Matrix3f frame;
  frame.col(0) = f;
  frame.col(1) = Eigen::Vector3f::UnitZ().cross(f);
  frame.col(2) = Eigen::Vector3f::UnitZ();
  const Eigen::Quaternionf frameRotation(frame);
  const Eigen::Matrix3f toFrame = frame.transpose();
  robot.linkVelocities(m_linear, m_angular);
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (int part = 0; part < kCrawlerParts; ++part) mean += m_linear[static_cast<std::size_t>(partLink(part) + 1)];
  mean /= static_cast<float>(kCrawlerParts);
  const Eigen::Vector3f goalVelocity = f * static_cast<float>(agent.speed);

  // 1–6: speed error, velocities, facing, target, downward ray.
  int k = 0;
  out[k++] = (goalVelocity - mean).norm();
  putVector(toFrame * mean, out, k);
  putVector(toFrame * goalVelocity, out, k);
  putQuaternion(Eigen::Quaternionf::FromTwoVectors(forward, f), out, k);
  putVector(toFrame * (agent.target - body.position), out, k);
  const float height = body.position.z() - m_floorHeight;
  out[k++] = height >= 0.0f && height <= kRayLength ? height / kRayLength : 1.0f;

  // 7: floor contact per part, and each leg part's strength.
  const std::vector<std::uint8_t>* touching =
      m_touching.size() > static_cast<std::size_t>(index) ? &m_touching[static_cast<std::size_t>(index)] : nullptr;
  for (int part = 0; part < kCrawlerParts; ++part) {
    out[k++] = touching && (*touching)[static_cast<std::size_t>(partLink(part) + 1)] ? 1.0f : 0.0f;
    if (part > 0) out[k++] = static_cast<float>(agent.strength[static_cast<std::size_t>(part - 1)]);
  }

  // Poses: model-space position, rotation, parent-relative rotation, model-space velocity.
  std::array<Eigen::Quaternionf, kCrawlerParts> rotations;
  for (int part = 0; part < kCrawlerParts; ++part) {
    const sim::Pose pose = robot.linkPose(partLink(part));
    rotations[static_cast<std::size_t>(part)] = pose.orientation;
    const int parent = partParent(part);
    const Eigen::Quaternionf parentRotation =
        parent == -2 ? frameRotation : rotations[static_cast<std::size_t>(parent)];
    putVector(toFrame * (pose.position - body.position), out, k);
    putQuaternion((frameRotation.conjugate() * pose.orientation).normalized(), out, k);
    putQuaternion((parentRotation.conjugate() * pose.orientation).normalized(), out, k);
    putVector(toFrame * m_linear[static_cast<std::size_t>(partLink(part) + 1)], out, k);
  }
}

void CrawlerArena::save(core::BinaryWriter& out) const {
  // Layout: version, agent count, the world, then per agent target, speed, strengths, stream.
  out.write<std::uint32_t>(kSaveVersion);
  out.write<std::int32_t>(numAgents());
  m_world->saveState(out);
  for (const Agent& agent : m_agents) {
    for (int i = 0; i < 3; ++i) out.write<float>(agent.target[i]);
    out.write<double>(agent.speed);
    for (double s : agent.strength) out.write<double>(s);
    core::writeRngState(out, agent.rng);
  }
  for (const auto& flags : m_touching) {
    out.write<std::int32_t>(static_cast<std::int32_t>(flags.size()));
    for (std::uint8_t flag : flags) out.write<std::uint8_t>(flag);
  }
}

void CrawlerArena::load(core::BinaryReader& in) {
  if (in.read<std::uint32_t>() != kSaveVersion) in.corrupt("crawler state version");
  if (in.read<std::int32_t>() != numAgents()) in.corrupt("crawler agent count");
  m_world->loadState(in);
  for (int i = 0; i < numAgents(); ++i) {
    Agent& agent = m_agents[static_cast<std::size_t>(i)];
    for (int c = 0; c < 3; ++c) agent.target[c] = in.read<float>();
    agent.speed = in.read<double>();
    for (double& s : agent.strength) s = in.read<double>();
    if (!agent.target.allFinite() || !std::isfinite(agent.speed) || !(agent.speed > 0.0)) in.corrupt("crawler target");
    core::readRngState(in, agent.rng);
    // The motors' force limits follow the restored strengths.
    sim::MultiBodyRobot& robot = m_world->robot(i);
    for (int leg = 0; leg < sim::kCrawlerLegs; ++leg) {
      const double upper = agent.strength[static_cast<std::size_t>(2 * leg)] * m_robotConfig.maxForce;
      const double lower = agent.strength[static_cast<std::size_t>(2 * leg + 1)] * m_robotConfig.maxForce;
      robot.setMaxForce(sim::crawlerLink(leg, 0), upper);
      robot.setMaxForce(sim::crawlerLink(leg, 1), upper);
      robot.setMaxForce(sim::crawlerLink(leg, 2), lower);
    }
  }
  m_touching.clear();
  for (int i = 0; i < numAgents(); ++i) {
    const auto size = in.read<std::int32_t>();
    if (size != m_world->robot(i).numJoints() + 1) in.corrupt("crawler contact flags");
    std::vector<std::uint8_t> flags(static_cast<std::size_t>(size));
    for (std::uint8_t& flag : flags) flag = in.read<std::uint8_t>();
    m_touching.push_back(std::move(flags));
  }
  m_world->clearContactCache();
}

core::RenderDescription CrawlerArena::renderDescription(int drawn) const {
  // The floor (and other bodies), each drawn agent's parts, then the drawn agents' targets.
  core::RenderDescription description;
  const std::vector<core::BodyVisual> all = m_world->visuals();
  const int bodies = m_world->numBodies();
  const int perRobot = 1 + m_world->robot(0).numJoints();
  const int count = std::clamp(drawn, 1, numAgents());
  description.bodies.assign(all.begin(), all.begin() + bodies + count * perRobot);
  for (int i = 0; i < count; ++i)
    description.bodies.push_back({.name = "target" + std::to_string(i),
                                  .shape = core::BodyVisual::Shape::Box,
                                  .size = Eigen::Vector3f::Constant(2.0f * kTargetHalf),
                                  .color = Eigen::Vector4f(0.1f, 0.8f, 0.2f, 1.0f)});
  description.cameraTarget = m_startPose.position;
  description.cameraDistance = 9.0f;
  return description;
}

void CrawlerArena::poses(int drawn, std::vector<core::Pose>& out) const {
  m_world->poses(out);
  const int bodies = m_world->numBodies();
  const int perRobot = 1 + m_world->robot(0).numJoints();
  const int count = std::clamp(drawn, 1, numAgents());
  out.resize(static_cast<std::size_t>(bodies + count * perRobot));
  for (int i = 0; i < count; ++i) {
    core::Pose pose;
    pose.position = m_agents[static_cast<std::size_t>(i)].target;
    out.push_back(pose);
  }
}

}  // namespace dojo::scenes
