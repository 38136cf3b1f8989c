// DragMath, EditGizmo and the gizmo meshes: ray–plane and ray–axis geometry, snapping, yaw,
// rigid carrying, handle picking in pixels and the cone/torus meshes (no OpenGL).

#include <QtTest>

#include <cmath>

#include "widgets/viewport/drag_math.h"
#include "widgets/viewport/edit_gizmo.h"
#include "widgets/viewport/primitive_meshes.h"
#include "widgets/viewport/scene_draw_list.h"

using dojo::core::Pose;
using dojo::widgets::DragMath;
using dojo::widgets::EditGizmo;
using dojo::widgets::GizmoHandle;
using dojo::widgets::GizmoView;
using dojo::widgets::OrbitCamera;
using dojo::widgets::PrimitiveMeshes;
using dojo::widgets::Ray;

namespace {

constexpr float kPi = 3.14159265f;

bool near(float a, float b, float tolerance = 1e-4f) { return std::fabs(a - b) < tolerance; }
bool near(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float tolerance = 1e-4f) {
  return (a - b).cwiseAbs().maxCoeff() < tolerance;
}

Eigen::Quaternionf yaw(float angle) { return Eigen::Quaternionf(Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitZ())); }

// An 800 × 600 camera 5 m from the origin at the default angles.
OrbitCamera testCamera() {
  OrbitCamera camera;
  camera.reset(Eigen::Vector3f::Zero(), 5.0f);
  camera.setViewportSize(800, 600);
  return camera;
}

}  // namespace

class ViewportEditMathTest : public QObject {
  Q_OBJECT

 private slots:
  void rayMeetsPlaneInFrontOnly() {
    const Ray down{{1, 2, 5}, {0, 0, -1}};
    const auto hit = DragMath::intersectPlane(down, {0, 0, 0.5f}, Eigen::Vector3f::UnitZ());
    QVERIFY(hit.has_value());
    QVERIFY(near(*hit, {1, 2, 0.5f}));
    // A slanted ray (not unit length) lands where the line crosses the plane.
    const Ray slanted{{0, 0, 2}, {1, 0, -2}};
    QVERIFY(near(*DragMath::intersectPlane(slanted, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()), {1, 0, 0}));
    // Parallel rays and planes behind the origin give nothing.
    QVERIFY(!DragMath::intersectPlane(Ray{{0, 0, 1}, {1, 0, 0}}, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()));
    QVERIFY(!DragMath::intersectPlane(Ray{{0, 0, 1}, {0, 0, 1}}, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()));
  }

  void closestPointOnAxisFollowsTheRay() {
    // A ray passing the x axis at x = 2, from above: the closest axis point is s = 2 from origin (0, 0, 0).
    const Ray ray{{2, -3, 4}, Eigen::Vector3f(0, 3, -4).normalized()};
    const auto s = DragMath::closestOnAxis(ray, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX());
    QVERIFY(s.has_value());
    QVERIFY(near(*s, 2.0f));
    // Shifting the axis origin shifts the parameter.
    QVERIFY(near(*DragMath::closestOnAxis(ray, {0.5f, 0, 0}, Eigen::Vector3f::UnitX()), 1.5f));
    // Skew lines: a ray along y at height 1 crossing x = −0.7 is closest to the z axis... at z = 1 only if it passes
    // it.
    const Ray skew{{-0.7f, -5, 1}, {0, 1, 0}};
    QVERIFY(near(*DragMath::closestOnAxis(skew, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()), 1.0f));
    // A ray along the axis has no single closest point.
    QVERIFY(!DragMath::closestOnAxis(Ray{{0, 0, 5}, {0, 0, -1}}, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()));
  }

  void snapRoundsToTheStepAndZeroTurnsItOff() {
    QVERIFY(near(DragMath::snap(0.123f, 0.05f), 0.1f));
    QVERIFY(near(DragMath::snap(0.126f, 0.05f), 0.15f));
    QVERIFY(near(DragMath::snap(-0.176f, 0.05f), -0.2f));
    QCOMPARE(DragMath::snap(0.123f, 0.0f), 0.123f);
    QCOMPARE(DragMath::snap(0.123f, -1.0f), 0.123f);
    // 15° rotation steps.
    QVERIFY(near(DragMath::snap(0.3f, DragMath::kYawSnapStep), kPi / 12.0f));
    QVERIFY(near(DragMath::snap(0.45f, DragMath::kYawSnapStep), kPi / 6.0f));
  }

