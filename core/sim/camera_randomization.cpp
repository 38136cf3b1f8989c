// Per-episode camera randomization (the grasping seed's ranges by default, gripper-spec §1.5).
//
// 1. Intrinsics: each of fx, fy, cx, cy gets its own uniform offset; the principal point stays in
//    the image and the focal lengths positive.
// 2. Directions (of the shift and of the tilt axis) are uniform on the sphere: a normalised
//    3-vector of standard normals.
// 3. The same number of draws is taken whatever the ranges, so changing one range does not shift
//    the others' streams.
#include "core/sim/camera_randomization.h"

#include <algorithm>

namespace dojo::sim {
namespace {

// A uniformly random unit vector.
Eigen::Vector3d randomDirection(core::Rng& rng) {
  for (;;) {
    const Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
    const double n = v.norm();
    if (n > 1e-9) return v / n;
  }
}

}  // namespace

CameraSample randomizeCamera(const CameraConfig& c, core::Rng& rng) {
  CameraSample sample = nominalCameraSample(c);

  // Intrinsics: independent uniform offsets.
  CameraIntrinsics& k = sample.intrinsics;
  k.fx = std::max(0.1, k.fx + rng.uniform(-c.focalJitter, c.focalJitter));
  k.fy = std::max(0.1, k.fy + rng.uniform(-c.focalJitter, c.focalJitter));
  k.cx = std::clamp(k.cx + rng.uniform(-c.principalJitter, c.principalJitter), 0.0, static_cast<double>(k.width));
  k.cy = std::clamp(k.cy + rng.uniform(-c.principalJitter, c.principalJitter), 0.0, static_cast<double>(k.height));

  // Extrinsic: a shift of random length and direction, then a tilt of random angle and axis.
  const double shift = rng.uniform(0.0, c.translationJitter);
  const Eigen::Vector3d shiftDirection = randomDirection(rng);
  const double angle = rng.uniform(0.0, c.rotationJitter);
  const Eigen::Vector3d axis = randomDirection(rng);
  sample.extrinsic.position += (shift * shiftDirection).cast<float>();
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(angle, axis));
  sample.extrinsic.orientation = (tilt * sample.extrinsic.orientation.cast<double>()).normalized().cast<float>();
  return sample;
}

}  // namespace dojo::sim
