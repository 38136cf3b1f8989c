// Compound bodies: mass properties from the pieces, the body frame kept apart from the centre of
// mass, drawing, scene-file round trips and the errors for degenerate pieces.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <unistd.h>

#include "core/sim/compound_shape.h"
#include "core/sim/mass_properties.h"
#include "core/sim/scene_file.h"
#include "core/sim/scene_file_writer.h"

namespace dojo::sim {
namespace {

ShapeSpec box(float x, float y, float z) { return {ShapeKind::Box, Eigen::Vector3f(x, y, z)}; }

CompoundPiece piece(ShapeSpec shape, const Eigen::Vector3f& position,
                    const Eigen::Quaternionf& rotation = Eigen::Quaternionf::Identity()) {
  return {.shape = std::move(shape), .pose = {.position = position, .orientation = rotation}};
}

ShapeSpec compound(std::vector<CompoundPiece> pieces) {
  ShapeSpec shape{ShapeKind::Compound};
  shape.pieces = std::move(pieces);
  return shape;
}

TEST(MassProperties, AHullOfABoxMatchesTheBoxFormula) {
  // The 8 corners of a 0.2 × 0.1 × 0.4 box, shifted by (1, 2, 3).
  Eigen::Matrix3Xf corners(3, 8);
  for (int c = 0; c < 8; ++c)
    corners.col(c) = Eigen::Vector3f(c & 1 ? 1.1f : 0.9f, c & 2 ? 2.05f : 1.95f, c & 4 ? 3.2f : 2.8f);
  const MassProperties hull = massProperties({ShapeKind::ConvexMesh, Eigen::Vector3f::Zero(), corners});
  const MassProperties exact = massProperties(box(0.2f, 0.1f, 0.4f));
  EXPECT_NEAR(hull.volume, 0.2 * 0.1 * 0.4, 1e-8);
  EXPECT_NEAR((hull.centroid - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((hull.inertia - exact.inertia).norm(), 0.0, 1e-9);
  // Box: V (y² + z²) / 12 about x.
  EXPECT_NEAR(exact.inertia(0, 0), 0.008 * (0.01 + 0.16) / 12.0, 1e-10);
}

TEST(MassProperties, RoundPrimitivesFollowTheClosedForms) {
  const double pi = std::numbers::pi;
  const MassProperties sphere = massProperties({ShapeKind::Sphere, Eigen::Vector3f(0.1f, 0, 0)});
  EXPECT_NEAR(sphere.volume, 4.0 / 3.0 * pi * 1e-3, 1e-9);
  EXPECT_NEAR(sphere.inertia(2, 2), 0.4 * sphere.volume * 0.01, 1e-9);
  // A capsule of zero length is a sphere.
  const MassProperties ball = massProperties({ShapeKind::Capsule, Eigen::Vector3f(0.1f, 0, 0)});
  EXPECT_NEAR(ball.volume, sphere.volume, 1e-9);
  EXPECT_NEAR((ball.inertia - sphere.inertia).norm(), 0.0, 1e-9);
  const MassProperties cylinder = massProperties({ShapeKind::Cylinder, Eigen::Vector3f(0.1f, 0.3f, 0)});
  EXPECT_NEAR(cylinder.volume, pi * 0.01 * 0.3, 1e-9);
  EXPECT_NEAR(cylinder.inertia(0, 0), cylinder.volume * (3 * 0.01 + 0.09) / 12.0, 1e-9);
  EXPECT_NEAR(cylinder.inertia(2, 2), cylinder.volume * 0.01 / 2.0, 1e-9);
}

TEST(MassProperties, ACompoundAddsItsPiecesAboutTheCommonCentroid) {
  // Two unit-ish cubes side by side along x are one 0.2 × 0.1 × 0.1 box.
  const ShapeSpec pair = compound({piece(box(0.1f, 0.1f, 0.1f), Eigen::Vector3f(0.55f, 0, 0)),
                                   piece(box(0.1f, 0.1f, 0.1f), Eigen::Vector3f(0.65f, 0, 0))});
  const MassProperties sum = massProperties(pair);
  const MassProperties whole = massProperties(box(0.2f, 0.1f, 0.1f));
  EXPECT_NEAR(sum.volume, whole.volume, 1e-9);
  EXPECT_NEAR((sum.centroid - Eigen::Vector3d(0.6, 0, 0)).norm(), 0.0, 1e-7);
  EXPECT_NEAR((sum.inertia - whole.inertia).norm(), 0.0, 1e-9);

  // An L of a big and a small box: centroid by volume, principal axes of the rotated sum.
  const ShapeSpec ell = compound({piece(box(0.3f, 0.1f, 0.1f), Eigen::Vector3f::Zero()),
                                  piece(box(0.1f, 0.1f, 0.2f), Eigen::Vector3f(0.1f, 0, 0.15f))});
  const PrincipalFrame frame = principalFrame(ell);
  const double v1 = 0.003, v2 = 0.002;
  EXPECT_NEAR(frame.volume, v1 + v2, 1e-9);
  EXPECT_NEAR(frame.pose.position.x(), v2 * 0.1 / (v1 + v2), 1e-6);
  EXPECT_NEAR(frame.pose.position.z(), v2 * 0.15 / (v1 + v2), 1e-6);
  // The inertia turned into the principal frame is diagonal with the moments on it.
  const Eigen::Matrix3d r = frame.pose.orientation.toRotationMatrix().cast<double>();
  const Eigen::Matrix3d inPrincipal = r.transpose() * massProperties(ell).inertia * r;
  EXPECT_NEAR((inPrincipal - Eigen::Matrix3d(frame.moments.asDiagonal())).norm(), 0.0, 1e-8);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-5);
}

// A body on a floor: a 0.1 m base plate plus a block at `offset` (body frame), resting on the plate.
int addTee(World& world, float offset) {
  world.addBody({.name = "floor",
                 .shape = {ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)},
                 .material = {.friction = 1.0f},
                 .collisionGroup = collision::kStatic});
  BodySpec spec{.name = "tee",
                .shape = compound({piece(box(0.1f, 0.1f, 0.02f), Eigen::Vector3f::Zero()),
                                   piece(box(0.06f, 0.06f, 0.06f), Eigen::Vector3f(offset, 0, 0.04f))}),
                .material = {.friction = 1.0f},
                .mass = 0.5f};
  spec.pose.position = Eigen::Vector3f(0, 0, 0.0105f);
  return world.addBody(spec);
}

TEST(CompoundBody, ItRestsOnItsCentreOfMassAndReportsItsBodyFrame) {
  // Block centred over the plate: it stays upright, and the body frame is where the file put it.
  World upright;
  int b = addTee(upright, 0.02f);
  EXPECT_NEAR((upright.bodyPose(b).position - Eigen::Vector3f(0, 0, 0.0105f)).norm(), 0.0, 1e-6);
  for (int i = 0; i < 240; ++i) upright.step();
  EXPECT_NEAR(upright.bodyPose(b).position.z(), 0.01, 0.003);
  EXPECT_GT((upright.bodyPose(b).orientation * Eigen::Vector3f::UnitZ()).z(), 0.9999f);
  // Block beyond the plate: the centre of mass (x = 0.062) is outside the support, so it tips.
  World tipping;
  b = addTee(tipping, 0.12f);
  for (int i = 0; i < 240; ++i) tipping.step();
  // (It turns until the block meets the floor, about 8°.)
  EXPECT_LT((tipping.bodyPose(b).orientation * Eigen::Vector3f::UnitZ()).z(), 0.995f);
  // Poses for drawing are body frames too.
  std::vector<Pose> poses;
  tipping.poses(poses);
  EXPECT_EQ(poses[1].position, tipping.bodyPose(b).position);
  // Moving the body puts its body frame where asked.
  Pose moved;
  moved.position = Eigen::Vector3f(0.3f, 0.2f, 0.5f);
  moved.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()));
  tipping.setBodyPose(b, moved);
  EXPECT_NEAR((tipping.bodyPose(b).position - moved.position).norm(), 0.0, 1e-6);
  EXPECT_NEAR(tipping.bodyPose(b).orientation.angularDistance(moved.orientation), 0.0, 1e-5);
}

