// PrimitiveMeshes and SceneDrawList: vertex counts, unit normals facing out, sizes as documented.

#include <QtTest>

#include <cmath>

#include "widgets/viewport/primitive_meshes.h"
#include "widgets/viewport/scene_draw_list.h"

using dojo::widgets::LineSet;
using dojo::widgets::MeshKind;
using dojo::widgets::PrimitiveMeshes;
using dojo::widgets::SceneDrawList;
using dojo::widgets::TriangleMesh;
using Shape = dojo::core::BodyVisual::Shape;

namespace {

// Every normal unit length, every index in range, and every triangle wound counter-clockwise seen
// from the side its normals point to.
void checkWellFormed(const TriangleMesh& mesh) {
  QCOMPARE(mesh.normals.size(), mesh.positions.size());
  QCOMPARE(mesh.indices.size() % 3, std::size_t{0});
  for (const auto& n : mesh.normals) QVERIFY(std::fabs(n.norm() - 1.0f) < 1e-5f);
  for (auto i : mesh.indices) QVERIFY(i < mesh.positions.size());
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    const Eigen::Vector3f face = (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    if (face.norm() < 1e-9f) continue;
    const Eigen::Vector3f n = mesh.normals[a] + mesh.normals[b] + mesh.normals[c];
    QVERIFY2(face.dot(n) > 0.0f, qPrintable(QStringLiteral("triangle %1 wound inwards").arg(t)));
  }
}

dojo::core::BodyVisual body(Shape shape, Eigen::Vector3f size) {
  dojo::core::BodyVisual b;
  b.shape = shape;
  b.size = size;
  return b;
}

}  // namespace

class ViewportMeshesTest : public QObject {
  Q_OBJECT

 private slots:
  void boxHasFlatFacesAtHalfUnit() {
    const TriangleMesh box = PrimitiveMeshes::box();
    QCOMPARE(box.vertexCount(), 24);
    QCOMPARE(box.triangleCount(), 12);
    checkWellFormed(box);
    for (int i = 0; i < box.vertexCount(); ++i) {
      QVERIFY(std::fabs(box.positions[i].cwiseAbs().maxCoeff() - 0.5f) < 1e-6f);
      // The normal is the axis of the face the vertex lies on.
      QVERIFY(std::fabs(box.positions[i].dot(box.normals[i]) - 0.5f) < 1e-6f);
    }
  }

  void sphereVerticesLieOnTheUnitRadius() {
    const int segments = 12, rings = 7;
    const TriangleMesh sphere = PrimitiveMeshes::sphere(segments, rings);
    QCOMPARE(sphere.vertexCount(), (rings + 1) * (segments + 1));
    QCOMPARE(sphere.triangleCount(), 2 * segments * (rings - 1));
    checkWellFormed(sphere);
    for (int i = 0; i < sphere.vertexCount(); ++i) {
      QVERIFY(std::fabs(sphere.positions[i].norm() - 1.0f) < 1e-5f);
      QVERIFY((sphere.normals[i] - sphere.positions[i]).norm() < 1e-5f);
    }
    QCOMPARE(PrimitiveMeshes::sphere().triangleCount(), 2 * PrimitiveMeshes::kSegments * (PrimitiveMeshes::kRings - 1));
  }

  void cylinderHasUnitRadiusAndLength() {
    const int segments = 10;
    const TriangleMesh cylinder = PrimitiveMeshes::cylinder(segments);
    // Side strip (2 per column) plus two caps (centre + ring).
    QCOMPARE(cylinder.vertexCount(), 2 * (segments + 1) + 2 * (segments + 2));
    QCOMPARE(cylinder.triangleCount(), 4 * segments);
    checkWellFormed(cylinder);
    for (int i = 0; i < cylinder.vertexCount(); ++i) {
      const Eigen::Vector3f p = cylinder.positions[i];
      const float r = p.head<2>().norm();
      QVERIFY(std::fabs(r - 1.0f) < 1e-5f || r < 1e-6f);
      QVERIFY(std::fabs(p.z()) <= 0.5f + 1e-6f);
    }
  }

  void planeIsAUnitSquareFacingUp() {
    const TriangleMesh plane = PrimitiveMeshes::plane();
    QCOMPARE(plane.vertexCount(), 4);
    QCOMPARE(plane.triangleCount(), 2);
    checkWellFormed(plane);
    for (const auto& n : plane.normals) QVERIFY((n - Eigen::Vector3f::UnitZ()).norm() < 1e-6f);
    for (const auto& p : plane.positions)
      QVERIFY(std::fabs(p.x()) == 0.5f && std::fabs(p.y()) == 0.5f && p.z() == 0.0f);
  }

