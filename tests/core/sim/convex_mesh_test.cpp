// Convex mesh bodies: the hull mesh for drawing, a falling hull that comes to rest on a plane at
// the height its lowest points allow, and bad vertex lists refused with their line and key.
#include <gtest/gtest.h>

#include "core/sim/convex_hull.h"
#include "core/sim/scene_file.h"

namespace dojo::sim {
namespace {

// The 8 corners of a cube of half size h plus its centre (an interior point the hull drops).
Eigen::Matrix3Xf cubePoints(float h) {
  Eigen::Matrix3Xf p(3, 9);
  for (int i = 0; i < 8; ++i) p.col(i) = Eigen::Vector3f(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  p.col(8).setZero();
  return p;
}

TEST(ConvexMesh, CubeHullIsTwelveOutwardTriangles) {
  const HullMesh mesh = convexHullMesh(cubePoints(0.05f));
  EXPECT_EQ(mesh.vertices.cols(), 8);
  ASSERT_EQ(mesh.triangles.cols(), 12);
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3f a = mesh.vertices.col(mesh.triangles(0, t)), b = mesh.vertices.col(mesh.triangles(1, t)),
                          c = mesh.vertices.col(mesh.triangles(2, t));
    // Outward: the normal points away from the centre (the origin).
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0f) << "triangle " << t;
  }
  // Coplanar points have no hull.
  Eigen::Matrix3Xf flat = cubePoints(0.05f);
  flat.row(2).setZero();
  EXPECT_FALSE(pointsSpanVolume(flat));
  EXPECT_EQ(convexHullMesh(flat).triangles.cols(), 0);
}

TEST(ConvexMesh, TetrahedronAndCubeFallAndRestOnThePlane) {
  const SceneDescription scene = parseSceneText(R"(bodies:
  - {name: floor, shape: plane, size: [2, 2], static: true}
  - {name: tetra, shape: convex_mesh, vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]], mass: 0.2,
     position: [0, 0, 0.5]}
  - {name: cube, shape: convex_mesh, mass: 0.5, position: [1, 0, 0.3],
     vertices: [[-0.05, -0.05, -0.05], [0.05, -0.05, -0.05], [-0.05, 0.05, -0.05], [0.05, 0.05, -0.05],
                [-0.05, -0.05, 0.05], [0.05, -0.05, 0.05], [-0.05, 0.05, 0.05], [0.05, 0.05, 0.05]]}
)",
                                                "hull.yaml");
  EXPECT_TRUE(scene.bodies[2].shape.size.isApprox(Eigen::Vector3f::Constant(0.1f)));
  World world(scene.world);
  buildWorld(scene, world);
  for (int i = 0; i < 480; ++i) world.step();
  // The tetrahedron lands on its base face (z = 0 in its frame), the cube on a face.
  EXPECT_NEAR(world.bodyPose(1).position.z(), 0.0f, 0.005f);
  EXPECT_NEAR(world.bodyPose(2).position.z(), 0.05f, 0.005f);
  EXPECT_LT(world.bodyLinearVelocity(1).norm(), 0.01f);
  EXPECT_LT(world.bodyLinearVelocity(2).norm(), 0.01f);
  // Drawn as a mesh of the hull.
  const auto visuals = world.visuals();
  EXPECT_EQ(visuals[1].shape, core::BodyVisual::Shape::Mesh);
  EXPECT_EQ(visuals[1].meshVertices.cols(), 4);
  EXPECT_EQ(visuals[1].meshTriangles.cols(), 4);
}

// The line and key of the error a bad body entry (on line 2) raises.
std::pair<int, std::string> errorOf(const std::string& body) {
  try {
    parseSceneText("bodies:\n  - {name: rock, shape: convex_mesh, mass: 1, " + body + "}\n", "bad.yaml");
  } catch (const core::InputError& e) {
    return {e.where().line, e.where().key};
  }
  ADD_FAILURE() << "no error for " << body;
  return {};
}

TEST(ConvexMesh, BadVerticesAreRefusedWithLineAndKey) {
  const std::pair<int, std::string> vertices{2, "bodies[0].vertices"};
  EXPECT_EQ(errorOf("vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]"), vertices);             // too few
  EXPECT_EQ(errorOf("vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]"), vertices);  // coplanar
  EXPECT_EQ(errorOf("vertices: 3"), vertices);                                             // not a list
  EXPECT_EQ(errorOf("vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, .nan]]"),
            (std::pair<int, std::string>{2, "bodies[0].vertices[3]"}));  // not finite
  EXPECT_EQ(errorOf("vertices: [[0, 0, 0], [1, 0], [0, 1, 0], [0, 0, 1]]"),
            (std::pair<int, std::string>{2, "bodies[0].vertices[1]"}));  // not 3 numbers
  EXPECT_EQ(errorOf("size: [1, 1, 1], vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]"),
            (std::pair<int, std::string>{2, "bodies[0].size"}));
  EXPECT_EQ(errorOf("size: [1, 1, 1]"), (std::pair<int, std::string>{2, "bodies[0].size"}));
  EXPECT_EQ(errorOf("position: [0, 0, 0]").second, "bodies[0].vertices");  // missing
  // More than 1000 points.
  std::string many = "vertices: [[0, 0, 1]";
  for (int i = 0; i < 1000; ++i) many += ", [" + std::to_string(i) + ", " + std::to_string(i % 7) + ", 0]";
  EXPECT_EQ(errorOf(many + "]"), vertices);
  // Vertices on another shape.
  try {
    parseSceneText("bodies:\n  - {name: b, shape: box, size: [1, 1, 1], mass: 1, vertices: [[0, 0, 0]]}\n", "bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "bodies[0].vertices");
  }
}

}  // namespace
}  // namespace dojo::sim