TEST(CompoundBody, ItIsDrawnAsOneMeshOfEveryPiece) {
  const ShapeSpec shape =
      compound({piece(box(0.1f, 0.1f, 0.02f), Eigen::Vector3f::Zero()),
                piece({ShapeKind::Cylinder, Eigen::Vector3f(0.02f, 0.1f, 0)}, Eigen::Vector3f(0, 0, 0.06f))});
  const core::BodyVisual visual = shapeVisual(shape, "tee", Eigen::Vector4f::Ones());
  EXPECT_EQ(visual.shape, core::BodyVisual::Shape::Mesh);
  // A box is 12 triangles; the cylinder's 16-gon prism 2·14 + 16·2 = 60.
  EXPECT_EQ(visual.meshTriangles.cols(), 12 + 60);
  EXPECT_LT(visual.meshTriangles.maxCoeff(), visual.meshVertices.cols());
  EXPECT_NEAR(visual.size.x(), 0.1f, 1e-6f);
  EXPECT_NEAR(visual.size.z(), 0.01f + 0.06f + 0.05f, 1e-6f);
}

// A tray of six convex pieces (gripper-spec §1.3: base, four sloped walls, an inner wall).
const char* kTrayScene = R"(gravity: [0, 0, -9.81]
time_step: 0.004166667
solver_iterations: 150
bodies:
  - {name: floor, shape: plane, size: [2, 2], static: true}
  - name: tray
    shape: compound
    static: true
    friction: 0.5
    position: [0, 0.075, 0.01]
    rotation: {rpy_deg: [0, 0, 180]}
    pieces:
      - {shape: box, size: [0.5, 0.53, 0.02]}
      - {shape: convex_mesh, position: [0.3, 0, 0.08], vertices: [[-0.05, -0.3, -0.08], [-0.03, -0.3, -0.08], [0.05, -0.36, 0.08], [0.07, -0.36, 0.08], [-0.05, 0.3, -0.08], [-0.03, 0.3, -0.08], [0.05, 0.36, 0.08], [0.07, 0.36, 0.08]]}
      - {shape: convex_mesh, position: [-0.3, 0, 0.08], rotation: {rpy_deg: [0, 0, 180]}, vertices: [[-0.05, -0.3, -0.08], [-0.03, -0.3, -0.08], [0.05, -0.36, 0.08], [0.07, -0.36, 0.08], [-0.05, 0.3, -0.08], [-0.03, 0.3, -0.08], [0.05, 0.36, 0.08], [0.07, 0.36, 0.08]]}
      - {shape: convex_mesh, position: [0, 0.3, 0.08], rotation: {rpy_deg: [0, 0, 90]}, vertices: [[-0.05, -0.3, -0.08], [-0.03, -0.3, -0.08], [0.05, -0.36, 0.08], [0.07, -0.36, 0.08], [-0.05, 0.3, -0.08], [-0.03, 0.3, -0.08], [0.05, 0.36, 0.08], [0.07, 0.36, 0.08]]}
      - {shape: convex_mesh, position: [0, -0.3, 0.08], rotation: {rpy_deg: [0, 0, -90]}, vertices: [[-0.05, -0.3, -0.08], [-0.03, -0.3, -0.08], [0.05, -0.36, 0.08], [0.07, -0.36, 0.08], [-0.05, 0.3, -0.08], [-0.03, 0.3, -0.08], [0.05, 0.36, 0.08], [0.07, 0.36, 0.08]]}
      - {shape: box, size: [0.02, 0.4, 0.05], position: [0.1, 0, 0.035], rotation: {rpy_deg: [0, 20, 0]}}
  - name: rock
    shape: compound
    mass: 0.09
    position: [0, 0.05, 0.2]
    pieces:
      - {shape: convex_mesh, vertices: [[0, 0, 0], [0.03, 0, 0], [0, 0.03, 0], [0, 0, 0.03]]}
      - {shape: sphere, size: 0.015, position: [0.02, 0.01, 0.01]}
      - {shape: capsule, size: [0.008, 0.02], position: [-0.01, 0, 0.02], rotation: {quaternion: [0.9238795, 0.3826834, 0, 0]}}
)";

