// CartPole-v1 as in Gymnasium (gymnasium/envs/classic_control/cartpole.py), after Barto, Sutton &
// Anderson, "Neuronlike adaptive elements that can solve difficult learning control problems" (1983),
// with the equations of motion from Florian, "Correct equations for the dynamics of the cart-pole
// system" (2007).
//
// 1. State (x, ẋ, θ, θ̇) in double; the observation is its float32 copy.
// 2. Force ±force_mag from action 1 / 0; accelerations from the frictionless cart-pole equations.
// 3. Explicit Euler: positions advance with the old velocities, velocities with the accelerations.
//    Arithmetic keeps numpy's operation order; the scenes library is built with -ffp-contract=off so
//    no multiply-add is fused, which keeps results bit-identical to Gymnasium's float64 numpy code.
// 4. Terminated when |x| > x_threshold or |θ| > theta_threshold after the step; reward 1 on every
//    step, the terminating one included. Truncation at max_episode_steps is the pipeline's job.
// 5. Reset: each state element uniform in [−0.05, 0.05).
#include "scenes/cartpole/cartpole_env.h"

#include <cmath>
#include <limits>
#include <memory>

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSnapshotVersion = 1;

// Drawing sizes in metres (Gymnasium's 600 px view of a 4.8 m track: 125 px per metre).
constexpr float kCartWidth = 0.4f, kCartDepth = 0.3f, kCartHeight = 0.24f;
constexpr float kPoleRadius = 0.04f;
constexpr float kTrackThickness = 0.02f;
}  // namespace

CartPoleEnv::CartPoleEnv(const CartPoleConfig& config) : m_config(config) {
  // Bounds are twice the termination thresholds, so terminal observations still lie inside.
  const float inf = std::numeric_limits<float>::infinity();
  Eigen::VectorXf high(4);
  high << static_cast<float>(m_config.xThreshold * 2), inf, static_cast<float>(m_config.thetaThresholdRadians * 2), inf;
  m_observationSpace = core::Space::box(-high, high);
  m_actionSpace = core::Space::discrete(2);
  m_rewardTerms = {{.key = "alive",
                    .label = "Alive",
                    .help = "1 for every step the pole is still up (unitless).",
                    .defaultWeight = 1.0}};
  m_rewardWeights = Eigen::VectorXd::Ones(1);
  setParams(core::paramSetOf(m_config));
}

void CartPoleEnv::setParams(const core::ParamSet& params) {
  // Physics follows the parameters; the thresholds stay as constructed (they fix the spaces).
  const CartPoleConfig fixed = m_config;
  m_config = core::configFrom<CartPoleConfig>(params);
  m_config.thetaThresholdRadians = fixed.thetaThresholdRadians;
  m_config.xThreshold = fixed.xThreshold;
  m_totalMass = m_config.massPole + m_config.massCart;
  m_poleMassLength = m_config.massPole * m_config.length;
}

void CartPoleEnv::writeObservation(Eigen::VectorXf& observation) const {
  observation.resize(4);
  float* o = observation.data();
  o[0] = static_cast<float>(m_state.x);
  o[1] = static_cast<float>(m_state.xDot);
  o[2] = static_cast<float>(m_state.theta);
  o[3] = static_cast<float>(m_state.thetaDot);
}

void CartPoleEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  if (seed) m_rng.reseed(*seed);
  m_state.x = m_rng.uniform(-0.05, 0.05);
  m_state.xDot = m_rng.uniform(-0.05, 0.05);
  m_state.theta = m_rng.uniform(-0.05, 0.05);
  m_state.thetaDot = m_rng.uniform(-0.05, 0.05);
  writeObservation(observation);
}

void CartPoleEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  const CartPoleConfig& c = m_config;
  State& s = m_state;
  // Accelerations of the frictionless cart-pole under the push.
  const double force = action[0] > 0.5f ? c.forceMag : -c.forceMag;
  const double cosTheta = std::cos(s.theta);
  const double sinTheta = std::sin(s.theta);
  const double temp = (force + m_poleMassLength * (s.thetaDot * s.thetaDot) * sinTheta) / m_totalMass;
  const double thetaAcc = (c.gravity * sinTheta - cosTheta * temp) /
                          (c.length * (4.0 / 3.0 - c.massPole * (cosTheta * cosTheta) / m_totalMass));
  const double xAcc = temp - m_poleMassLength * thetaAcc * cosTheta / m_totalMass;

  // Explicit Euler step.
  s.x = s.x + c.tau * s.xDot;
  s.xDot = s.xDot + c.tau * xAcc;
  s.theta = s.theta + c.tau * s.thetaDot;
  s.thetaDot = s.thetaDot + c.tau * thetaAcc;

  // Off the track or fallen over ends the episode; the step still earns its reward.
  out.terminated = s.x < -c.xThreshold || s.x > c.xThreshold || s.theta < -c.thetaThresholdRadians ||
                   s.theta > c.thetaThresholdRadians;
  out.truncated = false;
  out.success = false;
  out.rewardTerms.resize(1);
  out.rewardTerms[0] = 1.0;
  out.reward = m_rewardWeights[0] * out.rewardTerms[0];
  writeObservation(out.observation);
}

