// The frustum drawable: 5 vertices (the apex and the image corners at the chosen depth), 4 side
// triangles and the base as 2, each turned to face away from the pyramid's centroid.
#include "core/sim/camera_frustum.h"

namespace dojo::sim {

core::BodyVisual cameraFrustumVisual(const CameraConfig& c, float depth, const std::string& name,
                                     const Eigen::Vector4f& color) {
  core::BodyVisual visual{.name = name, .shape = core::BodyVisual::Shape::Mesh, .color = color};
  // The apex, then the image corners (0, 0), (W, 0), (W, H), (0, H) seen at `depth`.
  visual.meshVertices.resize(3, 5);
  visual.meshVertices.col(0).setZero();
  const double us[4] = {0.0, static_cast<double>(c.width), static_cast<double>(c.width), 0.0};
  const double vs[4] = {0.0, 0.0, static_cast<double>(c.height), static_cast<double>(c.height)};
  for (int i = 0; i < 4; ++i)
    visual.meshVertices.col(i + 1) = Eigen::Vector3f(static_cast<float>((us[i] - c.cx) / c.fx) * depth,
                                                     static_cast<float>((vs[i] - c.cy) / c.fy) * depth, depth);

  // Sides and base, each oriented outwards from the centroid.
  const int faces[6][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 3}, {1, 3, 2}};
  const Eigen::Vector3f centroid = visual.meshVertices.rowwise().mean();
  visual.meshTriangles.resize(3, 6);
  for (int f = 0; f < 6; ++f) {
    Eigen::Vector3i tri(faces[f][0], faces[f][1], faces[f][2]);
    const Eigen::Vector3f a = visual.meshVertices.col(tri[0]), b = visual.meshVertices.col(tri[1]),
                          d = visual.meshVertices.col(tri[2]);
    if ((b - a).cross(d - a).dot(a - centroid) < 0.0f) std::swap(tri[1], tri[2]);
    visual.meshTriangles.col(f) = tri;
  }
  visual.size = visual.meshVertices.rowwise().maxCoeff() - visual.meshVertices.rowwise().minCoeff();
  return visual;
}

}  // namespace dojo::sim