// Field-by-field equality of the compound parts of two bodies.
void expectSamePieces(const BodySpec& a, const BodySpec& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.shape.kind, b.shape.kind);
  EXPECT_EQ(a.shape.size, b.shape.size);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.pose.position, b.pose.position);
  EXPECT_EQ(a.pose.orientation.coeffs(), b.pose.orientation.coeffs());
  ASSERT_EQ(a.shape.pieces.size(), b.shape.pieces.size());
  for (std::size_t k = 0; k < a.shape.pieces.size(); ++k) {
    const CompoundPiece& x = a.shape.pieces[k];
    const CompoundPiece& y = b.shape.pieces[k];
    EXPECT_EQ(x.shape.kind, y.shape.kind) << k;
    EXPECT_EQ(x.shape.size, y.shape.size) << k;
    ASSERT_EQ(x.shape.vertices.cols(), y.shape.vertices.cols()) << k;
    EXPECT_EQ(x.shape.vertices, y.shape.vertices) << k;
    EXPECT_EQ(x.pose.position, y.pose.position) << k;
    EXPECT_EQ(x.pose.orientation.coeffs(), y.pose.orientation.coeffs()) << k;
  }
}

TEST(CompoundBody, ScenesWithCompoundsRoundTripThroughSaveAndLoad) {
  const SceneDescription scene = parseSceneText(kTrayScene, "tray.yaml");
  ASSERT_EQ(scene.bodies.size(), 3u);
  EXPECT_EQ(scene.world.solverIterations, 150);
  EXPECT_EQ(scene.bodies[1].shape.pieces.size(), 6u);
  EXPECT_EQ(scene.bodies[2].shape.pieces.size(), 3u);
  // Save atomically to a file, load it back: equal to the bit, and writing again gives the same text.
  const auto path = std::filesystem::temp_directory_path() / ("dojo_compound_" + std::to_string(::getpid()) + ".yaml");
  saveSceneFile(scene, path);
  const SceneDescription back = loadSceneFile(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.bodies.size(), scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) expectSamePieces(scene.bodies[i], back.bodies[i]);
  EXPECT_EQ(sceneToYaml(back), sceneToYaml(scene));
  EXPECT_NE(sceneToYaml(scene).find("shape: compound, pieces: [{shape: box, size: [0.5, 0.53, 0.02]"),
            std::string::npos)
      << sceneToYaml(scene);

  // The world built from it: the rock falls into the tray and comes to rest on its base.
  World world(scene.world);
  buildWorld(scene, world);
  const int rock = world.findBody("rock");
  for (int i = 0; i < 480; ++i) world.step();
  EXPECT_GT(world.bodyPose(rock).position.z(), 0.015f);
  EXPECT_LT(world.bodyPose(rock).position.z(), 0.08f);
  EXPECT_LT(world.bodyLinearVelocity(rock).norm(), 0.02f);
  EXPECT_EQ(world.visuals()[1].shape, core::BodyVisual::Shape::Mesh);
}

