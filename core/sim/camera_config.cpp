// CameraConfig: the checks across fields and the nominal sample.
//
// 1. The ParamSpecs bound ranges per value; here the relations between values are checked, each
//    error at the key whose value is wrong (cx against width, far against near).
// 2. The rotation is normalised only when it is not already unit to float rounding, as scene files
//    treat quaternions, so a written and re-read camera is the same bit for bit.
#include "core/sim/camera_config.h"

#include <cmath>

namespace dojo::sim {

void validateCameraConfig(const CameraConfig& c, const std::function<core::InputLocation(const std::string&)>& locate) {
  using core::InputError;
  // The rotation is a non-zero quaternion.
  if (c.rotation.size() != 4) throw InputError(locate("rotation"), "expected a quaternion [w, x, y, z]");
  double norm = 0.0;
  for (double q : c.rotation) norm += q * q;
  if (norm < 1e-12) throw InputError(locate("rotation"), "must not be zero");

  // The principal point lies inside the image.
  if (c.cx > c.width)
    throw InputError(locate("cx"), "must be within the image width (" + std::to_string(c.width) + " px)");
  if (c.cy > c.height)
    throw InputError(locate("cy"), "must be within the image height (" + std::to_string(c.height) + " px)");

  // The clip planes are ordered.
  if (!(c.near < c.far))
    throw InputError(locate("far"), "must be greater than near (" + core::formatParamValue(c.near) + " m)");

  // The light comes from somewhere.
  const double light = std::hypot(c.lightDirection[0], c.lightDirection[1], c.lightDirection[2]);
  if (light < 1e-9) throw InputError(locate("light_direction"), "must not be zero");
}

CameraSample nominalCameraSample(const CameraConfig& c) {
  CameraSample sample;
  sample.intrinsics = {.width = c.width,
                       .height = c.height,
                       .fx = c.fx,
                       .fy = c.fy,
                       .cx = c.cx,
                       .cy = c.cy,
                       .near = c.near,
                       .far = c.far};
  sample.extrinsic.position = Eigen::Vector3f(static_cast<float>(c.position[0]), static_cast<float>(c.position[1]),
                                              static_cast<float>(c.position[2]));
  if (c.rotation.size() == 4) {
    Eigen::Quaternionf q(static_cast<float>(c.rotation[0]), static_cast<float>(c.rotation[1]),
                         static_cast<float>(c.rotation[2]), static_cast<float>(c.rotation[3]));
    if (std::abs(q.squaredNorm() - 1.0f) > 1e-6f && q.norm() > 0.0f) q.normalize();
    sample.extrinsic.orientation = q;
  }
  return sample;
}

}  // namespace dojo::sim
