// Frame layout (gym study spec §2.2): background (144, 72, 17); white walls on rows 24–33 and 194–209;
// scores on rows 1–20, the CPU's (orange) at column 36 and the player's (green) at column 116, in a blocky
// 3 × 5 font of 4-pixel cells; paddles 4 × 16 at columns 16 (CPU) and 140 (player); the ball 2 × 4.
#include "scenes/pong/pong_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace dojo::scenes {
namespace {
using G = PongGeometry;
using Rgb = std::array<std::uint8_t, 3>;

// Digits 0–9 as five rows of three cells (bit 2 is the left cell).
constexpr std::array<std::array<std::uint8_t, 5>, 10> kDigits{{
    {7, 5, 5, 5, 7},
    {2, 6, 2, 2, 7},
    {7, 1, 7, 4, 7},
    {7, 1, 7, 1, 7},
    {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7},
    {7, 1, 1, 1, 1},
    {7, 5, 7, 5, 7},
    {7, 5, 7, 1, 7},
}};
constexpr int kCell = 4, kScoreTop = 1, kDigitAdvance = 16;
constexpr int kCpuScoreX = 36, kPlayerScoreX = 116;

// Fills the rectangle [x0, x1) × [y0, y1), clipped to the frame.
void fillRect(std::uint8_t* frame, int x0, int y0, int x1, int y1, const Rgb& color) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, G::kWidth);
  y1 = std::min(y1, G::kHeight);
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* p = frame + (static_cast<std::size_t>(y) * G::kWidth + static_cast<std::size_t>(x0)) * 3;
    for (int x = x0; x < x1; ++x, p += 3) std::memcpy(p, color.data(), 3);
  }
}

void drawDigit(std::uint8_t* frame, int digit, int left, const Rgb& color) {
  for (int row = 0; row < 5; ++row)
    for (int column = 0; column < 3; ++column)
      if (kDigits[static_cast<std::size_t>(digit)][static_cast<std::size_t>(row)] & (4 >> column)) {
        const int x = left + column * kCell, y = kScoreTop + row * kCell;
        fillRect(frame, x, y, x + kCell, y + kCell, color);
      }
}

// A score's units digit starts at `left`; a tens digit, when there is one, one advance before it.
void drawScore(std::uint8_t* frame, int score, int left, const Rgb& color) {
  score = std::clamp(score, 0, 99);
  if (score >= 10) drawDigit(frame, score / 10, left - kDigitAdvance, color);
  drawDigit(frame, score % 10, left, color);
}
}  // namespace

PongRenderer::PongRenderer() : m_static(kFrameBytes) {}

void PongRenderer::drawStatic(int playerScore, int cpuScore) {
  std::uint8_t* f = m_static.data();
  fillRect(f, 0, 0, G::kWidth, G::kHeight, PongColors::kBackground);
  fillRect(f, 0, G::kTopWallFirst, G::kWidth, G::kCourtTop, PongColors::kWall);
  fillRect(f, 0, G::kCourtBottom, G::kWidth, G::kHeight, PongColors::kWall);
  drawScore(f, cpuScore, kCpuScoreX, PongColors::kCpu);
  drawScore(f, playerScore, kPlayerScoreX, PongColors::kPlayer);
  m_playerScore = playerScore;
  m_cpuScore = cpuScore;
}

void PongRenderer::render(const PongState& state, std::uint8_t* frame) {
  // The cached court with the current scores.
  if (state.playerScore != m_playerScore || state.cpuScore != m_cpuScore) drawStatic(state.playerScore, state.cpuScore);
  std::memcpy(frame, m_static.data(), kFrameBytes);

  // Paddles, clipped to the rows between the walls.
  auto paddle = [&](int x, int top, const Rgb& color) {
    fillRect(frame, x, std::max(top, G::kCourtTop), x + G::kPaddleWidth,
             std::min(top + G::kPaddleHeight, G::kCourtBottom), color);
  };
  paddle(G::kCpuX, state.cpuY, PongColors::kCpu);
  paddle(G::kPlayerX, static_cast<int>(std::lround(state.playerY)), PongColors::kPlayer);

  // The ball, while in play.
  if (state.ballInPlay)
    fillRect(frame, state.ballX, state.ballY, state.ballX + G::kBallWidth, state.ballY + G::kBallHeight,
             PongColors::kBall);
}

}  // namespace dojo::scenes
