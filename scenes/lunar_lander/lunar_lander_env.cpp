// LunarLander-v3 as in Gymnasium (gymnasium/envs/box2d/lunar_lander.py @3f0476a8), after Oleg
// Klimov's original; the world is built by lunar_lander_world.cpp, the arithmetic is in
// lunar_lander_dynamics.cpp.
//
// 1. Reset: 12 terrain heights uniform in [0, H/2); heights 3…7 become H/4; smooth_y[i] =
//    0.33·(h[i−1] + h[i] + h[i+1]) with h[−1] = h[11]. Then the push (Fx, Fy), each uniform in
//    [−1000, 1000); then, with wind, the wind and torque indices, integers in [−9999, 9998]. A fresh
//    world is built and the no-op first step runs; its observation is returned (reward dropped).
// 2. Step: wind (force, then torque; both indices advance) while no leg touches the ground; two
//    dispersion draws uniform in [−1, 1)/30, engine or not; main engine impulse, then side engine
//    impulse; world step; the state from Box2D's floats in double, the observation its float32 copy.
// 3. Reward in double: shaping difference (0 on the reset step), −0.3·m, −0.03·s. A hull contact or
//    |s₀| ≥ 1 terminates with −100; a sleeping lander terminates with +100 (checked last, so it wins).
// 4. Random draws come from RoboDojo's Rng (as cartpole's), in Gymnasium's order, so the stream
//    is not numpy's: seeds give other terrains than Gymnasium's, with the same distribution.
#include "scenes/lunar_lander/lunar_lander_env.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSnapshotVersion = 1;
}  // namespace

LunarLanderEnv::LunarLanderEnv(const LunarLanderConfig& config) : m_config(config) {
  // Gymnasium v3's observation bounds.
  const float pi2 = static_cast<float>(2 * std::numbers::pi);
  Eigen::VectorXf low(8), high(8);
  low << -2.5f, -2.5f, -10.0f, -10.0f, -pi2, -10.0f, 0.0f, 0.0f;
  high << 2.5f, 2.5f, 10.0f, 10.0f, pi2, 10.0f, 1.0f, 1.0f;
  m_observationSpace = core::Space::box(low, high);
  m_actionSpace = m_config.continuous ? core::Space::box(Eigen::VectorXf::Constant(2, -1.0f), Eigen::VectorXf::Ones(2))
                                      : core::Space::discrete(4);
  m_rewardTerms = {
      {.key = "shaping",
       .label = "Shaping",
       .help = "Change of the shaping potential −100·distance −100·speed −100·|angle| +10 per leg on the ground.",
       .defaultWeight = 1.0},
      {.key = "main_engine",
       .label = "Main engine",
       .help = "Fuel of the main engine: −0.3 per step at full throttle.",
       .defaultWeight = 1.0},
      {.key = "side_engine",
       .label = "Side engine",
       .help = "Fuel of the side engines: −0.03 per step at full throttle.",
       .defaultWeight = 1.0},
      {.key = "crash",
       .label = "Crash",
       .help = "−100 on the step the hull touches the ground or the lander leaves the screen (replaces the others).",
       .defaultWeight = 1.0},
      {.key = "rest",
       .label = "Rest",
       .help = "+100 on the step the lander comes to rest (replaces the others).",
       .defaultWeight = 1.0},
  };
  m_rewardWeights = Eigen::VectorXd::Ones(kTermCount);
  m_scratch.rewardTerms = Eigen::VectorXd::Zero(kTermCount);
  m_scratch.observation = Eigen::VectorXf::Zero(8);
  // An episode is at most max_episode_steps long under the pipeline; reserve it so steps never allocate.
  m_actions.reserve(static_cast<std::size_t>(std::max(m_config.maxEpisodeSteps, 1000)) + 1);
  setParams(core::paramSetOf(m_config));
}

void LunarLanderEnv::setParams(const core::ParamSet& params) {
  const bool continuous = m_config.continuous;
  m_config = core::configFrom<LunarLanderConfig>(params);
  m_config.continuous = continuous;
}

void LunarLanderEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  if (seed) m_rng.reseed(*seed);
  m_episodeStart = m_rng.state();
  m_physics = {.gravity = m_config.gravity,
               .enableWind = m_config.enableWind,
               .windPower = m_config.windPower,
               .turbulencePower = m_config.turbulencePower};
  m_actions.clear();
  m_episodeStarted = true;
  startEpisode(m_scratch);
  observation = m_scratch.observation;
}

void LunarLanderEnv::startEpisode(core::StepResult& first) {
  using namespace lunar;
  // 1. Terrain: 12 heights, the pad flattened, smoothed by 0.33 (h[−1] is h[11]).
  std::array<double, kChunks + 1> height{};
  for (double& h : height) h = m_rng.uniform(0.0, kH / 2);
  m_terrain = smoothTerrain(height);
  // 2. The push, 3. the wind indices.
  LanderWorldSetup setup{.gravity = m_physics.gravity, .smoothY = m_terrain};
  setup.forceX = m_rng.uniform(-kInitialRandom, kInitialRandom);
  setup.forceY = m_rng.uniform(-kInitialRandom, kInitialRandom);
  if (m_physics.enableWind) {
    m_windIndex = -9999.0 + static_cast<double>(m_rng.integer(19998));
    m_torqueIndex = -9999.0 + static_cast<double>(m_rng.integer(19998));
  }
  m_world.build(setup);
  m_previousShaping.reset();
  // 4. The no-op first step.
  advance(0.0f, 0.0f, first);
}

void LunarLanderEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  const float a0 = action[0];
  const float a1 = m_config.continuous ? action[1] : 0.0f;
  if (m_actions.size() == m_actions.capacity()) m_actions.reserve(2 * m_actions.capacity());
  m_actions.push_back({a0, a1});
  advance(a0, a1, out);
}

