// BodyPicker: ray vs. each shape at known distances, rotated poses, misses, and nearest-body picking.

#include <QtTest>

#include <cmath>

#include "widgets/viewport/body_picker.h"
#include "widgets/viewport/orbit_camera.h"
#include "widgets/viewport/scene_draw_list.h"

using dojo::core::BodyVisual;
using dojo::core::Pose;
using dojo::widgets::BodyPicker;
using dojo::widgets::Ray;
using Shape = BodyVisual::Shape;

namespace {

BodyVisual body(Shape shape, Eigen::Vector3f size, std::string name = {}) {
  BodyVisual b;
  b.shape = shape;
  b.size = size;
  b.name = std::move(name);
  return b;
}

Pose at(Eigen::Vector3f position, Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity()) {
  Pose p;
  p.position = position;
  p.orientation = orientation;
  return p;
}

const Ray kAlongX{{-5, 0, 0}, {1, 0, 0}};
const Ray kDown{{0, 0, 5}, {0, 0, -1}};

bool near(float a, float b) { return std::fabs(a - b) < 1e-4f; }

}  // namespace

class ViewportPickingTest : public QObject {
  Q_OBJECT

 private slots:
  void boxHitsAtItsFace() {
    const BodyVisual box = body(Shape::Box, {2, 1, 1});
    QVERIFY(near(BodyPicker::hitDistance(box, at({0, 0, 0}), kAlongX), 4.0f));
    // Turned a quarter around z, the long side faces y and the ray meets the short half-extent.
    const Eigen::Quaternionf quarter(Eigen::AngleAxisf(1.5707963f, Eigen::Vector3f::UnitZ()));
    QVERIFY(near(BodyPicker::hitDistance(box, at({0, 0, 0}, quarter), kAlongX), 4.5f));
    // Moved out of the ray's way.
    QCOMPARE(BodyPicker::hitDistance(box, at({0, 3, 0}), kAlongX), BodyPicker::kMiss);
    // Behind the ray's origin.
    QCOMPARE(BodyPicker::hitDistance(box, at({-9, 0, 0}), kAlongX), BodyPicker::kMiss);
    // From inside, the far face.
    QVERIFY(near(BodyPicker::hitDistance(box, at({-5, 0, 0}), kAlongX), 1.0f));
  }

  void sphereHitsAtItsRadius() {
    const BodyVisual sphere = body(Shape::Sphere, {0.5f, 0, 0});
    QVERIFY(near(BodyPicker::hitDistance(sphere, at({0, 0, 1}), kDown), 3.5f));
    QCOMPARE(BodyPicker::hitDistance(sphere, at({0, 0.6f, 1}), kDown), BodyPicker::kMiss);
    // A ray whose direction is not unit length reports t in its own units.
    const Ray slow{{0, 0, 5}, {0, 0, -2}};
    QVERIFY(near(BodyPicker::hitDistance(sphere, at({0, 0, 1}), slow), 1.75f));
  }

  void cylinderHitsSideAndCaps() {
    const BodyVisual cylinder = body(Shape::Cylinder, {0.2f, 1.0f, 0});
    QVERIFY(near(BodyPicker::hitDistance(cylinder, at({0, 0, 0}), kAlongX), 4.8f));
    QVERIFY(near(BodyPicker::hitDistance(cylinder, at({0, 0, 0}), kDown), 4.5f));
    // Beyond the length along z, the side is missed.
    QCOMPARE(BodyPicker::hitDistance(cylinder, at({0, 0, 0.7f}), kAlongX), BodyPicker::kMiss);
    // Lying along x (turned about y), the ray from the side meets its cap.
    const Eigen::Quaternionf lying(Eigen::AngleAxisf(1.5707963f, Eigen::Vector3f::UnitY()));
    QVERIFY(near(BodyPicker::hitDistance(cylinder, at({0, 0, 0}, lying), kAlongX), 4.5f));
  }

  void capsuleHitsItsHemispheres() {
    const BodyVisual capsule = body(Shape::Capsule, {0.2f, 1.0f, 0});
    QVERIFY(near(BodyPicker::hitDistance(capsule, at({0, 0, 0}), kAlongX), 4.8f));
    // The top hemisphere's pole is at length / 2 + radius.
    QVERIFY(near(BodyPicker::hitDistance(capsule, at({0, 0, 0}), kDown), 5.0f - 0.7f));
    // Just above the cylinder part, inside the hemisphere.
    QVERIFY(BodyPicker::hitDistance(capsule, at({0, 0, -0.6f}), kAlongX) < BodyPicker::kMiss);
  }

