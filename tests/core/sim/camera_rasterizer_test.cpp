// The camera rasterizer against analytic scenes: a plane at a known distance and tilted, a box and
// a cylinder at known poses (exact z-depth per pixel, the mask matching the bodies), back faces
// culled, the near plane clipping, flat Lambert colour.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include "core/sim/camera_mesh.h"
#include "core/sim/camera_rasterizer.h"

namespace dojo::sim {
namespace {

using Shape = core::BodyVisual::Shape;

// The seed's 64 × 64 camera without randomization.
CameraIntrinsics seedIntrinsics() { return CameraIntrinsics{}; }

// The camera-frame direction of pixel (c, r), with z = 1 so that a ray parameter is a z-depth.
Eigen::Vector3d pixelRay(const CameraIntrinsics& k, int c, int r) {
  return {(c + 0.5 - k.cx) / k.fx, (r + 0.5 - k.cy) / k.fy, 1.0};
}

core::BodyVisual visual(Shape shape, Eigen::Vector3f size, Eigen::Vector4f color = {0.5f, 0.6f, 0.7f, 1.0f}) {
  return {.name = "part", .shape = shape, .size = size, .color = color};
}

Pose pose(Eigen::Vector3f position, Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity()) {
  return {.position = position, .orientation = orientation};
}

// A plane (normal +z in its frame) turned to face a camera at the origin that looks along +z.
const Eigen::Quaternionf kFacingCamera(Eigen::AngleAxisf(static_cast<float>(std::numbers::pi),
                                                         Eigen::Vector3f::UnitX()));

CameraImage render(const std::vector<core::BodyVisual>& visuals, const std::vector<Pose>& poses,
                   const CameraIntrinsics& k = seedIntrinsics(), const Pose& camera = Pose{}) {
  CameraGeometry geometry(visuals);
  geometry.setPoses(poses);
  CameraRasterizer rasterizer;
  CameraImage image;
  rasterizer.render(geometry, camera, k, CameraShading{}, image);
  return image;
}

// Where the pixel's ray meets a box (full extents `size`, pose `box`, camera at the origin): the
// z-depth of the entry point, or nothing; `grow` enlarges the box on every side (m).
std::optional<double> rayBox(const Eigen::Vector3d& ray, const Eigen::Vector3d& size, const Pose& box, double grow) {
  const Eigen::Matrix3d r = box.orientation.cast<double>().toRotationMatrix();
  const Eigen::Vector3d origin = r.transpose() * (-box.position.cast<double>());
  const Eigen::Vector3d direction = r.transpose() * ray;
  double enter = -1e30, exit = 1e30;
  for (int a = 0; a < 3; ++a) {
    const double h = 0.5 * size[a] + grow;
    if (std::abs(direction[a]) < 1e-15) {
      if (std::abs(origin[a]) > h) return std::nullopt;
      continue;
    }
    double t1 = (-h - origin[a]) / direction[a], t2 = (h - origin[a]) / direction[a];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
  }
  if (enter > exit || enter <= 0.0) return std::nullopt;
  return enter;
}

TEST(CameraRasterizer, PlaneFacingTheCameraHasItsDistanceAtEveryPixel) {
  const CameraImage image = render({visual(Shape::Plane, {1, 1, 0})}, {pose({0, 0, 0.7f}, kFacingCamera)});
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 64);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      EXPECT_NEAR(image.depthAt(c, r), 0.7, 1e-6) << c << ", " << r;
      EXPECT_EQ(image.maskAt(c, r), 0);
    }
}

TEST(CameraRasterizer, NothingInViewIsFarAndUnmasked) {
  // The plane behind the camera, facing it: nothing in front.
  const CameraImage image = render({visual(Shape::Plane, {1, 1, 0})}, {pose({0, 0, -0.5f})});
  for (std::size_t i = 0; i < image.depth.size(); ++i) {
    EXPECT_EQ(image.depth[i], 2.0f);
    EXPECT_EQ(image.mask[i], -1);
  }
}

