#pragma once
// The pinhole model of a camera sensor: image size, focal lengths, principal point and clip planes,
// and the conventions every camera file shares (frames, pixel centres, what "depth" means).
//
// Conventions:
// - Camera frame: x to the image's right, y down the image, z along the optical axis (the view
//   direction), as in OpenCV's K matrix.
// - Pixel (column c, row r) is row-major at index r · width + c, row 0 at the top; it samples the
//   ray through image coordinates (u, v) = (c + 0.5, r + 0.5), i.e. the direction
//   ((u − cx) / fx, (v − cy) / fy, 1) in the camera frame.
// - Depth is z-depth: the distance along the optical axis (camera-frame z) in metres, which is
//   what PyBullet's linearised z-buffer gives (metricDepthFromZBuffer), not the ray length.

namespace dojo::sim {

/// Intrinsics and clip planes of a pinhole camera (pixels and metres).
struct CameraIntrinsics {
  /// Image width and height, px, in [1, 1024].
  int width = 64;
  int height = 64;
  /// Focal lengths, px, > 0.
  double fx = 69.76;
  double fy = 77.25;
  /// Principal point, px (image coordinates, pixel centres at +0.5).
  double cx = 32.19;
  double cy = 32.0;
  /// Near and far clip planes, m, 0 < near < far; nothing closer than near is seen, depth is far where
  /// nothing is seen.
  double near = 0.02;
  double far = 2.0;
};

/// Metric depth from a normalised OpenGL z-buffer value z_buf ∈ [0, 1]: d = f·n / (f − (f − n)·z_buf).
/// The rasterizer computes depth directly; this is the seed's formula, for comparisons.
inline double metricDepthFromZBuffer(double zBuffer, double near, double far) {
  return far * near / (far - (far - near) * zBuffer);
}

}  // namespace dojo::sim