  void planeHitsInsideItsExtents() {
    const BodyVisual plane = body(Shape::Plane, {10, 4, 0});
    QVERIFY(near(BodyPicker::hitDistance(plane, at({0, 0, 0}), kDown), 5.0f));
    QCOMPARE(BodyPicker::hitDistance(plane, at({0, 2.5f, 0}), kDown), BodyPicker::kMiss);
    QCOMPARE(BodyPicker::hitDistance(plane, at({0, 0, 0}), kAlongX), BodyPicker::kMiss);
  }

  void meshHitsItsTriangles() {
    BodyVisual mesh = body(Shape::Mesh, {1, 1, 1});
    mesh.meshVertices.resize(3, 3);
    mesh.meshVertices << -1, 1, 0,  //
        -1, -1, 1,                  //
        0, 0, 0;
    mesh.meshTriangles.resize(3, 2);
    mesh.meshTriangles << 0, 0,  //
        1, 5,                    //
        2, 2;                    // the second triangle is invalid and ignored
    QVERIFY(near(BodyPicker::hitDistance(mesh, at({0, 0, 1}), kDown), 4.0f));
    QCOMPARE(BodyPicker::hitDistance(mesh, at({3, 0, 1}), kDown), BodyPicker::kMiss);
  }

  void pickReturnsTheNearestBody() {
    dojo::core::RenderDescription description;
    description.bodies = {body(Shape::Plane, {10, 10, 0}, "ground"), body(Shape::Box, {0.5f, 0.5f, 0.5f}, "low"),
                          body(Shape::Sphere, {0.25f, 0, 0}, "high"), body(Shape::Sphere, {0.25f, 0, 0}, "aside")};
    dojo::widgets::SceneDrawList scene;
    scene.setDescription(description);
    dojo::core::PoseSnapshot snapshot;
    snapshot.poses = {at({0, 0, 0}), at({0, 0, 0.25f}), at({0, 0, 1.5f}), at({2, 0, 0.25f})};
    scene.setPoses(snapshot);
    QCOMPARE(BodyPicker::pick(scene, kDown), 2);
    QCOMPARE(BodyPicker::pick(scene, Ray{{2, 0, 5}, {0, 0, -1}}), 3);
    QCOMPARE(BodyPicker::pick(scene, Ray{{4, 4, 5}, {0, 0, -1}}), 0);
    QCOMPARE(BodyPicker::pick(scene, Ray{{0, 0, 5}, {0, 0, 1}}), -1);
    // Moving the near sphere away uncovers the box below it.
    snapshot.poses[2].position = {0, 3, 1.5f};
    scene.setPoses(snapshot);
    QCOMPARE(BodyPicker::pick(scene, kDown), 1);
  }

  void cameraRayThroughProjectedCentrePicksTheBody() {
    dojo::core::RenderDescription description;
    description.bodies = {body(Shape::Box, {0.4f, 0.4f, 0.4f}), body(Shape::Sphere, {0.3f, 0, 0}),
                          body(Shape::Cylinder, {0.2f, 0.6f, 0})};
    dojo::widgets::SceneDrawList scene;
    scene.setDescription(description);
    dojo::core::PoseSnapshot snapshot;
    snapshot.poses = {at({-1, 0, 0.2f}), at({0, 0.5f, 0.3f}), at({1, 0, 0.3f})};
    scene.setPoses(snapshot);
    dojo::widgets::OrbitCamera camera;
    camera.setViewportSize(800, 600);
    camera.reset({0, 0, 0.3f}, 4.0f);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2f pixel = camera.project(snapshot.poses[static_cast<std::size_t>(i)].position);
      QCOMPARE(BodyPicker::pick(scene, camera.rayThroughPixel(pixel.x(), pixel.y())), i);
    }
    QCOMPARE(BodyPicker::pick(scene, camera.rayThroughPixel(5.0f, 5.0f)), -1);
  }
};

QTEST_APPLESS_MAIN(ViewportPickingTest)
#include "viewport_picking_test.moc"