TEST(CameraRasterizer, TiltedPlaneHasTheAnalyticDepthAndIsEmptyBeyondFar) {
  // A plane through (0, 0, 0.5) whose normal leans 70° away from the optical axis (so rays towards
  // one edge of the image run nearly parallel to it and end beyond the far plane).
  const Eigen::Quaternionf tilt(
      Eigen::AngleAxisf(static_cast<float>(70.0 * std::numbers::pi / 180.0), Eigen::Vector3f::UnitX()));
  const Eigen::Quaternionf orientation = tilt * kFacingCamera;
  const CameraImage image = render({visual(Shape::Plane, {1, 1, 0})}, {pose({0, 0, 0.5f}, orientation)});
  const Eigen::Vector3d normal = (orientation * Eigen::Vector3f::UnitZ()).cast<double>();
  const double offset = normal.dot(Eigen::Vector3d(0, 0, 0.5));
  const CameraIntrinsics k = seedIntrinsics();
  int seen = 0, beyondFar = 0;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      const Eigen::Vector3d ray = pixelRay(k, c, r);
      const double z = offset / normal.dot(ray);
      if (z > 0.0 && z < k.far - 1e-4) {
        EXPECT_NEAR(image.depthAt(c, r), z, 1e-6 * z) << c << ", " << r;
        EXPECT_EQ(image.maskAt(c, r), 0);
        ++seen;
      } else if (z <= 0.0 || z > k.far + 1e-4) {
        EXPECT_EQ(image.depthAt(c, r), static_cast<float>(k.far));
        EXPECT_EQ(image.maskAt(c, r), -1);
        ++beyondFar;
      }
    }
  EXPECT_GT(seen, 1000);
  EXPECT_GT(beyondFar, 100);
}

TEST(CameraRasterizer, PlaneCrossingTheNearPlaneIsClippedThere) {
  // A plane leaning 60° whose near part is closer than the near plane (0.02 m): those pixels see
  // nothing, the others the plane's exact depth. Its 1000 m quad reaches behind the camera.
  CameraIntrinsics k = seedIntrinsics();
  k.near = 0.05;
  const Eigen::Quaternionf tilt(Eigen::AngleAxisf(static_cast<float>(std::numbers::pi / 3), Eigen::Vector3f::UnitX()));
  const Eigen::Quaternionf orientation = tilt * kFacingCamera;
  const CameraImage image = render({visual(Shape::Plane, {1, 1, 0})}, {pose({0, 0, 0.06f}, orientation)}, k);
  const Eigen::Vector3d normal = (orientation * Eigen::Vector3f::UnitZ()).cast<double>();
  const double offset = normal.dot(Eigen::Vector3d(0, 0, 0.06));
  int clipped = 0, seen = 0;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      const double z = offset / normal.dot(pixelRay(k, c, r));
      if (z > 0.0 && z < k.near - 1e-5) {
        EXPECT_EQ(image.maskAt(c, r), -1) << c << ", " << r;
        ++clipped;
      } else if (z > k.near + 1e-5 && z < k.far - 1e-4) {
        EXPECT_NEAR(image.depthAt(c, r), z, 1e-6 * z) << c << ", " << r;
        ++seen;
      }
    }
  EXPECT_GT(clipped, 100);
  EXPECT_GT(seen, 100);
}

TEST(CameraRasterizer, BoxAtAKnownPoseHasExactDepthsAndItsMaskOverTheFloor) {
  // A turned box in front of a backdrop plane; every pixel is compared with a ray-box intersection.
  const Eigen::Vector3f size(0.12f, 0.2f, 0.06f);
  const Eigen::Quaternionf turn(Eigen::AngleAxisf(0.4f, Eigen::Vector3f(1, 2, 0.5f).normalized()));
  const Pose box = pose({0.03f, -0.02f, 0.45f}, turn);
  const CameraImage image =
      render({visual(Shape::Plane, {1, 1, 0}), visual(Shape::Box, size)}, {pose({0, 0, 1.2f}, kFacingCamera), box});
  const CameraIntrinsics k = seedIntrinsics();
  int onBox = 0, ambiguous = 0;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      const Eigen::Vector3d ray = pixelRay(k, c, r);
      const auto inner = rayBox(ray, size.cast<double>(), box, -1e-5);
      const auto outer = rayBox(ray, size.cast<double>(), box, 1e-5);
      if (inner.has_value() != outer.has_value()) {
        ++ambiguous;  // the ray grazes an edge of the silhouette
        continue;
      }
      if (inner) {
        const double z = *rayBox(ray, size.cast<double>(), box, 0.0);
        EXPECT_NEAR(image.depthAt(c, r), z, 2e-6) << c << ", " << r;
        EXPECT_EQ(image.maskAt(c, r), 1) << c << ", " << r;
        ++onBox;
      } else {
        EXPECT_NEAR(image.depthAt(c, r), 1.2, 2e-6) << c << ", " << r;
        EXPECT_EQ(image.maskAt(c, r), 0) << c << ", " << r;
      }
    }
  EXPECT_GT(onBox, 300);
  EXPECT_LT(ambiguous, 5);
}

