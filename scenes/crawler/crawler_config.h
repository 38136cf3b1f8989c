#pragma once
// The crawler scene's parameters (crawler spec §1.3–1.7, §2, §3.3).

#include <string>

#include "core/params/param_binding.h"

namespace dojo::scenes {

/// Physics timing: ML-Agents' Crawler scene, the seed article's Unity defaults, or the scene file's.
enum class CrawlerTiming {
  MlAgents,  ///< dt 1/75 s, 12 solver iterations, gravity 1.5 × 9.81 m/s²
  Seed,      ///< dt 0.02 s, gravity 9.81 m/s² (the seed's Unity defaults), 12 iterations
  File       ///< the scene file's gravity, time_step and solver_iterations
};

/// Which reward the terms carry: ML-Agents' (speed-and-facing, +1 per target, −1 on a fall, the
/// target respawns) or the seed's (the same plus the per-step encouragement and body-position
/// penalties, +500 at the goal, and the episode ends there).
enum class CrawlerRewardPreset { MlAgents, Seed };

/// The speed factor: ML-Agents' m = (1 − (min(‖v̄ − v_goal‖, v_t)/v_t)²)², or the seed's printed
/// (1 − |v̄|²/v_t)² (which is 1 at standstill; kept for reproducing the text).
enum class CrawlerSpeedTerm { MlAgents, SeedLiteral };

/// When the seed's R_body_pos penalty applies.
enum class CrawlerBodyPos { Always, BodyBelow, BodyContact };

/// How 25 agents share physics: one Bullet world with all of them (no cross-collisions), or a
/// world per agent.
enum class CrawlerWorldMode { Shared, Separate };

/// Parameters of the crawler scene.
struct CrawlerSceneConfig {
  /// Scene file (YAML); empty: resources/scenes/crawler.yaml of this build.
  std::string sceneFile;
  /// Decisions after which an episode is truncated (ML-Agents MaxStep 5000 physics steps / 5), in [1, 100000].
  int maxEpisodeSteps = 1000;
  CrawlerTiming timing = CrawlerTiming::MlAgents;
  /// Physics steps per decision (the action is held between), in [1, 100].
  int decisionPeriod = 5;
  /// Target walking speed v_t, m/s, in [0.1, 50].
  double targetSpeed = 15.0;
  /// Draw v_t uniformly from [0.1, target_speed] per episode (ML-Agents' variable-speed crawler).
  bool randomSpeed = false;
  CrawlerRewardPreset rewardPreset = CrawlerRewardPreset::MlAgents;
  CrawlerSpeedTerm speedTerm = CrawlerSpeedTerm::MlAgents;
  /// Seed reward: the goal trigger's reward, in [0, 1e6].
  double goalReward = 500.0;
  CrawlerBodyPos bodyPos = CrawlerBodyPos::Always;
  /// body_below: the penalty applies while the body centre is below this height, m, in [0, 10].
  double bodyPosHeight = 1.0;
  /// Targets respawn uniformly within this distance of the arena centre, m, in [1, 1000].
  double targetRadius = 40.0;
  /// Shared world: distance between neighbouring arenas on the square grid, m, in [0, 10000].
  double agentSpacing = 20.0;
  CrawlerWorldMode worldMode = CrawlerWorldMode::Shared;

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(sceneFile, {.key = "scene_file",
                        .label = "Scene file",
                        .help = "Scene file (YAML) with the floor, the crawler and the target area; empty for "
                                "the built-in resources/scenes/crawler.yaml.",
                        .group = "Scene",
                        .when = ApplyWhen::Restart});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode limit",
                              .help = "Decisions after which an episode is truncated (ML-Agents: 5000 physics "
                                      "steps = 1000 decisions).",
                              .min = 1,
                              .max = 100000,
                              .unit = "decisions",
                              .group = "Task",
                              .when = ApplyWhen::NextEpisode});
    b.enumField(timing,
                {.key = "timing",
                 .label = "Timing preset",
                 .help = "'mlagents': 75 Hz, gravity 14.715, 12 iterations; 'seed': 50 Hz, gravity 9.81; "
                         "'file': the scene file's physics settings.",
                 .group = "Physics",
                 .when = ApplyWhen::Restart},
                {{"mlagents", CrawlerTiming::MlAgents}, {"seed", CrawlerTiming::Seed}, {"file", CrawlerTiming::File}});
    b.field(decisionPeriod, {.key = "decision_period",
                             .label = "Decision period",
                             .help = "Physics steps per decision; the action's targets and strengths are held.",
                             .min = 1,
                             .max = 100,
                             .unit = "steps",
                             .group = "Physics",
                             .when = ApplyWhen::Restart});
    b.field(targetSpeed, {.key = "target_speed",
                          .label = "Target speed",
                          .help = "Walking speed v_t in m/s the speed term rewards.",
                          .min = 0.1,
                          .max = 50.0,
                          .unit = "m/s",
                          .group = "Reward",
                          .when = ApplyWhen::NextEpisode});
    b.field(randomSpeed, {.key = "random_speed",
                          .label = "Random speed",
                          .help = "Draw v_t uniformly in [0.1, target_speed] per episode.",
                          .group = "Reward",
                          .when = ApplyWhen::NextEpisode});
    b.enumField(rewardPreset,
                {.key = "reward_preset",
                 .label = "Reward preset",
                 .help = "'mlagents': +1 per target touched, the target respawns; 'seed': adds the encourage and "
                         "body_pos penalties (−0.5/MaxStep per physics step each), goal_reward at the goal, which "
                         "ends the episode.",
                 .group = "Reward",
                 .when = ApplyWhen::NextEpisode},
                {{"mlagents", CrawlerRewardPreset::MlAgents}, {"seed", CrawlerRewardPreset::Seed}});
    b.enumField(speedTerm,
                {.key = "speed_term",
                 .label = "Speed term",
                 .help = "'mlagents': (1 − (min(‖v̄ − v_goal‖, v_t)/v_t)²)²; 'seed_literal': the article's printed "
                         "(1 − |v̄|²/v_t)².",
                 .group = "Reward",
                 .when = ApplyWhen::NextEpisode},
                {{"mlagents", CrawlerSpeedTerm::MlAgents}, {"seed_literal", CrawlerSpeedTerm::SeedLiteral}});
    b.field(goalReward, {.key = "goal_reward",
                         .label = "Goal reward",
                         .help = "Seed preset: the goal trigger's reward R_trig (the article: +500).",
                         .min = 0.0,
                         .max = 1e6,
                         .group = "Reward",
                         .when = ApplyWhen::NextEpisode});
    b.enumField(bodyPos,
                {.key = "body_pos",
                 .label = "Body-position penalty",
                 .help = "Seed preset: when R_body_pos applies: 'always', 'body_below' body_pos_height, or "
                         "'body_contact' (the body touches the floor).",
                 .group = "Reward",
                 .when = ApplyWhen::NextEpisode},
                {{"always", CrawlerBodyPos::Always},
                 {"body_below", CrawlerBodyPos::BodyBelow},
                 {"body_contact", CrawlerBodyPos::BodyContact}});
    b.field(bodyPosHeight, {.key = "body_pos_height",
                            .label = "Body-position height",
                            .help = "body_below: the penalty applies while the body centre is below this height.",
                            .min = 0.0,
                            .max = 10.0,
                            .unit = "m",
                            .group = "Reward",
                            .when = ApplyWhen::NextEpisode});
    b.field(targetRadius, {.key = "target_radius",
                           .label = "Target radius",
                           .help = "Targets (1 m cubes) respawn uniformly within this distance of the arena centre.",
                           .min = 1.0,
                           .max = 1000.0,
                           .unit = "m",
                           .group = "Task",
                           .when = ApplyWhen::NextEpisode});
    b.field(agentSpacing, {.key = "agent_spacing",
                           .label = "Arena spacing",
                           .help = "Shared world: distance in m between neighbouring arenas (agents never collide "
                                   "with each other, so this only spreads them out for viewing).",
                           .min = 0.0,
                           .max = 10000.0,
                           .unit = "m",
                           .group = "Agents",
                           .when = ApplyWhen::Restart});
    b.enumField(worldMode,
                {.key = "world_mode",
                 .label = "World per agent",
                 .help = "'shared': all agents in one Bullet world, collisions filtered; 'separate': a world "
                         "per agent (bench_crawler compares them).",
                 .group = "Agents",
                 .when = ApplyWhen::Restart},
                {{"shared", CrawlerWorldMode::Shared}, {"separate", CrawlerWorldMode::Separate}});
  }
};

}  // namespace dojo::scenes
