#pragma once
// CameraConfig: every tunable of a camera sensor described once (resolution, intrinsics, clip
// planes, mount and extrinsic, per-episode randomization, shading), and its cross-field checks.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/params/param_binding.h"
#include "core/sim/camera_intrinsics.h"
#include "core/sim/shapes.h"

namespace dojo::sim {

/// A camera sensor's settings. Defaults are the grasping seed's eye-in-hand camera (64 × 64 px,
/// K = [69.76, 0, 32.19; 0, 77.25, 32.0], near 0.02 m, far 2 m, its randomization ranges) with an
/// identity extrinsic on no mount.
struct CameraConfig {
  /// Name of the drawable the camera rides on: a body's name, or "<robot>/<link>" ("<robot>/base");
  /// empty: fixed in the world, `position` and `rotation` are then its world pose.
  std::string mount;
  /// Camera origin in the mount's frame, m, each component in [−10, 10].
  std::array<double, 3> position{0.0, 0.0, 0.0};
  /// Camera orientation in the mount's frame as a quaternion [w, x, y, z] (normalised on use), each
  /// component in [−1, 1], not all zero. The camera looks along its own +z (x right, y down).
  std::vector<double> rotation{1.0, 0.0, 0.0, 0.0};
  /// Image width and height, px, in [1, 1024].
  int width = 64;
  int height = 64;
  /// Focal lengths, px, in [0.1, 100000].
  double fx = 69.76;
  double fy = 77.25;
  /// Principal point, px, within the image ([0, width] and [0, height]).
  double cx = 32.19;
  double cy = 32.0;
  /// Near clip plane, m, in [0.0001, 10], below `far`.
  double near = 0.02;
  /// Far clip plane, m, in [0.001, 100]: the depth where nothing is seen.
  double far = 2.0;
  /// Per-episode jitter of fx and fy (each drawn independently, uniform in ±this), px, in [0, 100].
  double focalJitter = 4.0;
  /// Per-episode jitter of cx and cy (each uniform in ±this), px, in [0, 100].
  double principalJitter = 2.0;
  /// Per-episode shift of the camera origin: a uniform length in [0, this] along a uniformly random
  /// direction, m, in [0, 0.1].
  double translationJitter = 0.002;
  /// Per-episode tilt of the camera: a uniform angle in [0, this] about a uniformly random axis, rad,
  /// in [0, 0.5].
  double rotationJitter = 0.0349;
  /// Direction towards the light in the world frame (normalised on use, not zero), for the RGB image.
  std::array<double, 3> lightDirection{0.3, 0.2, 1.0};
  /// Share of a surface's colour lit regardless of the light, in [0, 1].
  double ambient = 0.3;

