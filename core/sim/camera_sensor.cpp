// A camera sensor on a world.
//
// 1. The mount is looked up once among the world's drawables, so its index is both where its pose
//    sits in World::poses() and its id in the mask.
// 2. Each render refreshes the geometry's poses from the world, places the camera at the mount's
//    pose composed with the episode's extrinsic, and rasterizes.
#include "core/sim/camera_sensor.h"

#include "core/base/text_match.h"
#include "core/sim/camera_randomization.h"
#include "core/sim/world.h"

namespace dojo::sim {

Pose composePoses(const Pose& parent, const Pose& child) {
  return {.position = parent.position + parent.orientation * child.position,
          .orientation = (parent.orientation * child.orientation).normalized()};
}

CameraSensor::CameraSensor(const World& world, const CameraConfig& config, std::string name)
    : m_name(std::move(name)), m_config(config), m_geometry(world) {
  // Settings, then the mount among the drawables.
  const std::string prefix = "cameras." + m_name + ".";
  validateCameraConfig(m_config, [&](const std::string& key) { return core::InputLocation{.key = prefix + key}; });
  if (!m_config.mount.empty()) {
    m_mount = m_geometry.findPart(m_config.mount);
    if (m_mount < 0) {
      std::vector<std::string> names;
      for (const auto& part : m_geometry.parts()) names.push_back(part.name);
      throw core::InputError({.key = prefix + "mount"}, "no body or robot link named '" + m_config.mount + "'" +
                                                            core::didYouMean(m_config.mount, names));
    }
  }
  m_shading.lightDirection =
      Eigen::Vector3d(m_config.lightDirection[0], m_config.lightDirection[1], m_config.lightDirection[2]);
  m_shading.ambient = m_config.ambient;
  m_sample = nominalCameraSample(m_config);
}

void CameraSensor::randomize(core::Rng& rng) { m_sample = randomizeCamera(m_config, rng); }

Pose CameraSensor::worldPose(const World& world) {
  m_geometry.update(world);
  if (m_mount < 0) return m_sample.extrinsic;
  return composePoses(m_geometry.poses()[static_cast<std::size_t>(m_mount)], m_sample.extrinsic);
}

void CameraSensor::render(const World& world, CameraImage& image, bool withRgb) {
  const Pose camera = worldPose(world);
  m_rasterizer.render(m_geometry, camera, m_sample.intrinsics, m_shading, image, withRgb);
}

}  // namespace dojo::sim
