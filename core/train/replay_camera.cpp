#include "core/train/replay_camera.h"

#include <algorithm>
#include <cmath>

#include "core/base/binary_io.h"

namespace dojo::core {
namespace {

// Bounds no real camera reaches; they keep a corrupt header from allocating gigabytes.
constexpr std::uint32_t kMaxCameras = 64;
constexpr std::int32_t kMaxSide = 4096;

// Writes the first `count` elements of `values` as a length-prefixed array.
template <class T>
void writePrefix(BinaryWriter& out, const std::vector<T>& values, std::size_t count) {
  out.write<std::uint64_t>(count);
  for (std::size_t i = 0; i < count; ++i) out.write<T>(values[i]);
}

}  // namespace

std::uint16_t quantizeDepth(float depth, float nearPlane, float farPlane) {
  if (!std::isfinite(depth) || farPlane <= nearPlane) return 65535;
  const float unit = std::clamp((depth - nearPlane) / (farPlane - nearPlane), 0.0f, 1.0f);
  return static_cast<std::uint16_t>(std::lround(unit * 65535.0f));
}

float dequantizeDepth(std::uint16_t code, float nearPlane, float farPlane) {
  return nearPlane + (farPlane - nearPlane) * (static_cast<float>(code) / 65535.0f);
}

bool ReplayCameraTrack::matches(const CameraFrame& frame) const {
  return frame.name == name && frame.width == width && frame.height == height && frame.nearPlane == nearPlane &&
         frame.farPlane == farPlane && hasRgb == !frame.rgb.empty() && hasMask == !frame.mask.empty();
}

ReplayCameraTrack ReplayCameraTrack::layoutOf(const CameraFrame& frame) {
  ReplayCameraTrack track;
  track.name = frame.name;
  track.width = frame.width;
  track.height = frame.height;
  track.nearPlane = frame.nearPlane;
  track.farPlane = frame.farPlane;
  track.hasRgb = !frame.rgb.empty();
  track.hasMask = !frame.mask.empty();
  return track;
}

void ReplayCameraTrack::reserveSteps(int count) {
  const std::size_t n = pixels() * static_cast<std::size_t>(std::max(0, count));
  if (depth.size() < n) depth.resize(n);
  if (hasRgb && rgb.size() < 3 * n) rgb.resize(3 * n);
  if (hasMask && mask.size() < n) mask.resize(n);
}

void ReplayCameraTrack::store(int t, const CameraFrame& frame) {
  // Depth as 16-bit codes, RGB as is, the mask shifted by one so "nothing" (−1) is 0.
  const std::size_t n = pixels();
  const std::size_t base = n * static_cast<std::size_t>(t);
  const std::size_t depthCount = std::min(n, frame.depth.size());
  for (std::size_t i = 0; i < depthCount; ++i) depth[base + i] = quantizeDepth(frame.depth[i], nearPlane, farPlane);
  if (hasRgb) std::copy_n(frame.rgb.begin(), std::min(3 * n, frame.rgb.size()), rgb.begin() + 3 * base);
  if (hasMask)
    for (std::size_t i = 0; i < std::min(n, frame.mask.size()); ++i)
      mask[base + i] = static_cast<std::uint16_t>(std::clamp<std::int32_t>(frame.mask[i] + 1, 0, 65535));
  steps = std::max(steps, t + 1);
}

void ReplayCameraTrack::frameAt(int t, CameraFrame& out) const {
  const std::size_t n = pixels();
  const std::size_t base = n * static_cast<std::size_t>(t);
  out.name = name;
  out.width = width;
  out.height = height;
  out.nearPlane = nearPlane;
  out.farPlane = farPlane;
  out.depth.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.depth[i] = dequantizeDepth(depth[base + i], nearPlane, farPlane);
  out.rgb.clear();
  if (hasRgb) out.rgb.assign(rgb.begin() + 3 * base, rgb.begin() + 3 * (base + n));
  out.mask.clear();
  if (hasMask) {
    out.mask.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.mask[i] = static_cast<std::int32_t>(mask[base + i]) - 1;
  }
}

void writeCameraTracks(BinaryWriter& out, const std::vector<ReplayCameraTrack>& tracks, int steps) {
  out.write<std::uint32_t>(static_cast<std::uint32_t>(tracks.size()));
  for (const ReplayCameraTrack& track : tracks) {
    // Header of the track, then each array in one piece (zstd sees long runs of similar values).
    out.writeString(track.name);
    out.write<std::int32_t>(track.width);
    out.write<std::int32_t>(track.height);
    out.write<float>(track.nearPlane);
    out.write<float>(track.farPlane);
    out.write<std::uint8_t>(static_cast<std::uint8_t>((track.hasRgb ? 1 : 0) | (track.hasMask ? 2 : 0)));
    const std::size_t n = track.pixels() * static_cast<std::size_t>(steps);
    writePrefix(out, track.depth, n);
    writePrefix(out, track.rgb, track.hasRgb ? 3 * n : 0);
    writePrefix(out, track.mask, track.hasMask ? n : 0);
  }
}

std::vector<ReplayCameraTrack> readCameraTracks(BinaryReader& in, int steps) {
  const auto count = in.read<std::uint32_t>();
  if (count > kMaxCameras) in.corrupt("camera count " + std::to_string(count));
  std::vector<ReplayCameraTrack> tracks(count);
  for (ReplayCameraTrack& track : tracks) {
    // The layout, bounded before any array is read, then arrays of exactly the implied sizes.
    track.name = in.readString();
    track.width = in.read<std::int32_t>();
    track.height = in.read<std::int32_t>();
    if (track.width < 1 || track.height < 1 || track.width > kMaxSide || track.height > kMaxSide)
      in.corrupt("camera size " + std::to_string(track.width) + "x" + std::to_string(track.height));
    track.nearPlane = in.read<float>();
    track.farPlane = in.read<float>();
    if (!std::isfinite(track.nearPlane) || !std::isfinite(track.farPlane) || track.farPlane <= track.nearPlane)
      in.corrupt("camera depth range");
    const auto kinds = in.read<std::uint8_t>();
    if (kinds > 3) in.corrupt("camera image kinds " + std::to_string(kinds));
    track.hasRgb = kinds & 1;
    track.hasMask = kinds & 2;
    track.steps = steps;
    const std::size_t n = track.pixels() * static_cast<std::size_t>(steps);
    track.depth = in.readVector<std::uint16_t>(n);
    track.rgb = in.readVector<std::uint8_t>(3 * n);
    track.mask = in.readVector<std::uint16_t>(n);
    if (track.depth.size() != n || track.rgb.size() != (track.hasRgb ? 3 * n : 0) ||
        track.mask.size() != (track.hasMask ? n : 0))
      in.corrupt("camera '" + track.name + "' arrays do not hold " + std::to_string(steps) + " steps");
  }
  return tracks;
}

}  // namespace dojo::core
