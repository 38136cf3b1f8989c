#pragma once
// Draws a PongState as the 210 × 160 RGB frame an agent sees.

#include <array>
#include <cstdint>
#include <vector>

#include "scenes/pong/pong_game.h"

namespace dojo::scenes {

/// The colours of the frame (RGB), from the ALE Pong palette as the gym study spec lists them.
struct PongColors {
  static constexpr std::array<std::uint8_t, 3> kBackground{144, 72, 17};
  static constexpr std::array<std::uint8_t, 3> kWall{236, 236, 236};
  static constexpr std::array<std::uint8_t, 3> kBall{236, 236, 236};
  static constexpr std::array<std::uint8_t, 3> kPlayer{92, 186, 92};
  static constexpr std::array<std::uint8_t, 3> kCpu{213, 130, 74};
};

/// Renders frames: background, walls and scores (cached until a score changes), then the paddles
/// (clipped to the court between the walls) and the ball while it is in play.
class PongRenderer {
 public:
  PongRenderer();

  /// Draws `state` into `frame` (210 × 160 × 3 bytes, rows top to bottom, RGB per pixel).
  void render(const PongState& state, std::uint8_t* frame);

  /// Bytes of one frame.
  static constexpr std::size_t kFrameBytes = static_cast<std::size_t>(PongGeometry::kHeight) * PongGeometry::kWidth * 3;

 private:
  void drawStatic(int playerScore, int cpuScore);

  std::vector<std::uint8_t> m_static;
  int m_playerScore = -1, m_cpuScore = -1;
};

}  // namespace dojo::scenes