  void customMeshSkipsBadTriangles() {
    Eigen::Matrix3Xf vertices(3, 4);
    vertices << 0, 1, 0, 2,  //
        0, 0, 1, 0,          //
        0, 0, 0, 0;
    Eigen::Matrix3Xi triangles(3, 3);
    triangles << 0, 0, 0,  //
        1, 1, 7,           //
        2, 3, 2;           // #1 is degenerate (collinear), #2 points past the vertices
    const TriangleMesh mesh = PrimitiveMeshes::fromTriangles(vertices, triangles);
    QCOMPARE(mesh.triangleCount(), 1);
    QCOMPARE(mesh.vertexCount(), 3);
    checkWellFormed(mesh);
    QVERIFY((mesh.normals[0] - Eigen::Vector3f::UnitZ()).norm() < 1e-6f);
  }

  void gridAxesAndEdges() {
    const LineSet grid = PrimitiveMeshes::grid(2.0f, 0.5f, 2);
    QVERIFY(grid.segmentCount() > 0);
    QCOMPARE(grid.colors.size(), grid.positions.size());
    for (const auto& p : grid.positions) QCOMPARE(p.z(), 0.0f);
    // Nine lines each way, the two through the origin split in two parts.
    QCOMPARE(grid.segmentCount(), 2 * 8 + 4);
    const LineSet axes = PrimitiveMeshes::axes(1.0f);
    QCOMPARE(axes.segmentCount(), 3);
    for (int k = 0; k < 3; ++k) QVERIFY((axes.positions[2 * k + 1] - Eigen::Vector3f::Unit(k)).norm() < 1e-6f);
    const LineSet edges = PrimitiveMeshes::boxEdges({-1, -2, -3}, {1, 2, 3}, {1, 1, 0});
    QCOMPARE(edges.segmentCount(), 12);
    float total = 0.0f;
    for (int s = 0; s < 12; ++s) total += (edges.positions[2 * s + 1] - edges.positions[2 * s]).norm();
    QVERIFY(std::fabs(total - 4.0f * (2 + 4 + 6)) < 1e-4f);
  }

  void drawListScalesUnitMeshesBySizeConvention() {
    dojo::core::RenderDescription description;
    description.bodies = {body(Shape::Box, {1, 2, 3}),
                          body(Shape::Sphere, {0.5f, 9, 9}),
                          body(Shape::Cylinder, {0.2f, 1.5f, 9}),
                          body(Shape::Capsule, {0.1f, 0.8f, 9}),
                          body(Shape::Plane, {10, 4, 9}),
                          body(Shape::Mesh, {9, 9, 9})};
    SceneDrawList list;
    list.setDescription(description);
    // One item per body, three for the capsule (cylinder + two spheres).
    QCOMPARE(list.items().size(), std::size_t{8});
    const auto& items = list.items();
    QVERIFY(items[0].mesh == MeshKind::Box);
    QVERIFY((items[0].model.diagonal().head<3>() - Eigen::Vector3f(1, 2, 3)).norm() < 1e-6f);
    QVERIFY((items[1].model.diagonal().head<3>() - Eigen::Vector3f::Constant(0.5f)).norm() < 1e-6f);
    QVERIFY((items[2].model.diagonal().head<3>() - Eigen::Vector3f(0.2f, 0.2f, 1.5f)).norm() < 1e-6f);
    QVERIFY(items[3].mesh == MeshKind::Cylinder && items[4].mesh == MeshKind::Sphere &&
            items[5].mesh == MeshKind::Sphere);
    QVERIFY(std::fabs(items[4].model(2, 3) - 0.4f) < 1e-6f && std::fabs(items[5].model(2, 3) + 0.4f) < 1e-6f);
    QVERIFY(items[6].mesh == MeshKind::Plane && items[7].mesh == MeshKind::Custom && items[7].body == 5);
    // Normal matrices undo non-uniform scaling.
    const Eigen::Matrix3f expected = items[0].model.block<3, 3>(0, 0).inverse().transpose();
    QVERIFY((items[0].normalMatrix - expected).norm() < 1e-6f);
    // Capsule bounds include the hemispheres.
    QVERIFY(std::fabs(list.localBounds(3).max().z() - 0.5f) < 1e-6f);
  }

  void drawListFollowsPosesAndSurvivesBadOnes() {
    dojo::core::RenderDescription description;
    description.bodies = {body(Shape::Box, {1, 1, 1}), body(Shape::Sphere, {1, 1, 1})};
    SceneDrawList list;
    list.setDescription(description);
    dojo::core::PoseSnapshot snapshot;
    snapshot.poses.resize(1);
    snapshot.poses[0].position = {1, 2, 3};
    snapshot.poses[0].orientation = Eigen::Quaternionf(0, 0, 0, 0);  // broken: zero quaternion
    list.setPoses(snapshot);
    QVERIFY((list.items()[0].model.col(3).head<3>() - Eigen::Vector3f(1, 2, 3)).norm() < 1e-6f);
    QVERIFY(list.items()[0].model.allFinite());
    // The body without a pose keeps the identity.
    QVERIFY(list.items()[1].model.col(3).head<3>().norm() < 1e-6f);
    // Extra poses are ignored.
    snapshot.poses.resize(5);
    list.setPoses(snapshot);
    QCOMPARE(list.poses().size(), std::size_t{2});
  }
};

QTEST_APPLESS_MAIN(ViewportMeshesTest)
#include "viewport_meshes_test.moc"
