// One hand's reaching task, after the thesis (Chapter 3) and Zdechovan (2012).
//
// 1. Observation (31 by default): the 4 joint angles rescaled linearly from their limits to
//    [−1, 1], then target x, y and z, each coded by 9 Gaussian neurons whose centres spread evenly
//    over the hand's reach area (the <hand>_reach_area marker), σ = one spacing.
// 2. Action: 4 values clipped to [−1, 1], times max_delta (10°), added to the motor targets, which
//    stay within the joint limits.
// 3. Reward term `reach`: r(d) = f(d)²·sgn f(d), f(d) = 1 − 2d/d_max, d = palm-centre-to-target
//    distance after the step, d_max = 0.65 m.
// 4. Terminated when d < tolerance; the time limit (30 steps) truncates.
// 5. Reset: the arm jumps to its start pose (plus uniform noise) at rest; the target is one of the
//    set's markers, or uniform in the sample area.
#include "scenes/bimanual_reach/arm_reach_task.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/input_error.h"

namespace dojo::scenes {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

const char* handPrefix(Hand hand) { return hand == Hand::Left ? "left_" : "right_"; }
}  // namespace

double reachReward(double distance, double dMax) {
  const double f = 1.0 - 2.0 * distance / dMax;
  return f * f * (f > 0.0 ? 1.0 : f < 0.0 ? -1.0 : 0.0);
}

void populationCode(double x, double low, double high, int n, double width, float* out) {
  const double spacing = (high - low) / (n - 1);
  const double sigma = width * spacing;
  for (int i = 0; i < n; ++i) {
    const double z = (x - (low + i * spacing)) / sigma;
    out[i] = static_cast<float>(std::exp(-0.5 * z * z));
  }
}

ArmReachTask::ArmReachTask(BimanualWorld& world, Hand hand, const sim::SceneDescription& scene,
                           const BimanualReachConfig& config)
    : m_world(world), m_hand(hand), m_config(config), m_neurons(config.neuronsPerAxis) {
  // The hand's markers: its target set, the coding range and the sampling box.
  const std::string prefix = handPrefix(hand);
  for (const sim::SceneMarker* marker : scene.markersWithPrefix(prefix + "target_"))
    if (marker->kind == sim::SceneMarker::Kind::Point) m_targetSet.push_back(marker->position);
  if (m_targetSet.empty())
    throw core::InputError({.file = scene.file, .key = "markers"},
                           "the scene needs at least one point marker '" + prefix + "target_<n>'");
  const sim::SceneMarker& code = scene.requireMarker(prefix + "reach_area", sim::SceneMarker::Kind::Area);
  m_codeLow = code.position - 0.5f * code.size;
  m_codeHigh = code.position + 0.5f * code.size;
  if ((code.size.array() <= 0.0f).any())
    throw core::InputError({.file = scene.file, .line = code.line, .key = "markers." + code.name},
                           "the reach area needs a positive size on every axis");
  const sim::SceneMarker& sample = scene.requireMarker(prefix + "sample_area", sim::SceneMarker::Kind::Area);
  m_sampleLow = sample.position - 0.5f * sample.size;
  m_sampleHigh = sample.position + 0.5f * sample.size;
  m_target = m_targetSet.front();
  setConfig(config);
}

core::Space ArmReachTask::observationSpace() const {
  Eigen::VectorXf low = Eigen::VectorXf::Zero(observationSize());
  Eigen::VectorXf high = Eigen::VectorXf::Ones(observationSize());
  low.head(4).setConstant(-1.0f);
  return core::Space::box(low, high);
}

core::Space ArmReachTask::actionSpace() {
  return core::Space::box(-Eigen::VectorXf::Ones(4), Eigen::VectorXf::Ones(4));
}

void ArmReachTask::setConfig(const BimanualReachConfig& config) {
  // Everything but the neuron count (it fixes the observation size).
  if (config.startPoseDeg.size() != 4)
    throw core::InputError({.key = "start_pose"}, "expected four angles (pitch, roll, yaw, elbow) in degrees");
  m_config = config;
  m_config.neuronsPerAxis = m_neurons;
}

void ArmReachTask::reset(core::Rng& rng, Eigen::VectorXf& observation) {
  // Target first, then the start pose with its noise (fixed draw order keeps streams aligned).
  if (m_config.targetMode == TargetMode::Set) {
    m_target = m_targetSet[static_cast<std::size_t>(rng.integer(m_targetSet.size()))];
  } else {
    for (int k = 0; k < 3; ++k) m_target[k] = static_cast<float>(rng.uniform(m_sampleLow[k], m_sampleHigh[k]));
  }
  ArmAngles start{};
  for (std::size_t j = 0; j < 4; ++j)
    start[j] = (m_config.startPoseDeg[j] + rng.uniform(-m_config.startNoiseDeg, m_config.startNoiseDeg)) * kDeg;
  m_world.resetArm(m_hand, start);
  writeObservation(observation);
}

void ArmReachTask::applyAction(const Eigen::VectorXf& action) {
  ArmAngles targets = m_world.targets(m_hand);
  for (std::size_t j = 0; j < 4; ++j) {
    const double a = std::clamp(static_cast<double>(action[static_cast<Eigen::Index>(j)]), -1.0, 1.0);
    targets[j] += (std::isfinite(a) ? a : 0.0) * m_config.maxDeltaDeg * kDeg;
  }
  m_world.setTargets(m_hand, targets);
}

double ArmReachTask::distance() const { return static_cast<double>((m_world.palmPosition(m_hand) - m_target).norm()); }

bool ArmReachTask::evaluate(Eigen::VectorXf& observation, double& reward) {
  const double d = distance();
  reward = reachReward(d, m_config.dMax);
  writeObservation(observation);
  return d < m_config.tolerance;
}

void ArmReachTask::writeObservation(Eigen::VectorXf& observation) const {
  // Rescaled joint angles, then three population codes.
  observation.resize(observationSize());
  const ArmAngles q = m_world.angles(m_hand);
  const ArmAngles& lo = m_world.lowerLimits();
  const ArmAngles& hi = m_world.upperLimits();
  for (std::size_t j = 0; j < 4; ++j)
    observation[static_cast<Eigen::Index>(j)] =
        static_cast<float>(std::clamp(2.0 * (q[j] - lo[j]) / (hi[j] - lo[j]) - 1.0, -1.0, 1.0));
  for (int k = 0; k < 3; ++k)
    populationCode(m_target[k], m_codeLow[k], m_codeHigh[k], m_neurons, m_config.tuningWidth,
                   observation.data() + 4 + k * m_neurons);
}

void ArmReachTask::save(core::BinaryWriter& out) const {
  for (int k = 0; k < 3; ++k) out.write<float>(m_target[k]);
}

void ArmReachTask::load(core::BinaryReader& in) {
  Eigen::Vector3f target;
  for (int k = 0; k < 3; ++k) target[k] = in.read<float>();
  if (!target.allFinite()) in.corrupt("reach target");
  m_target = target;
}

}  // namespace dojo::scenes