TEST(CameraRasterizer, CylinderCapIsFlatAndItsMaskIsTheInscribedDisc) {
  // A cylinder whose axis points at the camera: its cap at z = 0.45 faces it.
  const float radius = 0.05f, length = 0.1f;
  const CameraImage image = render({visual(Shape::Cylinder, {radius, length, 0})}, {pose({0.01f, 0.0f, 0.5f})});
  const CameraIntrinsics k = seedIntrinsics();
  const double inscribed = radius * std::cos(std::numbers::pi / kCameraRoundSegments);
  int onCap = 0;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      const Eigen::Vector3d hit = pixelRay(k, c, r) * 0.45;
      const double fromAxis = std::hypot(hit.x() - 0.01, hit.y());
      if (fromAxis < inscribed - 1e-4) {
        EXPECT_NEAR(image.depthAt(c, r), 0.45, 1e-6) << c << ", " << r;
        EXPECT_EQ(image.maskAt(c, r), 0);
        ++onCap;
      } else if (fromAxis > radius + 1e-4) {
        EXPECT_EQ(image.maskAt(c, r), -1) << c << ", " << r;
      }
    }
  EXPECT_GT(onCap, 100);
}

TEST(CameraRasterizer, CylinderSideIsWithinItsFacetsOfTheRoundSurface) {
  // Seen from the side (axis along the camera's x), the centre column's depth is the round surface's
  // z to within the facets' sagitta, where the rays meet the surface at less than 30° from its normal.
  const float radius = 0.04f;
  const Eigen::Quaternionf axisAlongX(
      Eigen::AngleAxisf(static_cast<float>(std::numbers::pi / 2), Eigen::Vector3f::UnitY()));
  const CameraImage image = render({visual(Shape::Cylinder, {radius, 0.2f, 0})}, {pose({0, 0, 0.4f}, axisAlongX)});
  const CameraIntrinsics k = seedIntrinsics();
  const double sagitta = radius * (1.0 - std::cos(std::numbers::pi / kCameraRoundSegments));
  for (int r = 24; r < 40; ++r) {
    // The ray (0, y, 1)·z meets the circle y² + (z − 0.4)² = r² first at the smaller root.
    const double y = pixelRay(k, 32, r).y();
    const double b = 0.4, a = 1 + y * y, disc = b * b - a * (b * b - radius * radius);
    if (disc <= 0) continue;
    const double z = (b - std::sqrt(disc)) / a;
    if (std::abs(y * z) > 0.5 * radius) continue;
    EXPECT_GE(image.depthAt(32, r), z - 1e-6) << r;
    EXPECT_LE(image.depthAt(32, r), z + 2.0 * sagitta) << r;
    EXPECT_EQ(image.maskAt(32, r), 0);
  }
}

TEST(CameraRasterizer, BackFacesAreCulled) {
  // From inside a box every face is a back face: nothing is seen.
  const CameraImage inside = render({visual(Shape::Box, {1, 1, 1})}, {pose({0, 0, 0})});
  for (std::int32_t id : inside.mask) EXPECT_EQ(id, -1);

  // One triangle: seen from its front, not from its back.
  core::BodyVisual triangle{.name = "tri", .shape = Shape::Mesh};
  triangle.meshVertices.resize(3, 3);
  triangle.meshVertices << -1, 1, 0, -1, -1, 1, 0, 0, 0;  // counter-clockwise seen from +z
  triangle.meshTriangles.resize(3, 1);
  triangle.meshTriangles << 0, 1, 2;
  const CameraImage front = render({triangle}, {pose({0, 0, 0.5f}, kFacingCamera)});
  const CameraImage back = render({triangle}, {pose({0, 0, 0.5f})});
  EXPECT_EQ(front.maskAt(32, 32), 0);
  EXPECT_NEAR(front.depthAt(32, 32), 0.5, 1e-6);
  for (std::int32_t id : back.mask) EXPECT_EQ(id, -1);
}

