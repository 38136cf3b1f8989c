// Pong-like (scenes/pong): the rules on hand-set states (serve, wall and paddle bounces, hit angles,
// boost, CPU speed and pauses, player paddle filter, scoring, game end at 21), the rendered frame's
// pixels, and the default DeepMind pipeline end to end (a NOOP agent loses 0:21 in about 730–760 steps).
#include <gtest/gtest.h>

#include <set>

#include "core/env/env_factory.h"
#include "core/env/grayscale_env.h"
#include "scenes/pong/pong_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {
using G = PongGeometry;

// A game mid-rally: ball in play at (x, y) with velocity (vx, vy), paddles where given.
PongState rally(int x, int y, int vx, int vy, double playerY = 100.0, int cpuY = 100) {
  PongState s;
  s.ballInPlay = true;
  s.ballX = x;
  s.ballY = y;
  s.ballVx = vx;
  s.ballVy = vy;
  s.playerY = playerY;
  s.cpuY = cpuY;
  s.frame = 1;
  return s;
}

TEST(PongGame, ServesAfterSixtyFramesFromTheCentreTowardsTheSideThatConceded) {
  PongGame game;
  core::Rng rng(3);
  game.reset(rng);
  const int direction = game.state().serveDirection;
  for (int frame = 1; frame < 60; ++frame) {
    game.step(PongAction::Noop, rng);
    ASSERT_FALSE(game.state().ballInPlay) << frame;
  }
  game.step(PongAction::Noop, rng);
  ASSERT_TRUE(game.state().ballInPlay);
  EXPECT_EQ(game.state().ballX, G::kServeX);
  EXPECT_EQ(game.state().ballY, G::kServeY);
  EXPECT_EQ(game.state().ballVx, direction);
  EXPECT_EQ(std::abs(game.state().ballVy), 1);

  // After the player's point the CPU conceded, so the serve goes left; after the CPU's, right.
  game.setState(rally(4, 100, -1, 0, 24.0, 24));
  const PongFrameEvents events = game.step(PongAction::Noop, rng);
  EXPECT_TRUE(events.playerPoint);
  EXPECT_EQ(game.state().serveDirection, -1);
  EXPECT_EQ(game.state().serveTimer, 60);
  game.setState(rally(156, 100, 1, 0, 24.0, 24));
  EXPECT_TRUE(game.step(PongAction::Noop, rng).cpuPoint);
  EXPECT_EQ(game.state().serveDirection, 1);
}

TEST(PongGame, FirstServeDirectionAndServeAnglesDependOnTheSeed) {
  std::set<int> directions, angles;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    PongGame game;
    core::Rng rng(seed);
    game.reset(rng);
    for (int i = 0; i < 60; ++i) game.step(PongAction::Noop, rng);
    directions.insert(game.state().ballVx);
    angles.insert(game.state().ballVy);
  }
  EXPECT_EQ(directions, (std::set<int>{-1, 1}));
  EXPECT_EQ(angles, (std::set<int>{-1, 1}));
}

TEST(PongGame, WallsReflectTheBall) {
  PongGame game;
  core::Rng rng(1);
  // Top: y 35 − 2 = 33 lies above the court's first row 34, so it reflects to 35 and vy flips.
  game.setState(rally(70, 35, 1, -2));
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().ballY, 35);
  EXPECT_EQ(game.state().ballVy, 2);
  // Bottom: the ball's last row may be 193; 189 + 2 = 191 would reach 194, so it reflects to 189.
  game.setState(rally(70, 189, 1, 2));
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().ballY, 189);
  EXPECT_EQ(game.state().ballVy, -2);
}