  /// Declares every field's ParamSpec once.
  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    const auto R = ApplyWhen::Restart;
    const auto E = ApplyWhen::NextEpisode;
    b.field(mount, {.key = "mount",
                    .label = "Mounted on",
                    .help = "Body name or robot/link the camera rides on; empty: fixed in the world.",
                    .group = "Mount",
                    .when = R});
    b.field(position, {.key = "position",
                       .label = "Position",
                       .help = "Camera origin in the mount's frame in m.",
                       .min = -10.0,
                       .max = 10.0,
                       .unit = "m",
                       .group = "Mount",
                       .when = E});
    b.field(rotation, {.key = "rotation",
                       .label = "Rotation",
                       .help = "Camera orientation in the mount's frame as a quaternion [w, x, y, z]; it looks "
                               "along its +z with x right and y down.",
                       .min = -1.0,
                       .max = 1.0,
                       .group = "Mount",
                       .when = E});
    b.field(width, {.key = "width",
                    .label = "Width",
                    .help = "Image width in pixels.",
                    .min = 1,
                    .max = 1024,
                    .unit = "px",
                    .group = "Image",
                    .when = R});
    b.field(height, {.key = "height",
                     .label = "Height",
                     .help = "Image height in pixels.",
                     .min = 1,
                     .max = 1024,
                     .unit = "px",
                     .group = "Image",
                     .when = R});
    b.field(fx, {.key = "fx",
                 .label = "Focal length x",
                 .help = "Horizontal focal length in pixels.",
                 .min = 0.1,
                 .max = 100000.0,
                 .unit = "px",
                 .group = "Intrinsics",
                 .when = E});
    b.field(fy, {.key = "fy",
                 .label = "Focal length y",
                 .help = "Vertical focal length in pixels.",
                 .min = 0.1,
                 .max = 100000.0,
                 .unit = "px",
                 .group = "Intrinsics",
                 .when = E});
    b.field(cx, {.key = "cx",
                 .label = "Principal point x",
                 .help = "Column of the optical axis in pixels (pixel centres at +0.5), within the width.",
                 .min = 0.0,
                 .max = 1024.0,
                 .unit = "px",
                 .group = "Intrinsics",
                 .when = E});
    b.field(cy, {.key = "cy",
                 .label = "Principal point y",
                 .help = "Row of the optical axis in pixels (pixel centres at +0.5), within the height.",
                 .min = 0.0,
                 .max = 1024.0,
                 .unit = "px",
                 .group = "Intrinsics",
                 .when = E});
    b.field(near, {.key = "near",
                   .label = "Near plane",
                   .help = "Nothing closer than this along the optical axis is seen, in m; below far.",
                   .min = 1e-4,
                   .max = 10.0,
                   .unit = "m",
                   .group = "Intrinsics",
                   .when = E});
    b.field(far, {.key = "far",
                  .label = "Far plane",
                  .help = "Nothing farther than this is seen; the depth of empty pixels, in m.",
                  .min = 1e-3,
                  .max = 100.0,
                  .unit = "m",
                  .group = "Intrinsics",
                  .when = E});
    b.field(focalJitter, {.key = "focal_jitter",
                          .label = "Focal jitter",
                          .help = "Per-episode uniform jitter of fx and fy, each within plus or minus this, in px.",
                          .min = 0.0,
                          .max = 100.0,
                          .unit = "px",
                          .group = "Randomization",
                          .when = E});
    b.field(principalJitter, {.key = "principal_jitter",
                              .label = "Principal point jitter",
                              .help = "Per-episode uniform jitter of cx and cy, each within plus or minus this, in px.",
                              .min = 0.0,
                              .max = 100.0,
                              .unit = "px",
                              .group = "Randomization",
                              .when = E});
    b.field(translationJitter, {.key = "translation_jitter",
                                .label = "Translation jitter",
                                .help = "Per-episode shift of the camera origin, up to this length in a random "
                                        "direction, in m.",
                                .min = 0.0,
                                .max = 0.1,
                                .unit = "m",
                                .group = "Randomization",
                                .when = E});
    b.field(rotationJitter, {.key = "rotation_jitter",
                             .label = "Rotation jitter",
                             .help = "Per-episode tilt of the camera, up to this angle about a random axis, in rad.",
                             .min = 0.0,
                             .max = 0.5,
                             .unit = "rad",
                             .group = "Randomization",
                             .when = E});
    b.field(lightDirection, {.key = "light_direction",
                             .label = "Light direction",
                             .help = "Direction towards the light in the world frame, for the RGB image.",
                             .min = -1000.0,
                             .max = 1000.0,
                             .group = "Shading",
                             .when = E});
    b.field(ambient, {.key = "ambient",
                      .label = "Ambient light",
                      .help = "Share of a surface's colour lit regardless of the light direction.",
                      .min = 0.0,
                      .max = 1.0,
                      .group = "Shading",
                      .when = E});
  }
};

/// One episode's camera: the intrinsics and the extrinsic (camera pose in the mount's frame).
struct CameraSample {
  CameraIntrinsics intrinsics;
  Pose extrinsic;
};

/// Checks what the ParamSpec ranges cannot: a 4-component non-zero rotation, cx and cy inside the
/// image, near below far, a non-zero light direction. Throws InputError at `locate(key)`.
void validateCameraConfig(const CameraConfig& config,
                          const std::function<core::InputLocation(const std::string&)>& locate);

/// The configured (not randomized) intrinsics and extrinsic.
CameraSample nominalCameraSample(const CameraConfig& config);

}  // namespace dojo::sim
