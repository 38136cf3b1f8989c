#pragma once
// The camera images of a replay: per camera one track holding every step's depth (16-bit,
// quantized over the camera's near..far range), RGB and mask, so the replay player shows what the
// agent saw. Written as the replay format's camera section (version 2; core/train/README.md).

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/camera_frame.h"

namespace dojo::core {

class BinaryWriter;
class BinaryReader;

/// Depth as a 16-bit code: 0 at `nearPlane`, 65535 at `farPlane` (and beyond), linear in between;
/// a non-finite depth is far. Resolution (far − near) / 65535, 0.08 mm over 5 m.
std::uint16_t quantizeDepth(float depth, float nearPlane, float farPlane);
/// The depth of a code (the centre of its step).
float dequantizeDepth(std::uint16_t code, float nearPlane, float farPlane);

/// One camera's images over the steps of an episode.
struct ReplayCameraTrack {
  std::string name;
  int width = 0;
  int height = 0;
  float nearPlane = 0.0f;
  float farPlane = 0.0f;
  /// Which images the camera gives (a frame's empty rgb or mask is not stored).
  bool hasRgb = false;
  bool hasMask = false;
  /// Per step width·height codes (quantizeDepth), row-major, row 0 at the top.
  std::vector<std::uint16_t> depth;
  /// Per step 3·width·height bytes (empty without hasRgb).
  std::vector<std::uint8_t> rgb;
  /// Per step width·height values: drawable index + 1, 0 where nothing is seen (empty without hasMask).
  std::vector<std::uint16_t> mask;
  /// Steps stored.
  int steps = 0;

  /// Pixels per image.
  std::size_t pixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  /// True when `frame` has this track's name, size, range and image kinds.
  bool matches(const CameraFrame& frame) const;
  /// An empty track laid out for `frame`'s camera.
  static ReplayCameraTrack layoutOf(const CameraFrame& frame);
  /// Sets step `t` (< capacity, see reserveSteps) from `frame`, which must match().
  void store(int t, const CameraFrame& frame);
  /// Makes room for `steps` steps (keeps the stored ones).
  void reserveSteps(int steps);
  /// Step `t` as a CameraFrame (depth in metres); reuses `out`'s storage.
  void frameAt(int t, CameraFrame& out) const;
  /// Bytes one step takes before compression.
  std::size_t bytesPerStep() const { return pixels() * (2 + (hasRgb ? 3 : 0) + (hasMask ? 2 : 0)); }
};

/// Writes the camera section: u32 count, per track name, width, height, near, far, kinds, steps and
/// the three arrays.
void writeCameraTracks(BinaryWriter& out, const std::vector<ReplayCameraTrack>& tracks, int steps);
/// Reads writeCameraTracks; every count is bounded and every track must hold `steps` steps.
std::vector<ReplayCameraTrack> readCameraTracks(BinaryReader& in, int steps);

}  // namespace dojo::core
