// Pendulum-v1 as in Gymnasium (gymnasium/envs/classic_control/pendulum.py).
//
// 1. State (θ, θ̇) in double; observation (cos θ, sin θ, θ̇) as float32.
// 2. The torque u is the action clipped to ±max_torque.
// 3. The cost uses the state before the step: angle_normalize(θ)² + 0.1·θ̇² + 0.001·u², reported as
//    three unweighted terms whose reference weights (−1, −0.1, −0.001) give reward = −cost.
// 4. Semi-implicit Euler: θ̇' = clip(θ̇ + (3g/(2l)·sin θ + 3/(m l²)·u)·dt, ±max_speed), θ' = θ + θ̇'·dt.
//    numpy's operation order is kept and multiply-adds are not fused (-ffp-contract=off).
// 5. Never terminates; the 200-step limit is the pipeline's TimeLimit.
// 6. Reset: θ uniform in [−π, π), θ̇ uniform in [−1, 1).
#include "scenes/pendulum/pendulum_env.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSnapshotVersion = 1;

// Drawing sizes in metres: Gymnasium draws the rod 0.2 wide per metre of length.
constexpr float kRodRadius = 0.1f;
constexpr float kPivotRadius = 0.06f;
// The pivot sits high enough that the hanging rod clears the ground plane at z = 0.
constexpr float kPivotHeightAboveLength = 0.2f;
}  // namespace

double angleNormalize(double x) {
  // Python's float modulo: fmod, shifted into the divisor's sign; an exact zero stays +0.
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double mod = std::fmod(x + std::numbers::pi, kTwoPi);
  if (mod != 0.0) {
    if (mod < 0.0) mod += kTwoPi;
  } else {
    mod = 0.0;
  }
  return mod - std::numbers::pi;
}

PendulumEnv::PendulumEnv(const PendulumConfig& config) : m_config(config) {
  // Spaces from the limits, as Gymnasium builds them (float32 bounds).
  Eigen::VectorXf high(3);
  high << 1.0f, 1.0f, static_cast<float>(m_config.maxSpeed);
  m_observationSpace = core::Space::box(-high, high);
  m_actionSpace = core::Space::box(Eigen::VectorXf::Constant(1, static_cast<float>(-m_config.maxTorque)),
                                   Eigen::VectorXf::Constant(1, static_cast<float>(m_config.maxTorque)));
  m_rewardTerms = {
      {.key = "angle",
       .label = "Angle",
       .help = "Squared angle from upright, normalized to [−π, π), in rad².",
       .defaultWeight = -1.0},
      {.key = "velocity", .label = "Velocity", .help = "Squared angular velocity in (rad/s)².", .defaultWeight = -0.1},
      {.key = "torque",
       .label = "Torque",
       .help = "Squared applied (clipped) torque in (N·m)².",
       .defaultWeight = -0.001},
  };
  m_rewardWeights.resize(3);
  m_rewardWeights << -1.0, -0.1, -0.001;
  setParams(core::paramSetOf(m_config));
}

void PendulumEnv::setParams(const core::ParamSet& params) {
  // Physics follows the parameters; the limits stay as constructed (they fix the spaces).
  const PendulumConfig fixed = m_config;
  m_config = core::configFrom<PendulumConfig>(params);
  m_config.maxSpeed = fixed.maxSpeed;
  m_config.maxTorque = fixed.maxTorque;
}

void PendulumEnv::writeObservation(Eigen::VectorXf& observation) const {
  observation.resize(3);
  observation << static_cast<float>(std::cos(m_state.theta)), static_cast<float>(std::sin(m_state.theta)),
      static_cast<float>(m_state.thetaDot);
}

void PendulumEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  if (seed) m_rng.reseed(*seed);
  m_state.theta = m_rng.uniform(-std::numbers::pi, std::numbers::pi);
  m_state.thetaDot = m_rng.uniform(-1.0, 1.0);
  writeObservation(observation);
}

void PendulumEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  const PendulumConfig& c = m_config;
  const double th = m_state.theta;
  const double thdot = m_state.thetaDot;
  const double u = std::clamp(static_cast<double>(action[0]), -c.maxTorque, c.maxTorque);

  // Cost terms of the state the action is applied in.
  const double normalized = angleNormalize(th);
  out.rewardTerms.resize(3);
  out.rewardTerms[0] = normalized * normalized;
  out.rewardTerms[1] = thdot * thdot;
  out.rewardTerms[2] = u * u;
  out.reward = m_rewardWeights[0] * out.rewardTerms[0] + m_rewardWeights[1] * out.rewardTerms[1] +
               m_rewardWeights[2] * out.rewardTerms[2];

  // Velocity first (clipped), then the angle with the new velocity.
  double newThdot = thdot + (3 * c.g / (2 * c.l) * std::sin(th) + 3.0 / (c.m * (c.l * c.l)) * u) * c.dt;
  newThdot = std::clamp(newThdot, -c.maxSpeed, c.maxSpeed);
  m_state.theta = th + newThdot * c.dt;
  m_state.thetaDot = newThdot;

  out.terminated = false;
  out.truncated = false;
  out.success = false;
  writeObservation(out.observation);
}

std::string PendulumEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  out.write<double>(m_state.theta);
  out.write<double>(m_state.thetaDot);
  core::writeRngState(out, m_rng);
  return out.bytes();
}

void PendulumEnv::restore(const std::string& snapshot) {
  core::BinaryReader in(snapshot, "pendulum snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("pendulum snapshot version");
  State state;
  state.theta = in.read<double>();
  state.thetaDot = in.read<double>();
  core::Rng rng;
  core::readRngState(in, rng);
  if (!in.atEnd()) in.corrupt("trailing bytes");
  m_state = state;
  m_rng = rng;
}

core::RenderDescription PendulumEnv::renderDescription() const {
  using Shape = core::BodyVisual::Shape;
  core::RenderDescription description;
  description.bodies.push_back({.name = "pivot",
                                .shape = Shape::Sphere,
                                .size = Eigen::Vector3f(kPivotRadius, kPivotRadius, kPivotRadius),
                                .color = Eigen::Vector4f(0.1f, 0.1f, 0.1f, 1.0f)});
  description.bodies.push_back({.name = "rod",
                                .shape = Shape::Capsule,
                                .size = Eigen::Vector3f(kRodRadius, static_cast<float>(m_config.l), 0.0f),
                                .color = Eigen::Vector4f(0.8f, 0.3f, 0.3f, 1.0f)});
  const auto pivotHeight = static_cast<float>(m_config.l) + kPivotHeightAboveLength;
  description.cameraTarget = Eigen::Vector3f(0.0f, 0.0f, pivotHeight);
  description.cameraDistance = 4.0f * static_cast<float>(m_config.l);
  return description;
}

void PendulumEnv::poses(core::PoseSnapshot& out) const {
  // θ = 0 points the rod straight up; counter-clockwise seen from −y is a rotation about −y,
  // which takes the rod's local z to (−sin θ, 0, cos θ).
  out.poses.resize(2);
  const auto length = static_cast<float>(m_config.l);
  const Eigen::Vector3f pivot(0.0f, 0.0f, length + kPivotHeightAboveLength);
  const auto theta = static_cast<float>(m_state.theta);
  out.poses[0].position = pivot;
  out.poses[0].orientation = Eigen::Quaternionf::Identity();
  out.poses[1].position = pivot + 0.5f * length * Eigen::Vector3f(-std::sin(theta), 0.0f, std::cos(theta));
  out.poses[1].orientation = Eigen::Quaternionf(Eigen::AngleAxisf(-theta, Eigen::Vector3f::UnitY()));
}

void registerPendulum(core::SceneRegistry& registry) {
  registry.add({.id = "pendulum",
                .displayName = "Pendulum",
                .description = "Swing a torque-limited pendulum up and hold it upright; reproduces Gymnasium's "
                               "Pendulum-v1 exactly (dynamics, cost, 200-step limit).",
                .paramSpecs = [] { return core::paramSpecsOf<PendulumConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  return std::make_unique<PendulumEnv>(core::configFrom<PendulumConfig>(params));
                },
                .createBatch = {},
                .defaultAlgorithm = "sac"});
}

}  // namespace dojo::scenes
