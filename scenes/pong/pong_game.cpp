// The Pong-like rules of the gym study spec (§2.2), after the RAM-level reverse engineerings of JAXAtari
// (jax_pong.py) and OCAtari (ram/pong.py); not checked against ALE pixels.
//
// 1. Per frame, in order: the player's paddle, the CPU's paddle, the ball (walls, paddles, scoring), the
//    frame counter.
// 2. Player paddle: target speed −top_speed (RIGHT, up), +top_speed (LEFT, down) or 0; speed += a·(target −
//    speed); the top row stays within [24, 190].
// 3. CPU paddle: while the ball is in play it moves up to cpu_speed px towards centring itself on the ball,
//    pausing on every cpu_skip_every-th frame; after each point it is re-centred on the serve point.
// 4. Serve serve_delay frames after a point, from (78, 115): vx = ±1 towards the side that conceded (the
//    first serve of a game random), vy = ±1 at random.
// 5. Walls reflect the ball (vy flips). A paddle is hit when the ball's leading edge crosses its front
//    face during the frame while their rows overlap: vx flips, vy comes from the hit section; a player
//    hit with FIRE held or near top paddle speed adds 1 to |vx| (up to ball_max_speed).
// 6. The ball's left column below 4 is the player's point, above 156 the CPU's; the game ends at
//    points_to_win.
#include "scenes/pong/pong_game.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace dojo::scenes {
namespace {
using G = PongGeometry;
// The paddle counts as "at top speed" for the boost from this fraction of the top speed on.
constexpr double kTopSpeedFraction = 0.9;

bool rowsOverlap(int aTop, int aHeight, int bTop, int bHeight) {
  return aTop < bTop + bHeight && bTop < aTop + aHeight;
}
int centredPaddleTop() { return G::kServeY + G::kBallHeight / 2 - G::kPaddleHeight / 2; }
}  // namespace

void PongGame::reset(core::Rng& rng) {
  m_state = PongState{};
  m_state.playerY = centredPaddleTop();
  m_state.cpuY = centredPaddleTop();
  m_state.serveTimer = m_rules.serveDelay;
  m_state.serveDirection = rng.integer(2) == 0 ? -1 : 1;
}

int PongGame::playerTop() const { return static_cast<int>(std::lround(m_state.playerY)); }

int PongGame::hitVy(int ballY, int paddleTop) {
  // The ball's centre row relative to the paddle's top, in fifths of the paddle.
  const int relative = ballY + G::kBallHeight / 2 - paddleTop;
  const int section = std::clamp(static_cast<int>(std::floor(relative * 5.0 / G::kPaddleHeight)), 0, 4);
  return section - 2;
}

PongFrameEvents PongGame::step(PongAction action, core::Rng& rng) {
  movePlayer(action);
  moveCpu();
  const PongFrameEvents events = moveBall(action, rng);
  ++m_state.frame;
  return events;
}

void PongGame::movePlayer(PongAction action) {
  // A first-order filter towards the held direction's speed, like ALE's potentiometer emulation.
  double target = 0.0;
  if (action == PongAction::Right || action == PongAction::RightFire) target = -m_rules.paddleTopSpeed;
  if (action == PongAction::Left || action == PongAction::LeftFire) target = m_rules.paddleTopSpeed;
  m_state.playerSpeed += m_rules.paddleAcceleration * (target - m_state.playerSpeed);
  m_state.playerY = std::clamp(m_state.playerY + m_state.playerSpeed, static_cast<double>(G::kPaddleMinY),
                               static_cast<double>(G::kPaddleMaxY));
}