  void yawAnglesAndWrapping() {
    QVERIFY(near(DragMath::yawAround({1, 1, 7}, {0, 0, 0}), kPi / 4));
    QVERIFY(near(DragMath::yawAround({0, -1, 0}, {1, -1, 3}), kPi));
    QVERIFY(near(DragMath::wrapAngle(3 * kPi / 2), -kPi / 2));
    QVERIFY(near(DragMath::wrapAngle(-3 * kPi / 2), kPi / 2));
    QVERIFY(near(DragMath::wrapAngle(0.25f), 0.25f));
    QVERIFY(near(DragMath::yawOf(yaw(0.7f)), 0.7f));
    QVERIFY(near(DragMath::yawOf(yaw(-2.5f)), -2.5f));
    // A tilted body keeps its heading after a quarter turn about world z.
    Pose p;
    p.position = {1, 2, 3};
    p.orientation = yaw(0.2f) * Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()));
    const Pose turned = DragMath::rotatedAboutZ(p, kPi / 2);
    QVERIFY(near(turned.position, p.position));
    QVERIFY(near(DragMath::yawOf(turned.orientation), 0.2f + kPi / 2, 1e-3f));
  }

  void carriedMovesBodiesRigidly() {
    // A robot base at (1, 0, 0) with a link 1 m further along x; the base turns 90° and moves.
    Pose from, to, link;
    from.position = {1, 0, 0};
    link.position = {2, 0, 0.5f};
    to.position = {0, 3, 0};
    to.orientation = yaw(kPi / 2);
    const Pose moved = DragMath::carried(link, from, to);
    QVERIFY(near(moved.position, {0, 4, 0.5f}));
    QVERIFY(near(DragMath::yawOf(moved.orientation), kPi / 2));
    // The owner itself lands exactly at the new pose.
    const Pose self = DragMath::carried(from, from, to);
    QVERIFY(near(self.position, to.position));
    QVERIFY(!DragMath::differs(self, to));
    // differs: a millimetre or a small turn counts, q vs −q does not.
    Pose a = to;
    a.position.x() += 1e-3f;
    QVERIFY(DragMath::differs(a, to));
    Pose b = to;
    b.orientation.coeffs() = -b.orientation.coeffs();
    QVERIFY(!DragMath::differs(b, to));
    QVERIFY(DragMath::differs(DragMath::rotatedAboutZ(to, 0.01f), to));
  }

  void segmentDistanceInPixels() {
    const Eigen::Vector2f a(0, 0), b(10, 0);
    QVERIFY(near(DragMath::distanceToSegment({5, 3}, a, b), 3.0f));
    QVERIFY(near(DragMath::distanceToSegment({-4, 3}, a, b), 5.0f));
    QVERIFY(near(DragMath::distanceToSegment({13, -4}, a, b), 5.0f));
    QVERIFY(near(DragMath::distanceToSegment({1, 1}, a, a), std::sqrt(2.0f)));
  }

  void gizmoKeepsItsScreenSize() {
    OrbitCamera camera = testCamera();
    const auto l5 = EditGizmo::worldLength(camera, Eigen::Vector3f::Zero());
    QVERIFY(l5.has_value());
    // The arrow tip lands kArrowPixels from the centre when the arrow is perpendicular to the view.
    const Eigen::Vector3f side = camera.right();
    const float pixels = (camera.project(*l5 * side) - camera.project(Eigen::Vector3f::Zero())).norm();
    QVERIFY2(near(pixels, EditGizmo::kArrowPixels, 0.5f), qPrintable(QString::number(pixels)));
    // Twice as far: twice the metres.
    camera.setDistance(10.0f);
    QVERIFY(near(*EditGizmo::worldLength(camera, Eigen::Vector3f::Zero()), 2 * *l5, 1e-3f));
    // Behind the camera: not shown.
    QVERIFY(!EditGizmo::worldLength(camera, camera.eye() + camera.forward() * -1.0f));
  }

  void gizmoPicksTheHandleUnderThePixel() {
    const OrbitCamera camera = testCamera();
    const Eigen::Vector3f centre(0.2f, -0.1f, 0.3f);
    const GizmoView view = *EditGizmo::viewAt(camera, centre);
    // Near each arrow's tip picks that arrow.
    for (GizmoHandle h : {GizmoHandle::AxisX, GizmoHandle::AxisY, GizmoHandle::AxisZ}) {
      const Eigen::Vector2f tip = camera.project(centre + 0.92f * view.length * EditGizmo::axisOf(h));
      QCOMPARE(EditGizmo::pick(camera, view, tip + Eigen::Vector2f(2, 1)), h);
    }
    // A ring point between the x and y arrows picks the ring.
    const float r = EditGizmo::kRingRatio * view.length;
    const Eigen::Vector3f ringPoint = centre + r * Eigen::Vector3f(std::cos(-2.4f), std::sin(-2.4f), 0);
    QCOMPARE(EditGizmo::pick(camera, view, camera.project(ringPoint)), GizmoHandle::YawRing);
    // The centre itself and far away pick nothing.
    QCOMPARE(EditGizmo::pick(camera, view, camera.project(centre)), GizmoHandle::None);
    QCOMPARE(EditGizmo::pick(camera, view, {3, 3}), GizmoHandle::None);
    QCOMPARE(EditGizmo::axisIndex(GizmoHandle::YawRing), -1);
    QVERIFY(EditGizmo::axisOf(GizmoHandle::None).isZero());
  }

  void gizmoDrawItemsColourTheAxesAndHighlightTheActiveOne() {
    GizmoView view{{1, 2, 3}, 0.5f, GizmoHandle::None};
    auto items = EditGizmo::drawItems(view);
    QCOMPARE(int(items.size()), 7);  // 3 shafts, 3 tips, 1 ring
    // Red x, green y, blue z shafts, pointing along their axes.
    for (int axis = 0; axis < 3; ++axis) {
      const auto& shaft = items[static_cast<std::size_t>(2 * axis)];
      QCOMPARE(shaft.mesh, dojo::widgets::MeshKind::Cylinder);
      int strongest = 0;
      shaft.color.head<3>().maxCoeff(&strongest);
      QCOMPARE(strongest, axis);
      const Eigen::Vector3f tipApex = (shaft.model * Eigen::Vector4f(0, 0, 0.5f, 1)).head<3>();
      QVERIFY(tipApex[axis] > view.centre[axis] + 0.1f);
      QCOMPARE(items[static_cast<std::size_t>(2 * axis + 1)].mesh, dojo::widgets::MeshKind::Cone);
    }
    QCOMPARE(items[6].mesh, dojo::widgets::MeshKind::Torus);
    // The active handle changes colour; the others keep theirs.
    view.active = GizmoHandle::AxisY;
    const auto active = EditGizmo::drawItems(view);
    QVERIFY(active[2].color != items[2].color);
    QVERIFY(active[0].color == items[0].color);
  }

  void coneAndTorusMeshesAreClosedAndUnit() {
    const auto cone = PrimitiveMeshes::cone(16);
    QCOMPARE(cone.triangleCount(), 32);
    float top = -1, bottom = 1, radius = 0;
    for (const auto& p : cone.positions)
      top = std::max(top, p.z()), bottom = std::min(bottom, p.z()), radius = std::max(radius, p.head<2>().norm());
    QVERIFY(near(top, 1.0f) && near(bottom, 0.0f) && near(radius, 1.0f));
    const auto torus = PrimitiveMeshes::torus(0.05f, 24, 6);
    QCOMPARE(torus.triangleCount(), 2 * 24 * 6);
    for (std::size_t i = 0; i < torus.positions.size(); ++i) {
      // Every vertex lies 0.05 from the unit circle, its normal pointing away from it.
      const Eigen::Vector3f& p = torus.positions[i];
      const Eigen::Vector3f onCircle(p.x() / p.head<2>().norm(), p.y() / p.head<2>().norm(), 0);
      QVERIFY(near((p - onCircle).norm(), 0.05f));
      QVERIFY(near(torus.normals[i].dot((p - onCircle).normalized()), 1.0f));
    }
  }

  void replaceDescriptionKeepsPosesWhenTheCountMatches() {
    dojo::widgets::SceneDrawList scene;
    dojo::core::RenderDescription d;
    d.bodies.resize(2);
    scene.setDescription(d);
    dojo::core::PoseSnapshot s;
    s.poses.resize(2);
    s.poses[1].position = {1, 2, 3};
    scene.setPoses(s);
    d.bodies[1].color = {1, 0, 0, 0.5f};
    scene.replaceDescription(d);
    QVERIFY(near(scene.pose(1).position, {1, 2, 3}));
    QCOMPARE(scene.items()[1].color.w(), 0.5f);
    // A different count starts over at identity poses.
    d.bodies.resize(3);
    scene.replaceDescription(d);
    QCOMPARE(scene.bodyCount(), 3);
    QVERIFY(scene.pose(1).position.isZero());
  }
};

QTEST_APPLESS_MAIN(ViewportEditMathTest)
#include "viewport_edit_math_test.moc"