TEST(PongGame, PaddleSectionsSetTheBounceAngle) {
  // The ball's centre row relative to the paddle top, in fifths of 16 rows: −2, −1, 0, +1, +2.
  const int top = 100;
  EXPECT_EQ(PongGame::hitVy(top - 3, top), -2);  // centre at −1: above the paddle's top edge
  EXPECT_EQ(PongGame::hitVy(top - 2, top), -2);  // centre 0
  EXPECT_EQ(PongGame::hitVy(top + 2, top), -1);  // centre 4 → section 1
  EXPECT_EQ(PongGame::hitVy(top + 5, top), 0);   // centre 7 → section 2
  EXPECT_EQ(PongGame::hitVy(top + 8, top), 1);   // centre 10 → section 3
  EXPECT_EQ(PongGame::hitVy(top + 11, top), 2);  // centre 13 → section 4
  EXPECT_EQ(PongGame::hitVy(top + 15, top), 2);  // centre 17: below the bottom edge

  // A hit on the player's paddle: the ball stops in front of it, vx flips, vy from the section.
  PongGame game;
  game.setRules({.fireBoost = false});
  core::Rng rng(1);
  game.setState(rally(138, 100 + 11, 1, 0, 100.0));
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().ballX, G::kPlayerX - G::kBallWidth);
  EXPECT_EQ(game.state().ballVx, -1);
  EXPECT_EQ(game.state().ballVy, 2);
  // The CPU's paddle: same rule, the ball leaves at column 20 going right.
  game.setState(rally(20, 100 - 2, -1, 1, 100.0, 100));
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().ballX, G::kCpuX + G::kPaddleWidth);
  EXPECT_EQ(game.state().ballVx, 1);
  EXPECT_EQ(game.state().ballVy, -2);
  // A ball level with no paddle row passes.
  game.setState(rally(138, 60, 1, 0, 150.0));
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().ballX, 139);
  EXPECT_EQ(game.state().ballVx, 1);
}

TEST(PongGame, FireOrTopSpeedHitsSpeedTheBallUpToItsLimit) {
  PongGame game;
  core::Rng rng(1);
  game.setState(rally(138, 105, 1, 0, 100.0));
  game.step(PongAction::Fire, rng);
  EXPECT_EQ(game.state().ballVx, -2);
  // Already at the limit (3): stays 3.
  game.setState(rally(138, 105, 3, 0, 100.0));
  game.step(PongAction::LeftFire, rng);
  EXPECT_EQ(game.state().ballVx, -3);
  // Without FIRE, slow paddle: no boost.
  game.setState(rally(138, 105, 1, 0, 100.0));
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().ballVx, -1);
}

TEST(PongGame, CpuMovesTwoPixelsAFrameAndRestsEveryEighthFrame) {
  PongGame game;
  core::Rng rng(1);
  // Ball far below the CPU paddle, moving right (away) and horizontally.
  PongState s = rally(80, 180, 1, 0, 100.0, 40);
  s.frame = 0;
  game.setState(s);
  std::vector<int> moves;
  int previous = game.state().cpuY;
  for (int frame = 0; frame < 16; ++frame) {
    game.step(PongAction::Noop, rng);
    moves.push_back(game.state().cpuY - previous);
    previous = game.state().cpuY;
  }
  const std::vector<int> expected = {2, 2, 2, 2, 2, 2, 2, 0, 2, 2, 2, 2, 2, 2, 2, 0};
  EXPECT_EQ(moves, expected);  // 1.75 px/frame on average
  // Close to the target it moves only the remaining gap: ball centre 182 − paddle centre (cpuY + 8).
  s = rally(80, 180, 1, 0, 100.0, 173);
  game.setState(s);
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().cpuY, 174);
  // With the ball out of play it stays put.
  s.ballInPlay = false;
  s.serveTimer = 30;
  s.cpuY = 40;
  game.setState(s);
  game.step(PongAction::Noop, rng);
  EXPECT_EQ(game.state().cpuY, 40);
}

TEST(PongGame, PlayerPaddleFollowsTheFilterAndSweepsInAboutThirtyThreeFrames) {
  PongGame game;
  core::Rng rng(1);
  PongState s;
  s.playerY = G::kPaddleMaxY;
  game.setState(s);
  // speed += 0.3 (−5.75 − speed): −1.725, then −2.9325.
  game.step(PongAction::Right, rng);
  EXPECT_DOUBLE_EQ(game.state().playerSpeed, -1.725);
  EXPECT_DOUBLE_EQ(game.state().playerY, 190.0 - 1.725);
  game.step(PongAction::RightFire, rng);
  EXPECT_DOUBLE_EQ(game.state().playerSpeed, -1.725 + 0.3 * (-5.75 + 1.725));
  int frames = 2;
  while (game.state().playerY > G::kPaddleMinY) {
    game.step(PongAction::Right, rng);
    ++frames;
  }
  EXPECT_GE(frames, 30);
  EXPECT_LE(frames, 36);
  EXPECT_EQ(game.state().playerY, G::kPaddleMinY);
  // Down (LEFT) moves it back; NOOP lets it coast to rest.
  game.step(PongAction::Left, rng);
  EXPECT_GT(game.state().playerSpeed, -5.75);
  for (int i = 0; i < 60; ++i) game.step(PongAction::Noop, rng);
  EXPECT_NEAR(game.state().playerSpeed, 0.0, 1e-6);
}

