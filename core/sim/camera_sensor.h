#pragma once
// CameraSensor: a camera mounted on a world's body or robot link (or fixed in the world), with its
// per-episode randomized intrinsics and extrinsic, rendering depth, RGB and the object-id mask.

#include <string>

#include "core/base/rng.h"
#include "core/sim/camera_config.h"
#include "core/sim/camera_geometry.h"
#include "core/sim/camera_rasterizer.h"

namespace dojo::sim {

class World;

/// One camera on one world. Build it after the world's bodies and robots are added; rendering
/// reads the world's current poses and allocates nothing after the first image.
class CameraSensor {
 public:
  /// Resolves the mount among the world's drawables (a body's name or "<robot>/<link>"); throws
  /// core::InputError naming `name` and the known drawables when it is not there, and for settings
  /// out of range. Starts with the nominal (not randomized) sample.
  CameraSensor(const World& world, const CameraConfig& config, std::string name = "camera");

  /// The sensor's name (for errors and the editor).
  const std::string& name() const { return m_name; }
  /// The settings.
  const CameraConfig& config() const { return m_config; }
  /// The drawable index of the mount (its mask id), or −1 when fixed in the world.
  int mountIndex() const { return m_mount; }

  /// Draws this episode's intrinsics and extrinsic (randomizeCamera).
  void randomize(core::Rng& rng);
  /// Sets the episode's camera directly (the nominal one, or one restored from a snapshot).
  void setSample(const CameraSample& sample) { m_sample = sample; }
  /// The episode's camera.
  const CameraSample& sample() const { return m_sample; }

  /// The camera's pose in the world now (mount pose ∘ extrinsic).
  Pose worldPose(const World& world);
  /// Renders the world as it is now into `image` (RGB only when `withRgb`).
  void render(const World& world, CameraImage& image, bool withRgb = true);
  /// The triangles the camera sees (built from the world once; poses as of the last render).
  const CameraGeometry& geometry() const { return m_geometry; }

 private:
  std::string m_name;
  CameraConfig m_config;
  CameraShading m_shading;
  CameraSample m_sample;
  CameraGeometry m_geometry;
  CameraRasterizer m_rasterizer;
  int m_mount = -1;
};

/// A pose composed with one expressed in its frame: parent ∘ child.
Pose composePoses(const Pose& parent, const Pose& child);

}  // namespace dojo::sim