void LunarLanderEnv::advance(float a0, float a1, core::StepResult& out) {
  using namespace lunar;
  // 1. Wind and turbulence while airborne.
  if (m_physics.enableWind && !(m_world.legContact(0) || m_world.legContact(1))) {
    m_world.applyForceToLander(windShape(m_windIndex) * m_physics.windPower, 0.0);
    m_windIndex += 1;
    m_world.applyTorqueToLander(windShape(m_torqueIndex) * m_physics.turbulencePower);
    m_torqueIndex += 1;
  }
  // 2. Throttles and the dispersion, drawn every step.
  const Throttle throttle =
      m_config.continuous ? continuousThrottle(a0, a1) : discreteThrottle(static_cast<int>(std::lround(a0)));
  const LanderBodyState before = m_world.lander();
  std::array<double, 2> dispersion{};
  for (double& d : dispersion) d = m_rng.uniform(-1.0, +1.0) / kScale;
  // 3. Engines.
  if (throttle.main > 0.0) {
    const EngineImpulse i = mainEngineImpulse(before.x, before.y, before.angle, dispersion, throttle.main);
    m_world.applyImpulseToLander(i.ix, i.iy, i.px, i.py);
  }
  if (throttle.side > 0.0) {
    const EngineImpulse i =
        sideEngineImpulse(before.x, before.y, before.angle, dispersion, throttle.sideDirection, throttle.side);
    m_world.applyImpulseToLander(i.ix, i.iy, i.px, i.py);
  }
  m_lastThrottle = throttle;
  // 4. World step and the state.
  m_world.step();
  m_state = stateVector(m_world.lander(), m_world.legContact(0), m_world.legContact(1));
  out.observation.resize(8);
  for (int k = 0; k < 8; ++k) out.observation[k] = static_cast<float>(m_state[static_cast<std::size_t>(k)]);

  // 5. Reward terms: the shaping difference and fuel, replaced by crash or rest when terminating.
  const double shape = shaping(m_state);
  out.rewardTerms.setZero(kTermCount);
  out.rewardTerms[kShaping] = m_previousShaping ? shape - *m_previousShaping : 0.0;
  m_previousShaping = shape;
  out.rewardTerms[kMainEngine] = -(throttle.main * 0.30);
  out.rewardTerms[kSideEngine] = -(throttle.side * 0.03);
  out.terminated = false;
  if (m_world.hullContact() || std::abs(m_state[0]) >= 1.0) {
    out.terminated = true;
    out.rewardTerms.setZero();
    out.rewardTerms[kCrash] = -100.0;
  }
  if (!m_world.landerAwake()) {
    out.terminated = true;
    out.rewardTerms.setZero();
    out.rewardTerms[kRest] = +100.0;
  }
  out.truncated = false;
  out.success = false;
  out.reward = weightedReward(out.rewardTerms);
}

std::string LunarLanderEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  core::writeRngState(out, m_rng);
  out.write<std::uint8_t>(m_episodeStarted ? 1 : 0);
  if (m_episodeStarted) {
    core::Rng start;
    start.setState(m_episodeStart);
    core::writeRngState(out, start);
    out.write<double>(m_physics.gravity);
    out.write<std::uint8_t>(m_physics.enableWind ? 1 : 0);
    out.write<double>(m_physics.windPower);
    out.write<double>(m_physics.turbulencePower);
    out.writeVector(m_actions);
  }
  return out.bytes();
}

void LunarLanderEnv::restore(const std::string& snapshot) {
  core::BinaryReader in(snapshot, "lunar_lander snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("lunar_lander snapshot version");
  core::Rng current;
  core::readRngState(in, current);
  const auto started = in.read<std::uint8_t>();
  if (started > 1) in.corrupt("episode flag");
  if (started == 0) {
    if (!in.atEnd()) in.corrupt("trailing bytes");
    m_rng = current;
    m_episodeStarted = false;
    return;
  }
  core::Rng start;
  core::readRngState(in, start);
  EpisodePhysics physics;
  physics.gravity = in.read<double>();
  const auto wind = in.read<std::uint8_t>();
  if (wind > 1) in.corrupt("wind flag");
  physics.enableWind = wind == 1;
  physics.windPower = in.read<double>();
  physics.turbulencePower = in.read<double>();
  std::vector<std::array<float, 2>> actions = in.readVector<std::array<float, 2>>();
  actions.reserve(m_actions.capacity());
  if (!in.atEnd()) in.corrupt("trailing bytes");
  if (!(physics.gravity < 0.0 && physics.gravity > -12.0)) in.corrupt("gravity");

  // Rebuild the episode from its start and replay its actions.
  m_rng = start;
  m_episodeStart = start.state();
  m_physics = physics;
  m_episodeStarted = true;
  startEpisode(m_scratch);
  for (const auto& a : actions) advance(a[0], a[1], m_scratch);
  m_actions = std::move(actions);
  if (m_rng.state().words != current.state().words) in.corrupt("replayed stream does not match");
}

void registerLunarLander(core::SceneRegistry& registry) {
  registry.add({.id = "lunar_lander",
                .displayName = "Lunar Lander",
                .description = "Land a two-legged craft on the pad with a main and two side engines; Gymnasium "
                               "LunarLander-v3 (discrete or continuous, optional wind) on Box2D 2.4.1, "
                               "statistically equivalent to Gymnasium's (not bit-exact).",
                .paramSpecs = [] { return core::paramSpecsOf<LunarLanderConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  return std::make_unique<LunarLanderEnv>(core::configFrom<LunarLanderConfig>(params));
                },
                .createBatch = {},
                .defaultAlgorithm = "ppo"});
}

}  // namespace dojo::scenes
