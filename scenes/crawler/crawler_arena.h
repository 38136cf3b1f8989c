#pragma once
// CrawlerArena: N crawlers in one Bullet world over one floor, each with its own target, random
// stream and episode, none touching another. The single-agent env is an arena of one.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/base/binary_io.h"
#include "core/base/render_description.h"
#include "core/base/rng.h"
#include "core/env/reward_term.h"
#include "core/sim/crawler_robot.h"
#include "core/sim/scene_file.h"
#include "core/sim/world.h"
#include "scenes/crawler/crawler_config.h"

namespace dojo::scenes {

/// Observation size: 32 task values + 9 parts × 14 pose values (crawler spec §1.5).
inline constexpr int kCrawlerObservationSize = 158;
/// Action size: 4 × (lift, yaw) + 4 knees + 8 strengths.
inline constexpr int kCrawlerActionSize = 20;
/// The 9 observed parts: body, then leg0 upper, leg0 lower, …, leg3 lower.
inline constexpr int kCrawlerParts = 9;

/// Reward term order: vel_look, encourage, body_pos, goal, fall.
enum CrawlerTerm { kVelLook = 0, kEncourage, kBodyPos, kGoal, kFall, kCrawlerTermCount };
/// The scene's reward term specs, in CrawlerTerm order.
std::vector<core::RewardTermSpec> crawlerRewardTerms();

/// What one agent's decision produced.
struct CrawlerStepOutcome {
  /// Unweighted reward terms summed over the decision's physics steps.
  std::array<double, kCrawlerTermCount> terms{};
  /// The episode ended in a terminal state (a fall, or the goal with the seed preset).
  bool terminated = false;
  /// The target was touched during the decision.
  bool goal = false;
};

/// The world and every agent's task state; all agents advance together.
class CrawlerArena {
 public:
  /// Builds `numAgents` ≥ 1 crawlers from the scene file's first robot (builder `crawler`), the
  /// floor (the body named `floor`, a plane) and the `target_area` marker; throws InputError
  /// naming the file when something is missing.
  CrawlerArena(const sim::SceneDescription& scene, const CrawlerSceneConfig& config, int numAgents);

  int numAgents() const { return static_cast<int>(m_agents.size()); }
  const CrawlerSceneConfig& config() const { return m_config; }
  /// Takes new parameters for episodes that start from now on (timing and layout stay).
  void setConfig(const CrawlerSceneConfig& config);

  /// Re-seeds agent i's stream (when given) and starts its episode: start pose with random yaw,
  /// joints straight, target respawned, v_t drawn.
  void resetAgent(int agent, const std::uint64_t* seed);
  /// Sets every agent's targets and strengths from its action column (20 × N, clamped to [−1, 1]),
  /// runs decision_period physics steps and fills one outcome per agent.
  void step(const Eigen::MatrixXf& actions, std::vector<CrawlerStepOutcome>& outcomes);
  /// Agent i's observation (158 values, layout in the scene README).
  void observe(int agent, Eigen::Ref<Eigen::VectorXf> out) const;

  /// The world and an agent's robot (tests, benchmarks).
  sim::World& world() { return *m_world; }
  const sim::World& world() const { return *m_world; }
  sim::MultiBodyRobot& robot(int agent) { return m_world->robot(agent); }
  /// Agent i's target centre, arena origin and v_t.
  const Eigen::Vector3f& target(int agent) const { return m_agents[static_cast<std::size_t>(agent)].target; }
  const Eigen::Vector3f& origin(int agent) const { return m_agents[static_cast<std::size_t>(agent)].origin; }
  double targetSpeed(int agent) const { return m_agents[static_cast<std::size_t>(agent)].speed; }
  /// The drive's position gain in use (K·dt/(D + K·dt) at the world's time step).
  double positionGain() const { return m_world->robot(0).spec().positionGain; }

  /// Every dynamic quantity (world, targets, speeds, strengths, random streams).
  void save(core::BinaryWriter& out) const;
  void load(core::BinaryReader& in);

  /// The floor, every agent's parts (or the first `drawn` agents') and targets; poses likewise.
  core::RenderDescription renderDescription(int drawn) const;
  void poses(int drawn, std::vector<core::Pose>& out) const;

 private:
  struct Agent {
    Eigen::Vector3f origin = Eigen::Vector3f::Zero();
    Eigen::Vector3f target = Eigen::Vector3f::Zero();
    double speed = 15.0;
    std::array<double, 2 * sim::kCrawlerLegs> strength{};
    core::Rng rng;
    bool done = false;
  };
  void respawnTarget(Agent& agent);
  bool touchesTarget(int agent) const;
  void accumulate(int agent, CrawlerStepOutcome& out);

  CrawlerSceneConfig m_config;
  sim::CrawlerConfig m_robotConfig;
  std::unique_ptr<sim::World> m_world;
  int m_floor = -1;
  float m_floorHeight = 0.0f;
  sim::Pose m_startPose;
  Eigen::Vector3f m_targetCentre = Eigen::Vector3f::Zero();
  std::vector<Agent> m_agents;
  // Scratch buffers, sized once.
  std::vector<std::vector<std::uint8_t>> m_touching;
  mutable std::vector<Eigen::Vector3f> m_linear, m_angular;
};

/// The scene file a config names (empty: the build's resources/scenes/crawler.yaml), loaded.
sim::SceneDescription loadCrawlerScene(const std::string& sceneFile);

}  // namespace dojo::scenes