TEST(PongGame, ScoringRecentresTheCpuAndTheGameEndsAtTwentyOne) {
  PongGame game;
  core::Rng rng(1);
  PongState s = rally(4, 100, -1, 0, 24.0, 30);
  s.playerScore = 20;
  s.cpuScore = 7;
  game.setState(s);
  const PongFrameEvents win = game.step(PongAction::Noop, rng);
  EXPECT_TRUE(win.playerPoint);
  EXPECT_TRUE(win.gameOver);
  EXPECT_EQ(game.state().playerScore, 21);
  EXPECT_EQ(game.state().cpuY, G::kServeY + 2 - 8);
  EXPECT_FALSE(game.state().ballInPlay);
  // 20:20 and the CPU scores: game over the other way; 19 points do not end it.
  s = rally(156, 100, 1, 0, 24.0, 30);
  s.playerScore = 19;
  s.cpuScore = 19;
  game.setState(s);
  EXPECT_FALSE(game.step(PongAction::Noop, rng).gameOver);
  s.cpuScore = 20;
  game.setState(s);
  const PongFrameEvents loss = game.step(PongAction::Noop, rng);
  EXPECT_TRUE(loss.cpuPoint);
  EXPECT_TRUE(loss.gameOver);
}

TEST(PongEnv, RewardTermsAndSuccessFollowTheScore) {
  PongEnv env;
  env.resetFrame(1);
  PongState s = rally(4, 100, -1, 0, 24.0, 24);
  s.playerScore = 20;
  env.setState(s);
  core::StepResult result;
  env.stepFrame(Eigen::VectorXf::Zero(1), result);
  EXPECT_EQ(result.rewardTerms, Eigen::Vector2d(1.0, 0.0));
  EXPECT_DOUBLE_EQ(result.reward, 1.0);
  EXPECT_TRUE(result.terminated);
  EXPECT_TRUE(result.success);
  s = rally(156, 100, 1, 0, 24.0, 24);
  env.setState(s);
  env.stepFrame(Eigen::VectorXf::Zero(1), result);
  EXPECT_EQ(result.rewardTerms, Eigen::Vector2d(0.0, 1.0));
  EXPECT_DOUBLE_EQ(result.reward, -1.0);
  EXPECT_FALSE(result.terminated);
}

// The RGB bytes of pixel (x, y) of a 210 × 160 frame.
std::array<std::uint8_t, 3> pixel(const std::uint8_t* frame, int x, int y) {
  const std::uint8_t* p = frame + (static_cast<std::size_t>(y) * G::kWidth + static_cast<std::size_t>(x)) * 3;
  return {p[0], p[1], p[2]};
}

TEST(PongEnv, FrameShowsCourtPaddlesBallAndScores) {
  PongEnv env;
  EXPECT_EQ(env.observationSpace().shape, (std::vector<int>{3, 210, 160}));
  env.resetFrame(1);
  PongState s = rally(70, 120, 1, 1, 60.0, 150);
  s.playerScore = 12;
  s.cpuScore = 3;
  env.setState(s);
  const std::uint8_t* f = env.frame();
  EXPECT_EQ(pixel(f, 70, 100), PongColors::kBackground);
  EXPECT_EQ(pixel(f, 0, 24), PongColors::kWall);
  EXPECT_EQ(pixel(f, 159, 33), PongColors::kWall);
  EXPECT_EQ(pixel(f, 5, 34), PongColors::kBackground);
  EXPECT_EQ(pixel(f, 80, 194), PongColors::kWall);
  EXPECT_EQ(pixel(f, 80, 209), PongColors::kWall);
  EXPECT_EQ(pixel(f, 140, 60), PongColors::kPlayer);
  EXPECT_EQ(pixel(f, 143, 75), PongColors::kPlayer);
  EXPECT_EQ(pixel(f, 143, 76), PongColors::kBackground);
  EXPECT_EQ(pixel(f, 144, 60), PongColors::kBackground);
  EXPECT_EQ(pixel(f, 16, 150), PongColors::kCpu);
  EXPECT_EQ(pixel(f, 19, 165), PongColors::kCpu);
  EXPECT_EQ(pixel(f, 70, 120), PongColors::kBall);
  EXPECT_EQ(pixel(f, 71, 123), PongColors::kBall);
  EXPECT_EQ(pixel(f, 72, 120), PongColors::kBackground);
  // Scores on rows 1–20: the CPU's "3" top bar at column 36, the player's "12": "2" at 116, "1" at 100.
  EXPECT_EQ(pixel(f, 36, 1), PongColors::kCpu);
  EXPECT_EQ(pixel(f, 116, 1), PongColors::kPlayer);
  EXPECT_EQ(pixel(f, 104, 1), PongColors::kPlayer);  // the "1"'s middle column
  EXPECT_EQ(pixel(f, 100, 1), PongColors::kBackground);
  EXPECT_EQ(pixel(f, 36, 21), PongColors::kBackground);
  // A paddle partly behind the top wall is clipped to the court.
  s.playerY = 24.0;
  env.setState(s);
  f = env.frame();
  EXPECT_EQ(pixel(f, 141, 30), PongColors::kWall);
  EXPECT_EQ(pixel(f, 141, 34), PongColors::kPlayer);
  // No ball between points.
  s.ballInPlay = false;
  env.setState(s);
  EXPECT_EQ(pixel(env.frame(), 70, 120), PongColors::kBackground);
}