// The line and key of the error a compound body with these pieces (from line 3) raises.
std::pair<int, std::string> pieceError(const std::string& pieces) {
  try {
    parseSceneText("bodies:\n  - name: rock\n    shape: compound\n    mass: 1\n    pieces:\n" + pieces, "bad.yaml");
  } catch (const core::InputError& e) {
    return {e.where().line, e.where().key};
  }
  ADD_FAILURE() << "no error for " << pieces;
  return {};
}

TEST(CompoundBody, DegeneratePiecesAreRefusedWithLineAndKey) {
  const std::string good = "      - {shape: box, size: [0.1, 0.1, 0.1]}\n";
  // Coplanar points, too few points: no volume.
  EXPECT_EQ(pieceError(good + "      - {shape: convex_mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}\n"),
            (std::pair<int, std::string>{7, "bodies[0].pieces[1].vertices"}));
  EXPECT_EQ(pieceError("      - {shape: convex_mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}\n"),
            (std::pair<int, std::string>{6, "bodies[0].pieces[0].vertices"}));
  // Zero-size primitives.
  EXPECT_EQ(pieceError(good + good + "      - {shape: box, size: [0.1, 0, 0.1]}\n"),
            (std::pair<int, std::string>{8, "bodies[0].pieces[2].size"}));
  EXPECT_EQ(pieceError("      - {shape: cylinder, size: [0.1, 0]}\n"),
            (std::pair<int, std::string>{6, "bodies[0].pieces[0].size"}));
  // Shapes that are not pieces, unknown keys, wrong geometry keys.
  EXPECT_EQ(pieceError("      - {shape: plane, size: [1, 1]}\n").second, "bodies[0].pieces[0].shape");
  EXPECT_EQ(pieceError("      - {shape: compound}\n").second, "bodies[0].pieces[0].shape");
  EXPECT_EQ(pieceError("      - {shape: box, size: [0.1, 0.1, 0.1], mass: 2}\n").second, "bodies[0].pieces[0].mass");
  EXPECT_EQ(pieceError("      - {shape: box, vertices: [[0, 0, 0]]}\n").second, "bodies[0].pieces[0].vertices");
  EXPECT_EQ(pieceError("      - {shape: box}\n").second, "bodies[0].pieces[0].size");
  EXPECT_EQ(pieceError("      []\n").second, "bodies[0].pieces");
  // A compound without pieces, or with a size; pieces on another shape.
  auto bodyError = [](const std::string& body) {
    try {
      parseSceneText("bodies:\n  - {name: rock, mass: 1, " + body + "}\n", "bad.yaml");
    } catch (const core::InputError& e) {
      return e.where().key;
    }
    return std::string("no error");
  };
  EXPECT_EQ(bodyError("shape: compound"), "bodies[0].pieces");
  EXPECT_EQ(bodyError("shape: compound, size: [1, 1, 1], pieces: [{shape: sphere, size: 0.1}]"), "bodies[0].size");
  EXPECT_EQ(bodyError("shape: box, size: [1, 1, 1], pieces: [{shape: sphere, size: 0.1}]"), "bodies[0].pieces");
  // A compound made in code with a flat piece is refused by the world too.
  World world;
  BodySpec flat{.name = "flat", .shape = compound({piece(box(0.1f, 0.0f, 0.1f), Eigen::Vector3f::Zero())}), .mass = 1};
  EXPECT_THROW(world.addBody(flat), std::invalid_argument);
}

TEST(CompoundBody, RobotLinksCannotBeCompound) {
  World world;
  RobotSpec spec;
  spec.links.push_back({.name = "odd", .shape = compound({piece(box(0.1f, 0.1f, 0.1f), Eigen::Vector3f::Zero())})});
  EXPECT_THROW(world.addRobot(spec), std::invalid_argument);
}

}  // namespace
}  // namespace dojo::sim
