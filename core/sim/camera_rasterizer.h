#pragma once
// CameraRasterizer: a small software z-buffer over a CameraGeometry's triangles, giving metric
// depth, a flat-Lambert RGB image and an object-id mask (the conventions of camera_intrinsics.h).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/sim/camera_geometry.h"
#include "core/sim/camera_intrinsics.h"

namespace dojo::sim {

/// What a camera saw, row-major, row 0 at the top (index r · width + c).
struct CameraImage {
  int width = 0;
  int height = 0;
  /// Z-depth along the optical axis, m; `far` where nothing is seen.
  std::vector<float> depth;
  /// RGB, 3 bytes per pixel (0 where nothing is seen); left empty when not rendered.
  std::vector<std::uint8_t> rgb;
  /// Index of the CameraGeometry part (= drawable) each pixel shows, or −1 for nothing.
  std::vector<std::int32_t> mask;
  /// Depth at (column c, row r), m.
  float depthAt(int c, int r) const { return depth[static_cast<std::size_t>(r * width + c)]; }
  /// Mask at (column c, row r).
  std::int32_t maskAt(int c, int r) const { return mask[static_cast<std::size_t>(r * width + c)]; }
};

/// The light of the RGB image: colour × (ambient + (1 − ambient) · max(0, n · l)) per triangle.
struct CameraShading {
  /// Direction towards the light in the world frame (normalised on use, not zero).
  Eigen::Vector3d lightDirection = Eigen::Vector3d(0.3, 0.2, 1.0);
  /// Share of the colour lit regardless of the light, in [0, 1].
  double ambient = 0.3;
};

/// Renders camera images. Keeps its scratch buffers between calls, so rendering the same geometry
/// at the same resolution again allocates nothing.
class CameraRasterizer {
 public:
  /// Renders `geometry` at its current poses seen from `cameraPose` (camera frame → world: x right,
  /// y down, z the view direction) through `intrinsics`: back faces culled, triangles clipped at the
  /// near plane, fragments beyond the far plane dropped, depth from 1/z interpolated exactly over
  /// each triangle's plane. RGB is filled only when `withRgb`.
  void render(const CameraGeometry& geometry, const Pose& cameraPose, const CameraIntrinsics& intrinsics,
              const CameraShading& shading, CameraImage& image, bool withRgb = true);

 private:
  std::vector<Eigen::Vector3d> m_cameraVertices;
};

}  // namespace dojo::sim
