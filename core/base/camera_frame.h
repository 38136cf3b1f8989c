#pragma once
// What a scene's cameras see right now, for the studio's camera dock and for replays: plain images
// with no dependency on the renderer that made them.

#include <cstdint>
#include <string>
#include <vector>

namespace dojo::core {

/// One camera image at one instant. Depth is metric z-depth (m, `far` where nothing is seen);
/// rgb holds 3 bytes per pixel or is empty; mask holds the drawable index a pixel shows (−1 for
/// nothing, indices as in RenderDescription::bodies) or is empty. Row-major, row 0 at the top.
struct CameraFrame {
  std::string name;
  int width = 0;
  int height = 0;
  float nearPlane = 0.0f;
  float farPlane = 0.0f;
  std::vector<float> depth;
  std::vector<std::uint8_t> rgb;
  std::vector<std::int32_t> mask;
};

}  // namespace dojo::core