TEST(CameraRasterizer, NearerBodyWinsAndMaskNamesIt) {
  // Two boxes on the optical axis, the later one in the list nearer: it wins every contested pixel.
  const CameraImage image = render({visual(Shape::Box, {0.1f, 0.1f, 0.1f}), visual(Shape::Box, {0.02f, 0.02f, 0.02f})},
                                   {pose({0, 0, 0.6f}), pose({0, 0, 0.3f})});
  EXPECT_EQ(image.maskAt(32, 32), 1);
  EXPECT_NEAR(image.depthAt(32, 32), 0.29, 1e-6);
  EXPECT_EQ(image.maskAt(32, 28), 0);
  EXPECT_NEAR(image.depthAt(32, 28), 0.55, 1e-6);
}

TEST(CameraRasterizer, RgbIsFlatLambert) {
  const Eigen::Vector4f color(0.8f, 0.4f, 0.2f, 1.0f);
  CameraGeometry geometry({visual(Shape::Plane, {1, 1, 0}, color)});
  geometry.setPoses({pose({0, 0, 0.7f}, kFacingCamera)});
  CameraRasterizer rasterizer;
  CameraImage image;
  // Light along the plane's normal: full colour; light along the plane: ambient only.
  rasterizer.render(geometry, Pose{}, seedIntrinsics(), {.lightDirection = {0, 0, -1}, .ambient = 0.25}, image);
  const std::size_t centre = 3 * (32 * 64 + 32);
  EXPECT_EQ(image.rgb[centre + 0], 204);
  EXPECT_EQ(image.rgb[centre + 1], 102);
  EXPECT_EQ(image.rgb[centre + 2], 51);
  rasterizer.render(geometry, Pose{}, seedIntrinsics(), {.lightDirection = {1, 0, 0}, .ambient = 0.25}, image);
  EXPECT_EQ(image.rgb[centre + 0], 51);
  EXPECT_EQ(image.rgb[centre + 1], 26);
  EXPECT_EQ(image.rgb[centre + 2], 13);
  // Without RGB the colour buffer stays empty.
  rasterizer.render(geometry, Pose{}, seedIntrinsics(), CameraShading{}, image, false);
  EXPECT_TRUE(image.rgb.empty());
}

TEST(CameraRasterizer, RoundShapesAndHullsAreClosedOutwardMeshes) {
  // Every tessellation is closed (each edge used twice, in opposite directions) and encloses its
  // volume with outward normals (positive signed volume).
  for (Shape shape : {Shape::Box, Shape::Cylinder, Shape::Sphere, Shape::Capsule}) {
    const CameraMesh mesh = cameraMeshOf(visual(shape, {0.1f, 0.3f, 0.2f}));
    double volume = 0.0;
    // Edges keyed by their end points' positions (to 1 µm), so faces that share corners but not
    // vertex indices still count as joined.
    auto key = [&](int index) {
      const Eigen::Vector3f p = mesh.vertices.col(index) * 1e6f;
      return std::array<long, 3>{std::lround(p.x()), std::lround(p.y()), std::lround(p.z())};
    };
    std::map<std::pair<std::array<long, 3>, std::array<long, 3>>, int> edges;
    for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
      const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t)).cast<double>();
      const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t)).cast<double>();
      const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t)).cast<double>();
      volume += a.dot(b.cross(c)) / 6.0;
      for (int e = 0; e < 3; ++e) ++edges[{key(mesh.triangles(e, t)), key(mesh.triangles((e + 1) % 3, t))}];
    }
    EXPECT_GT(volume, 0.0) << static_cast<int>(shape);
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << static_cast<int>(shape);
    }
  }
  // The box is 12 triangles.
  EXPECT_EQ(cameraMeshOf(visual(Shape::Box, {0.1f, 0.3f, 0.2f})).triangles.cols(), 12);
}

}  // namespace
}  // namespace dojo::sim
