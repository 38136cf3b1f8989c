// The scripted grasp (the thesis's grasping module, Section 3.2: "the hands push against each
// other and slowly move upwards thus lifting the object").
//
// 1. Pre-grasp targets: the object's centre ± (half width + approach gap + half palm thickness)
//    along the object's own y axis, left palm on +y.
// 2. Reach: both hands at once with the trained policies, up to reach_steps, contacts off (as in
//    training); a hand stops when it is within the reach tolerance.
// 3. Correction: a damped least-squares step on the palm Jacobian per control step moves each palm
//    onto its target (the learned reach is centimetres off); then contacts go on.
// 4. Squeeze: the motor torque limit drops to squeeze_torque and the palm targets move
//    squeeze_depth behind the faces; the bounded torque is the grip force.
// 5. Lift at lift_speed to lift_height, then hold for hold_time while the palms keep squeezing.
//    Success: the object stays ≥ success_height above its rest height throughout the hold.
#include "scenes/bimanual_reach/bimanual_grasp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sim/humanoid_upper_body.h"

namespace dojo::scenes {
namespace {
// Largest Cartesian correction per control step, m, and the damping of the least-squares step, m.
constexpr double kMaxServoStep = 0.03;
constexpr double kDamping = 0.02;
// Weight of the palm-orientation row against the position rows, m.
constexpr double kNormalWeight = 0.05;
}  // namespace

Eigen::Matrix<double, 3, 4> palmJacobian(const BimanualWorld& world, Hand hand) {
  // Column j: axis_j × (palm − pivot_j), all in world coordinates.
  Eigen::Matrix<double, 3, 4> jacobian;
  const Eigen::Vector3f palm = world.palmPosition(hand);
  for (int j = 0; j < 4; ++j) {
    const int link = sim::humanoidLink(static_cast<int>(hand), j);
    const Eigen::Vector3f axis = world.robot().jointAxis(link);
    jacobian.col(j) = axis.cross(palm - world.robot().jointPivot(link)).cast<double>();
  }
  return jacobian;
}

sim::SceneDescription withObject(const sim::SceneDescription& scene, const Eigen::Vector3f& size, float x, float y,
                                 float mass) {
  sim::SceneDescription out = scene;
  const int object = out.findBody("object");
  const int table = out.findBody("table");
  if (object < 0 || table < 0) return out;
  sim::BodySpec& body = out.bodies[static_cast<std::size_t>(object)];
  const sim::BodySpec& tableBody = out.bodies[static_cast<std::size_t>(table)];
  const float tableTop = tableBody.pose.position.z() + 0.5f * tableBody.shape.size.z();
  body.shape.size = size;
  body.pose.position = Eigen::Vector3f(x, y, tableTop + 0.5f * size.z());
  if (mass > 0.0f) body.mass = mass;
  return out;
}

BimanualGrasp::BimanualGrasp(const sim::SceneDescription& scene, const BimanualReachConfig& reach,
                             const GraspConfig& config)
    : m_scene(scene), m_reach(reach), m_config(config) {
  m_world = std::make_unique<BimanualWorld>(m_scene, WorldMode::Grasp);
  for (int b = 0; b < 2; ++b)
    m_tasks[b] = std::make_unique<ArmReachTask>(*m_world, static_cast<Hand>(b), m_scene, reach);
  m_objectSize = m_scene.bodies[static_cast<std::size_t>(m_scene.findBody("object"))].shape.size;
}

std::array<Eigen::Vector3f, 2> BimanualGrasp::pregraspTargets() const {
  const sim::Pose pose = m_world->world().bodyPose(m_world->objectBody());
  const double thickness = std::get<double>(m_scene.robots.front().params.value("palm_thickness"));
  const float offset = 0.5f * m_objectSize.y() + static_cast<float>(m_config.approachGap + 0.5 * thickness);
  const Eigen::Vector3f side = pose.orientation * Eigen::Vector3f::UnitY();
  return {pose.position + offset * side, pose.position - offset * side};
}

void BimanualGrasp::controlStep(const std::function<void()>& onStep) {
  for (int i = 0; i < m_reach.actionSubsteps; ++i) m_world->world().step();
  if (onStep) onStep();
}

void BimanualGrasp::servo(Hand hand, const Eigen::Vector3f& target) {
  // Damped least squares from the current angles (no target wind-up) on four rows: the palm
  // centre's position, and the vertical component of the palm's normal, which should stay 0 so
  // that the flat palms face each other instead of tilting as the arms lift.
  Eigen::Vector3d error = (target - m_world->palmPosition(hand)).cast<double>();
  if (error.norm() > kMaxServoStep) error *= kMaxServoStep / error.norm();
  const int palm = sim::humanoidLink(static_cast<int>(hand), 4);
  const Eigen::Vector3f normal = m_world->robot().linkPose(palm).orientation * Eigen::Vector3f::UnitY();
  Eigen::Matrix4d J;
  J.topRows<3>() = palmJacobian(*m_world, hand);
  for (int j = 0; j < 4; ++j)
    J(3, j) =
        kNormalWeight * m_world->robot().jointAxis(sim::humanoidLink(static_cast<int>(hand), j)).cross(normal).z();
  Eigen::Vector4d goal;
  goal << error, -kNormalWeight * std::clamp(static_cast<double>(normal.z()), -0.3, 0.3);
  const Eigen::Matrix4d JJt = J * J.transpose() + kDamping * kDamping * Eigen::Matrix4d::Identity();
  const Eigen::Vector4d dq = J.transpose() * JJt.ldlt().solve(goal);
  const ArmAngles q = m_world->angles(hand);
  ArmAngles next{};
  for (std::size_t j = 0; j < 4; ++j) next[j] = q[j] + dq[static_cast<Eigen::Index>(j)];
  m_world->setTargets(hand, next);
}

void BimanualGrasp::setArmCollisions(bool on) {
  const int mask = on ? (sim::collision::kStatic | sim::collision::kObject) : 0;
  for (int link = 0; link < m_world->robot().numJoints(); ++link) m_world->robot().setCollisionMask(link, mask);
}

GraspResult BimanualGrasp::run(const ReachPolicy& left, const ReachPolicy& right, const std::function<void()>& onStep) {
  GraspResult result;
  const ReachPolicy* policies[2] = {&left, &right};
  const auto targets = pregraspTargets();

  // Start pose, the object settled on the table.
  ArmAngles start{};
  for (std::size_t j = 0; j < 4; ++j) start[j] = m_reach.startPoseDeg[j] * std::numbers::pi / 180.0;
  m_world->resetArm(Hand::Left, start);
  m_world->resetArm(Hand::Right, start);
  setArmCollisions(false);
  for (int i = 0; i < 3; ++i) controlStep(onStep);
  const float restHeight = m_world->world().bodyPose(m_world->objectBody()).position.z();

  // Learned reach, both hands at once.
  Eigen::VectorXf observation, action(4);
  bool done[2] = {false, false};
  for (int b = 0; b < 2; ++b) m_tasks[b]->setTarget(targets[static_cast<std::size_t>(b)]);
  for (int step = 0; step < m_config.reachSteps && !(done[0] && done[1]); ++step) {
    for (int b = 0; b < 2; ++b) {
      if (done[b]) continue;
      m_tasks[b]->writeObservation(observation);
      (*policies[b])(observation, action);
      m_tasks[b]->applyAction(action);
    }
    controlStep(onStep);
    for (int b = 0; b < 2; ++b) done[b] = done[b] || m_tasks[b]->distance() < m_reach.tolerance;
  }
  for (int b = 0; b < 2; ++b) result.reachDistance[b] = m_tasks[b]->distance();

  // Scripted correction onto the pre-grasp targets, still without contacts (the pre-grasp targets
  // lie outside the object, so switching contacts on there cannot start inside it).
  for (int step = 0; step < m_config.correctionSteps; ++step) {
    for (int b = 0; b < 2; ++b) servo(static_cast<Hand>(b), targets[static_cast<std::size_t>(b)]);
    controlStep(onStep);
    if (std::max(m_tasks[0]->distance(), m_tasks[1]->distance()) < 0.005) break;
  }
  for (int b = 0; b < 2; ++b) result.correctedDistance[b] = m_tasks[b]->distance();
  if (std::max(result.correctedDistance[0], result.correctedDistance[1]) > 0.02) {
    result.failure = "reach";
    return result;
  }
  setArmCollisions(true);

  // Squeeze: palms aim behind the faces with bounded torque.
  const sim::Pose objectPose = m_world->world().bodyPose(m_world->objectBody());
  const Eigen::Vector3f side = objectPose.orientation * Eigen::Vector3f::UnitY();
  const float inset = static_cast<float>(m_config.approachGap + m_config.squeezeDepth);
  std::array<Eigen::Vector3f, 2> grip = {targets[0] - inset * side, targets[1] + inset * side};
  for (int b = 0; b < 2; ++b) m_world->setArmTorque(static_cast<Hand>(b), m_config.squeezeTorque);
  for (int step = 0; step < 8; ++step) {
    for (int b = 0; b < 2; ++b) servo(static_cast<Hand>(b), grip[static_cast<std::size_t>(b)]);
    controlStep(onStep);
  }

  // Lift slowly, then hold.
  const double dt = m_reach.actionSubsteps * m_world->world().settings().timeStep;
  const int liftSteps = static_cast<int>(std::ceil(m_config.liftHeight / (m_config.liftSpeed * dt)));
  for (int step = 1; step <= liftSteps; ++step) {
    const float rise = static_cast<float>(std::min(m_config.liftHeight, m_config.liftSpeed * dt * step));
    for (int b = 0; b < 2; ++b)
      servo(static_cast<Hand>(b), grip[static_cast<std::size_t>(b)] + Eigen::Vector3f(0, 0, rise));
    controlStep(onStep);
  }
  const float lifted = m_world->world().bodyPose(m_world->objectBody()).position.z() - restHeight;
  if (lifted < m_config.successHeight) {
    result.failure = "lift";
    result.finalRise = lifted;
    return result;
  }
  const int holdSteps = static_cast<int>(std::ceil(m_config.holdTime / dt));
  bool held = true;
  for (int step = 0; step < holdSteps; ++step) {
    for (int b = 0; b < 2; ++b)
      servo(static_cast<Hand>(b),
            grip[static_cast<std::size_t>(b)] + Eigen::Vector3f(0, 0, static_cast<float>(m_config.liftHeight)));
    controlStep(onStep);
    held = held && m_world->world().bodyPose(m_world->objectBody()).position.z() - restHeight >= m_config.successHeight;
  }
  result.finalRise = m_world->world().bodyPose(m_world->objectBody()).position.z() - restHeight;
  result.success = held;
  if (!held) result.failure = "hold";
  return result;
}

}  // namespace dojo::scenes