std::string CartPoleEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  out.write<double>(m_state.x);
  out.write<double>(m_state.xDot);
  out.write<double>(m_state.theta);
  out.write<double>(m_state.thetaDot);
  core::writeRngState(out, m_rng);
  return out.bytes();
}

void CartPoleEnv::restore(const std::string& snapshot) {
  core::BinaryReader in(snapshot, "cartpole snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("cartpole snapshot version");
  State state;
  state.x = in.read<double>();
  state.xDot = in.read<double>();
  state.theta = in.read<double>();
  state.thetaDot = in.read<double>();
  core::Rng rng;
  core::readRngState(in, rng);
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_state = state;
  m_rng = rng;
}

core::RenderDescription CartPoleEnv::renderDescription() const {
  using Shape = core::BodyVisual::Shape;
  core::RenderDescription description;
  const float trackLength = static_cast<float>(2.0 * m_config.xThreshold) + kCartWidth;
  description.bodies.push_back({.name = "track",
                                .shape = Shape::Box,
                                .size = Eigen::Vector3f(trackLength, 0.1f, kTrackThickness),
                                .color = Eigen::Vector4f(0.15f, 0.15f, 0.15f, 1.0f)});
  description.bodies.push_back({.name = "cart",
                                .shape = Shape::Box,
                                .size = Eigen::Vector3f(kCartWidth, kCartDepth, kCartHeight),
                                .color = Eigen::Vector4f(0.2f, 0.25f, 0.35f, 1.0f)});
  description.bodies.push_back({.name = "pole",
                                .shape = Shape::Capsule,
                                .size = Eigen::Vector3f(kPoleRadius, static_cast<float>(2.0 * m_config.length), 0.0f),
                                .color = Eigen::Vector4f(0.79f, 0.6f, 0.4f, 1.0f)});
  description.cameraTarget = Eigen::Vector3f(0.0f, 0.0f, 0.5f);
  description.cameraDistance = 5.0f;
  return description;
}

void CartPoleEnv::poses(core::PoseSnapshot& out) const {
  // Track top at z = 0; the cart rests on it; the pole hinges on the cart's top face and leans
  // towards +x for positive θ (a rotation about +y).
  out.poses.resize(3);
  const auto x = static_cast<float>(m_state.x);
  const auto theta = static_cast<float>(m_state.theta);
  const auto halfPole = static_cast<float>(m_config.length);
  out.poses[0].position = Eigen::Vector3f(0.0f, 0.0f, -0.5f * kTrackThickness);
  out.poses[0].orientation = Eigen::Quaternionf::Identity();
  out.poses[1].position = Eigen::Vector3f(x, 0.0f, 0.5f * kCartHeight);
  out.poses[1].orientation = Eigen::Quaternionf::Identity();
  out.poses[2].position =
      Eigen::Vector3f(x + halfPole * std::sin(theta), 0.0f, kCartHeight + halfPole * std::cos(theta));
  out.poses[2].orientation = Eigen::Quaternionf(Eigen::AngleAxisf(theta, Eigen::Vector3f::UnitY()));
}

void registerCartPole(core::SceneRegistry& registry) {
  registry.add({.id = "cartpole",
                .displayName = "CartPole",
                .description = "Balance a pole on a cart by pushing it left or right; reproduces Gymnasium's "
                               "CartPole-v1 exactly (dynamics, termination, reward, 500-step limit).",
                .paramSpecs = [] { return core::paramSpecsOf<CartPoleConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  return std::make_unique<CartPoleEnv>(core::configFrom<CartPoleConfig>(params));
                },
                .createBatch = {},
                .defaultAlgorithm = "ppo"});
}

}  // namespace dojo::scenes
