#pragma once
// Pong: a Pong-like, ALE-free game rendered to 210 × 160 RGB frames, with the DeepMind preprocessing by default.

#include <vector>

#include "core/base/rng.h"
#include "core/env/pixel_env.h"
#include "core/env/pixel_preprocessing.h"
#include "core/env/scene_registry.h"
#include "core/params/param_binding.h"
#include "scenes/pong/pong_game.h"
#include "scenes/pong/pong_renderer.h"

namespace dojo::scenes {

/// Pong's parameters: the game's rules, the episode limit and the pixel preprocessing (DeepMind's by default).
struct PongConfig {
  /// The rules (serve delay, CPU speed and pauses, paddle filter, boost, points to win).
  PongRules rules;
  /// Agent steps after which the pipeline truncates an episode (0: no limit), in [0, 1e7]. 27,000 steps of
  /// 4 frames are ALE's 108,000-frame cap.
  int maxEpisodeSteps = 27000;
  /// The wrappers the pipeline puts on the frames: DeepMind's (the v4 protocol: no sticky actions), except
  /// that reward sign clipping is off. With the default weights every agent step's reward already is −1, 0
  /// or +1 (two points never fall within one step: a serve waits 60 frames), so clipping would change
  /// nothing, while off it keeps reward = Σ weight · term for re-weighted runs.
  core::PixelPreprocessing pixels = defaultPreprocessing();

  /// DeepMind's preprocessing without the sign clipping.
  static core::PixelPreprocessing defaultPreprocessing() {
    core::PixelPreprocessing p = core::PixelPreprocessing::deepMind();
    p.clipRewardSign = false;
    return p;
  }

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(rules.serveDelay, {.key = "serve_delay",
                               .label = "Serve delay",
                               .help = "Frames between a point and the next serve.",
                               .min = 0,
                               .max = 1000,
                               .unit = "frames",
                               .group = "Game",
                               .when = ApplyWhen::NextEpisode});
    b.field(rules.cpuSpeed, {.key = "cpu_speed",
                             .label = "CPU speed",
                             .help = "Pixels per frame the CPU paddle moves towards the ball.",
                             .min = 0,
                             .max = 20,
                             .unit = "px/frame",
                             .group = "Game",
                             .when = ApplyWhen::NextEpisode});
    b.field(rules.cpuSkipEvery, {.key = "cpu_skip_every",
                                 .label = "CPU pause period",
                                 .help = "The CPU paddle rests on every this-many-th frame (0: it never rests).",
                                 .min = 0,
                                 .max = 1000,
                                 .unit = "frames",
                                 .group = "Game",
                                 .when = ApplyWhen::NextEpisode});
    b.field(rules.paddleAcceleration,
            {.key = "paddle_acceleration",
             .label = "Paddle response",
             .help = "Fraction of the gap to the target speed the player's paddle closes each frame.",
             .min = 0.01,
             .max = 1.0,
             .group = "Game",
             .when = ApplyWhen::NextEpisode});
    b.field(rules.paddleTopSpeed, {.key = "paddle_top_speed",
                                   .label = "Paddle top speed",
                                   .help = "Speed in pixels per frame the player's paddle approaches while moving.",
                                   .min = 0.1,
                                   .max = 50.0,
                                   .unit = "px/frame",
                                   .group = "Game",
                                   .when = ApplyWhen::NextEpisode});
    b.field(rules.fireBoost,
            {.key = "fire_boost",
             .label = "Fire boost",
             .help = "A player hit with FIRE held or at top paddle speed makes the ball 1 px/frame faster.",
             .group = "Game",
             .when = ApplyWhen::NextEpisode});
    b.field(rules.ballMaxSpeed, {.key = "ball_max_speed",
                                 .label = "Ball top speed",
                                 .help = "Largest horizontal ball speed a boost can reach.",
                                 .min = 1,
                                 .max = 4,
                                 .unit = "px/frame",
                                 .group = "Game",
                                 .when = ApplyWhen::NextEpisode});
    b.field(rules.pointsToWin, {.key = "points_to_win",
                                .label = "Points to win",
                                .help = "The game ends when either side has this many points.",
                                .min = 1,
                                .max = 99,
                                .group = "Game",
                                .when = ApplyWhen::NextEpisode});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode limit",
                              .help = "Agent steps after which an episode is truncated (0: no limit).",
                              .min = 0,
                              .max = 1e7,
                              .unit = "steps",
                              .group = "Task",
                              .when = ApplyWhen::NextEpisode});
    pixels.describe(b);
  }
};

/// The game as a pixel scene: observation the 210 × 160 RGB frame (Box {3, 210, 160} in [0, 255]; the
/// pipeline's preprocessing turns it into {4, 84, 84} by default), action Discrete(6) in ALE's minimal set
/// (NOOP, FIRE, RIGHT = up, LEFT = down, RIGHTFIRE, LEFTFIRE), one step one 60 Hz frame. Reward terms
/// `player_point` (weight +1) and `cpu_point` (weight −1); success is winning the game.
class PongEnv final : public core::PixelEnv {
 public:
  explicit PongEnv(const PongConfig& config = {});

  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }
  bool definesSuccess() const override { return true; }

  /// A new game (the serve stream re-seeded when a seed is given).
  void resetFrame(std::optional<std::uint64_t> seed) override;
  /// One frame with the action's index (rounded, clamped to 0..5).
  void stepFrame(const Eigen::VectorXf& action, core::StepResult& out) override;
  /// The current frame, drawn on first request after a change.
  const std::uint8_t* frame() override;
  /// Picks up the game rules (used from the next frame; the pipeline calls it between episodes).
  void setParams(const core::ParamSet& params) override;

  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Court, walls, paddles and ball in metres (1 px = 1 cm), standing in the x–z plane facing −y.
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;

  /// The game.
  const PongGame& game() const { return m_game; }
  /// Overwrites the game's state (tests, scripted positions); the next frame() shows it.
  void setState(const PongState& state) {
    m_game.setState(state);
    m_frameStale = true;
  }

 private:
  PongGame m_game;
  PongRenderer m_renderer;
  std::vector<std::uint8_t> m_frame;
  bool m_frameStale = true;
  core::Rng m_rng;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;
};

/// Adds `pong` to the scene registry.
void registerPong(core::SceneRegistry& registry);

}  // namespace dojo::scenes
