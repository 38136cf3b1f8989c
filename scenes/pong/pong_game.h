#pragma once
// The rules of the Pong-like game: court, paddles, ball, CPU opponent and score, one 60 Hz frame at a time.

#include <cstdint>

#include "core/base/rng.h"

namespace dojo::scenes {

/// Fixed geometry of the 210 × 160 court in pixels (rows y down, columns x right; spans are [first, end)).
struct PongGeometry {
  static constexpr int kHeight = 210, kWidth = 160;
  /// Court rows between the walls: the top wall is rows 24–33, the bottom wall rows 194–209.
  static constexpr int kTopWallFirst = 24, kCourtTop = 34, kCourtBottom = 194;
  /// Paddles are 4 × 16; the CPU's occupies columns 16–19, the player's 140–143.
  static constexpr int kPaddleWidth = 4, kPaddleHeight = 16, kCpuX = 16, kPlayerX = 140;
  /// Paddle tops are kept within [24, 190].
  static constexpr int kPaddleMinY = 24, kPaddleMaxY = 190;
  /// The ball is 2 × 4 and is served from (78, 115).
  static constexpr int kBallWidth = 2, kBallHeight = 4, kServeX = 78, kServeY = 115;
  /// A point is scored when the ball's left column passes these.
  static constexpr int kPlayerScoresBelowX = 4, kCpuScoresAboveX = 156;
};

/// The tunable rules (PongConfig carries them as parameters).
struct PongRules {
  /// Frames between a point (or the start) and the serve, ≥ 0.
  int serveDelay = 60;
  /// CPU paddle speed in px/frame, ≥ 0.
  int cpuSpeed = 2;
  /// The CPU does not move on every this-many-th frame (0: it never pauses), ≥ 0.
  int cpuSkipEvery = 8;
  /// Player paddle filter: speed += acceleration · (target − speed), in (0, 1].
  double paddleAcceleration = 0.3;
  /// Player paddle target speed while a direction is held, px/frame, > 0.
  double paddleTopSpeed = 5.75;
  /// A player hit with FIRE held or the paddle near top speed adds 1 px/frame to the ball's |vx|.
  bool fireBoost = true;
  /// The largest |vx| a boost may reach, px/frame, ≥ 1.
  int ballMaxSpeed = 3;
  /// The game ends when either side has this many points, ≥ 1.
  int pointsToWin = 21;
};

/// Everything that changes during a game.
struct PongState {
  /// Top row of the player's paddle (px, fractional) and its velocity (px/frame, positive downwards).
  double playerY = 0.0, playerSpeed = 0.0;
  /// Top row of the CPU's paddle (px).
  int cpuY = 0;
  /// Ball top-left corner (px) and velocity (px/frame); meaningful while ballInPlay.
  int ballX = 0, ballY = 0, ballVx = 0, ballVy = 0;
  bool ballInPlay = false;
  /// Frames left before the next serve, and that serve's horizontal direction (−1 left, +1 right).
  int serveTimer = 0, serveDirection = -1;
  int playerScore = 0, cpuScore = 0;
  /// Frames since the game started.
  std::int64_t frame = 0;
};

/// The six actions of ALE's minimal Pong set; RIGHT moves the paddle up, LEFT down.
enum class PongAction { Noop = 0, Fire = 1, Right = 2, Left = 3, RightFire = 4, LeftFire = 5 };

/// What one frame did.
struct PongFrameEvents {
  bool playerPoint = false, cpuPoint = false;
  /// Either side reached points_to_win.
  bool gameOver = false;
};

/// One game of Pong-like: rules, state and the random stream of the serves.
class PongGame {
 public:
  explicit PongGame(const PongRules& rules = {}) : m_rules(rules) {}

  /// A new game: 0:0, paddles centred on the serve point, the first serve after serve_delay frames
  /// in a random direction.
  void reset(core::Rng& rng);
  /// Advances one frame with the player's action.
  PongFrameEvents step(PongAction action, core::Rng& rng);

  /// The rule set in use; setRules() applies from the next frame.
  const PongRules& rules() const { return m_rules; }
  void setRules(const PongRules& rules) { m_rules = rules; }
  /// The state; setState() overwrites it (tests, scripted positions).
  const PongState& state() const { return m_state; }
  void setState(const PongState& state) { m_state = state; }

  /// Row of the player's paddle top as drawn (playerY rounded).
  int playerTop() const;
  /// Vertical speed after a hit at the ball's top row `ballY` on a paddle whose top is `paddleTop`:
  /// the paddle's five sections from top to bottom give −2, −1, 0, +1, +2.
  static int hitVy(int ballY, int paddleTop);

 private:
  void movePlayer(PongAction action);
  void moveCpu();
  PongFrameEvents moveBall(PongAction action, core::Rng& rng);
  void serve(core::Rng& rng);
  void concede(bool playerScored);

  PongRules m_rules;
  PongState m_state;
};

}  // namespace dojo::scenes