void PongGame::moveCpu() {
  // Chase the ball's centre while it is in play, resting every cpu_skip_every-th frame.
  if (!m_state.ballInPlay) return;
  if (m_rules.cpuSkipEvery > 0 && m_state.frame % m_rules.cpuSkipEvery == m_rules.cpuSkipEvery - 1) return;
  const int difference = (m_state.ballY + G::kBallHeight / 2) - (m_state.cpuY + G::kPaddleHeight / 2);
  m_state.cpuY = std::clamp(m_state.cpuY + std::clamp(difference, -m_rules.cpuSpeed, m_rules.cpuSpeed), G::kPaddleMinY,
                            G::kPaddleMaxY);
}

void PongGame::serve(core::Rng& rng) {
  m_state.ballInPlay = true;
  m_state.ballX = G::kServeX;
  m_state.ballY = G::kServeY;
  m_state.ballVx = m_state.serveDirection;
  m_state.ballVy = rng.integer(2) == 0 ? -1 : 1;
}

void PongGame::concede(bool playerScored) {
  // The ball leaves play; the next serve goes towards the side that conceded.
  (playerScored ? m_state.playerScore : m_state.cpuScore) += 1;
  m_state.ballInPlay = false;
  m_state.serveTimer = m_rules.serveDelay;
  m_state.serveDirection = playerScored ? -1 : 1;
  m_state.cpuY = centredPaddleTop();
}

PongFrameEvents PongGame::moveBall(PongAction action, core::Rng& rng) {
  PongFrameEvents events;
  PongState& s = m_state;
  // Between points: count down to the serve (the ball appears on the serving frame).
  if (!s.ballInPlay) {
    if (s.serveTimer > 0) --s.serveTimer;
    if (s.serveTimer == 0) serve(rng);
    return events;
  }

  int x = s.ballX + s.ballVx;
  int y = s.ballY + s.ballVy;
  // The walls reflect the ball.
  if (y < G::kCourtTop) {
    y = 2 * G::kCourtTop - y;
    s.ballVy = -s.ballVy;
  } else if (y + G::kBallHeight > G::kCourtBottom) {
    y = 2 * (G::kCourtBottom - G::kBallHeight) - y;
    s.ballVy = -s.ballVy;
  }

  // The player's paddle: the ball's right edge crosses its front face (column 140) this frame.
  const int playerTop = this->playerTop();
  if (s.ballVx > 0 && s.ballX + G::kBallWidth <= G::kPlayerX && x + G::kBallWidth > G::kPlayerX &&
      rowsOverlap(y, G::kBallHeight, playerTop, G::kPaddleHeight)) {
    const bool fire = action == PongAction::Fire || action == PongAction::RightFire || action == PongAction::LeftFire;
    const bool fast = std::abs(s.playerSpeed) >= kTopSpeedFraction * m_rules.paddleTopSpeed;
    int speed = std::abs(s.ballVx);
    if (m_rules.fireBoost && (fire || fast)) speed = std::min(speed + 1, std::max(m_rules.ballMaxSpeed, 1));
    x = G::kPlayerX - G::kBallWidth;
    s.ballVx = -speed;
    s.ballVy = hitVy(y, playerTop);
  }
  // The CPU's paddle: the ball's left edge crosses its front face (column 20) this frame.
  const int cpuFront = G::kCpuX + G::kPaddleWidth;
  if (s.ballVx < 0 && s.ballX >= cpuFront && x < cpuFront && rowsOverlap(y, G::kBallHeight, s.cpuY, G::kPaddleHeight)) {
    x = cpuFront;
    s.ballVx = std::abs(s.ballVx);
    s.ballVy = hitVy(y, s.cpuY);
  }
  s.ballX = x;
  s.ballY = y;

  // Past a paddle and out of the court: a point.
  if (x < G::kPlayerScoresBelowX || x > G::kCpuScoresAboveX) {
    events.playerPoint = x < G::kPlayerScoresBelowX;
    events.cpuPoint = !events.playerPoint;
    concede(events.playerPoint);
    events.gameOver = s.playerScore >= m_rules.pointsToWin || s.cpuScore >= m_rules.pointsToWin;
  }
  return events;
}

}  // namespace dojo::scenes
