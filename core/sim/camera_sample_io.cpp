// Camera samples in snapshots: the intrinsics as doubles and the extrinsic as floats, raw, so a
// restored episode renders bit for bit the same images; a read sample is range-checked first.
#include "core/sim/camera_sample_io.h"

#include <cmath>

namespace dojo::sim {

void writeCameraSample(core::BinaryWriter& out, const CameraSample& sample) {
  // Intrinsics, then the extrinsic's position and quaternion (w, x, y, z).
  const CameraIntrinsics& k = sample.intrinsics;
  out.write<std::int32_t>(k.width);
  out.write<std::int32_t>(k.height);
  for (double x : {k.fx, k.fy, k.cx, k.cy, k.near, k.far}) out.write<double>(x);
  const Pose& e = sample.extrinsic;
  for (float x : {e.position.x(), e.position.y(), e.position.z(), e.orientation.w(), e.orientation.x(),
                  e.orientation.y(), e.orientation.z()})
    out.write<float>(x);
}

CameraSample readCameraSample(core::BinaryReader& in) {
  CameraSample sample;
  CameraIntrinsics& k = sample.intrinsics;
  k.width = in.read<std::int32_t>();
  k.height = in.read<std::int32_t>();
  for (double* x : {&k.fx, &k.fy, &k.cx, &k.cy, &k.near, &k.far}) *x = in.read<double>();
  // A corrupt sample must not reach the rasterizer.
  if (k.width < 1 || k.width > 1024 || k.height < 1 || k.height > 1024 || !(k.fx > 0.0) || !(k.fy > 0.0) ||
      !(k.near > 0.0) || !(k.near < k.far) || !std::isfinite(k.far) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
    throw core::InputError({.key = "camera"}, "stored camera sample out of range");
  float v[7];
  for (float& x : v) x = in.read<float>();
  sample.extrinsic.position = Eigen::Vector3f(v[0], v[1], v[2]);
  sample.extrinsic.orientation = Eigen::Quaternionf(v[3], v[4], v[5], v[6]);
  return sample;
}

}  // namespace dojo::sim