TEST(PongEnv, GreyLevelsAreTheSpecsValues) {
  // Background 87, paddles about 147, ball 236 (gym study spec §2.3).
  core::GrayscaleEnv gray(std::make_unique<PongEnv>());
  gray.resetFrame(1);
  auto& pong = static_cast<PongEnv&>(gray.inner());
  pong.setState(rally(70, 120, 1, 1, 60.0, 150));
  const std::uint8_t* f = gray.frame();
  auto at = [&](int x, int y) { return f[static_cast<std::size_t>(y) * G::kWidth + static_cast<std::size_t>(x)]; };
  EXPECT_EQ(at(70, 100), 87);
  EXPECT_EQ(at(141, 65), 147);
  EXPECT_EQ(at(17, 155), 148);
  EXPECT_EQ(at(70, 121), 236);
}

TEST(PongPipeline, DefaultsAreTheDeepMindObservationAndANoopAgentLosesZeroToTwentyOne) {
  const auto& entry = core::testing::catalog().scenes.find("pong", {}, "scene");
  auto env = core::makeEnv(entry, core::ParamSet(entry.paramSpecs()));
  EXPECT_EQ(env->observationSpace().shape, (std::vector<int>{4, 84, 84}));
  EXPECT_EQ(env->actionSpace().describe(), "Discrete(6)");
  Eigen::VectorXf obs;
  core::StepResult result;
  env->reset(7, obs);
  double episodeReturn = 0.0, cpuPoints = 0.0;
  int steps = 0;
  do {
    env->step(Eigen::VectorXf::Zero(1), result);
    episodeReturn += result.reward;
    cpuPoints += result.rewardTerms[1];
    ++steps;
    ASSERT_TRUE(env->observationSpace().contains(result.observation));
  } while (!result.terminated && !result.truncated && steps < 5000);
  // Spec §2.4: "never hits the ball: 0:21 in ≈730–760 steps" (21 × (60 + 79) frames / 4 ≈ 730).
  EXPECT_TRUE(result.terminated);
  EXPECT_DOUBLE_EQ(episodeReturn, -21.0);
  EXPECT_DOUBLE_EQ(cpuPoints, 21.0);
  EXPECT_GE(steps, 700);
  EXPECT_LE(steps, 800);
  EXPECT_FALSE(result.success);
}

TEST(PongPipeline, RawFramesWithNeutralPreprocessing) {
  const auto& entry = core::testing::catalog().scenes.find("pong", {}, "scene");
  core::ParamSet params(entry.paramSpecs());
  for (const char* key : {"noop_max", "screen_size"}) params.set(key, 0LL);
  for (const char* key : {"frame_skip", "frame_stack"}) params.set(key, 1LL);
  for (const char* key : {"grayscale", "clip_reward_sign"}) params.set(key, false);
  auto env = core::makeEnv(entry, params);
  EXPECT_EQ(env->observationSpace().shape, (std::vector<int>{3, 210, 160}));
  Eigen::VectorXf obs;
  env->reset(1, obs);
  // Plane 0 (red), pixel (70, 100): the background's 144.
  EXPECT_EQ(obs[100 * 160 + 70], 144.0f);
  EXPECT_EQ(obs[210 * 160 + 100 * 160 + 70], 72.0f);
}

}  // namespace
}  // namespace dojo::scenes
