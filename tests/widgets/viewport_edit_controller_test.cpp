// ViewportEditController without a widget: selecting targets, dragging bodies on the ground plane,
// arrows and the yaw ring (snapped and unsnapped), rigid robots, cancel, and clicks that move nothing.

#include <QtTest>

#include <cmath>

#include "widgets/viewport/body_picker.h"
#include "widgets/viewport/drag_math.h"
#include "widgets/viewport/viewport_edit_controller.h"

using dojo::core::BodyVisual;
using dojo::core::Pose;
using dojo::widgets::DragMath;
using dojo::widgets::EditGizmo;
using dojo::widgets::EditTarget;
using dojo::widgets::GizmoHandle;
using dojo::widgets::OrbitCamera;
using dojo::widgets::Ray;
using dojo::widgets::SceneDrawList;
using dojo::widgets::ViewportEditController;
using Press = ViewportEditController::Press;
using Shape = BodyVisual::Shape;

namespace {

// Bodies: a ground plane (no target), a box, a two-body robot (base box + head sphere), a fixed marker.
enum { kGround, kBox, kBase, kHead, kMarker, kBodyCount };
// Targets.
enum { kBoxTarget, kRobotTarget, kMarkerTarget };

BodyVisual body(Shape shape, Eigen::Vector3f size) {
  BodyVisual b;
  b.shape = shape;
  b.size = size;
  return b;
}

Pose at(Eigen::Vector3f position, float yaw = 0.0f) {
  Pose p;
  p.position = position;
  p.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()));
  return p;
}

bool near(float a, float b, float tolerance = 1e-4f) { return std::fabs(a - b) < tolerance; }
bool near(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float tolerance = 1e-4f) {
  return (a - b).cwiseAbs().maxCoeff() < tolerance;
}
// True when `v` is a whole multiple of `step`.
bool onGrid(float v, float step) { return near(v / step, std::round(v / step), 1e-3f); }

// Records every callback.
struct Recorder {
  std::vector<int> selected;
  std::vector<std::pair<int, Pose>> dragged;
  std::vector<std::tuple<int, Pose, Pose>> finished;
  std::vector<int> cancelled;

  ViewportEditController::Callbacks callbacks() {
    ViewportEditController::Callbacks c;
    c.selected = [this](int i) { selected.push_back(i); };
    c.dragged = [this](int i, const Pose& p) { dragged.emplace_back(i, p); };
    c.finished = [this](int i, const Pose& a, const Pose& b) { finished.emplace_back(i, a, b); };
    c.cancelled = [this](int i) { cancelled.push_back(i); };
    return c;
  }
};

}  // namespace

class ViewportEditControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    dojo::core::RenderDescription d;
    d.bodies = {body(Shape::Plane, {8, 8, 0}), body(Shape::Box, {0.5f, 0.5f, 0.5f}),
                body(Shape::Box, {0.4f, 0.4f, 0.2f}), body(Shape::Sphere, {0.15f, 0, 0}),
                body(Shape::Sphere, {0.3f, 0, 0})};
    d.bodies[kMarker].color.w() = 0.4f;
    m_scene.setDescription(d);
    dojo::core::PoseSnapshot s;
    s.poses = {at({0, 0, 0}), at({0, 0, 0.25f}), at({1.5f, 0, 0.1f}, 0.3f), at({1.6f, 0.05f, 0.35f}),
               at({-1.5f, 1, 0.3f})};
    m_scene.setPoses(s);
    m_targets = {EditTarget{{kBox}, at({0, 0, 0.25f}), true},
                 EditTarget{{kBase, kHead}, at({1.5f, 0, 0.1f}, 0.3f), true},
                 EditTarget{{kMarker}, at({-1.5f, 1, 0.3f}), false}};
    m_recorder = Recorder{};
    m_edit = ViewportEditController{};
    m_edit.setCallbacks(m_recorder.callbacks());
    m_edit.setTargets(m_targets);
    m_camera.reset({0, 0, 0.2f}, 6.0f);
    m_camera.setViewportSize(800, 600);
  }

  void pressOnABodySelectsAndDragsItOnTheGroundSnapped() {
    QCOMPARE(m_edit.snapStep(), 0.05f);
    const Eigen::Vector2f pixel = m_camera.project(m_scene.pose(kBox).position);
    QCOMPARE(m_edit.press(pixel, m_camera, m_scene), Press::Grabbed);
    QCOMPARE(m_recorder.selected, std::vector<int>{kBoxTarget});
    QCOMPARE(m_edit.selected(), int(kBoxTarget));
    QCOMPARE(m_edit.selectedBodies(), std::vector<int>{kBox});
    // Move the cursor to where the grab point would be 0.31 m along x and 0.12 m along y.
    const Ray ray = m_camera.rayThroughPixel(pixel.x(), pixel.y());
    const Eigen::Vector3f grab = ray.origin + dojo::widgets::BodyPicker::hitDistance(m_scene.description().bodies[kBox],
                                                                                     m_scene.pose(kBox), ray) *
                                                  ray.direction;
    QVERIFY(m_edit.move(m_camera.project(grab + Eigen::Vector3f(0.31f, 0.12f, 0)), false, m_camera, m_scene));
    QVERIFY(!m_recorder.dragged.empty());
    const Pose proposed = m_recorder.dragged.back().second;
    QVERIFY2(near(proposed.position, {0.3f, 0.1f, 0.25f}),
             qPrintable(QString("%1 %2").arg(proposed.position.x()).arg(proposed.position.y())));
    // The body follows live.
    QVERIFY(near(m_scene.pose(kBox).position, proposed.position));
    m_edit.release();
    QCOMPARE(int(m_recorder.finished.size()), 1);
    const auto& [index, before, after] = m_recorder.finished[0];
    QCOMPARE(index, int(kBoxTarget));
    QVERIFY(near(before.position, {0, 0, 0.25f}));
    QVERIFY(near(after.position, {0.3f, 0.1f, 0.25f}));
    QVERIFY(near(m_edit.targets()[kBoxTarget].pose.position, after.position));
    QVERIFY(!m_edit.grabbing());
  }

  void shiftDragDoesNotSnap() {
    const Eigen::Vector2f pixel = m_camera.project(m_scene.pose(kBox).position);
    QCOMPARE(m_edit.press(pixel, m_camera, m_scene), Press::Grabbed);
    QVERIFY(m_edit.move(pixel + Eigen::Vector2f(23, 7), true, m_camera, m_scene));
    const Eigen::Vector3f p = m_recorder.dragged.back().second.position;
    QVERIFY(!onGrid(p.x(), 0.05f) || !onGrid(p.y(), 0.05f));
    QVERIFY(near(p.z(), 0.25f));
  }

  void robotBodiesMoveRigidlyTogether() {
    const Eigen::Vector3f offset = m_scene.pose(kHead).position - m_scene.pose(kBase).position;
    // Grab the head: the whole robot target moves.
    const Eigen::Vector2f pixel = m_camera.project(m_scene.pose(kHead).position);
    QCOMPARE(m_edit.press(pixel, m_camera, m_scene), Press::Grabbed);
    QCOMPARE(m_edit.selected(), int(kRobotTarget));
    QVERIFY(m_edit.move(pixel + Eigen::Vector2f(-60, 25), false, m_camera, m_scene));
    const Pose base = m_recorder.dragged.back().second;
    QVERIFY(onGrid(base.position.x(), 0.05f) && onGrid(base.position.y(), 0.05f));
    QVERIFY(near(m_scene.pose(kBase).position, base.position));
    QVERIFY(near(m_scene.pose(kHead).position - m_scene.pose(kBase).position, offset));
    QVERIFY(!near(base.position, {1.5f, 0, 0.1f}));
  }

  void arrowsMoveAlongOneAxisOnly() {
    m_edit.select(kBoxTarget);
    QCOMPARE(m_recorder.selected.size(), std::size_t(0));  // select() reports nothing
    const auto view = m_edit.gizmo(m_camera);
    QVERIFY(view.has_value());
    for (GizmoHandle handle : {GizmoHandle::AxisX, GizmoHandle::AxisZ}) {
      init();
      m_edit.select(kBoxTarget);
      const Eigen::Vector3f axis = EditGizmo::axisOf(handle);
      const Eigen::Vector3f start = m_targets[kBoxTarget].pose.position;
      const Eigen::Vector2f tip = m_camera.project(start + 0.9f * view->length * axis);
      QCOMPARE(m_edit.press(tip, m_camera, m_scene), Press::Grabbed);
      QCOMPARE(m_edit.gizmo(m_camera)->active, handle);
      // Move towards the point 0.33 m further along the axis, plus a sideways wobble that must not count.
      const Eigen::Vector2f target =
          m_camera.project(start + (0.9f * view->length + 0.33f) * axis) + Eigen::Vector2f(6, -5);
      QVERIFY(m_edit.move(target, false, m_camera, m_scene));
      const Eigen::Vector3f moved = m_recorder.dragged.back().second.position;
      const int i = EditGizmo::axisIndex(handle);
      for (int k = 0; k < 3; ++k)
        if (k != i) QVERIFY2(near(moved[k], start[k]), qPrintable(QString::number(moved[k])));
      QVERIFY2(onGrid(moved[i], 0.05f), qPrintable(QString::number(moved[i])));
      QVERIFY2(near(moved[i] - start[i], 0.35f, 0.06f), qPrintable(QString::number(moved[i])));
      m_edit.release();
      QCOMPARE(m_recorder.finished.size(), std::size_t(1));
    }
  }

  void yawRingTurnsInFifteenDegreeSteps() {
    m_edit.select(kRobotTarget);
    const Pose start = m_targets[kRobotTarget].pose;
    const auto view = m_edit.gizmo(m_camera);
    QVERIFY(view.has_value());
    const float r = EditGizmo::kRingRatio * view->length;
    const auto ringPixel = [&](float angle) {
      return m_camera.project(start.position + r * Eigen::Vector3f(std::cos(angle), std::sin(angle), 0));
    };
    QCOMPARE(m_edit.press(ringPixel(-2.0f), m_camera, m_scene), Press::Grabbed);
    QCOMPARE(m_edit.gizmo(m_camera)->active, GizmoHandle::YawRing);
    // Turn the cursor by 0.75 rad in small steps: yaw = snap(0.3 + 0.75) to 15°, position unchanged.
    for (float a = -2.0f; a <= -1.25f + 1e-4f; a += 0.05f) m_edit.move(ringPixel(a), false, m_camera, m_scene);
    const Pose turned = m_recorder.dragged.back().second;
    const float yaw = DragMath::yawOf(turned.orientation);
    QVERIFY2(onGrid(yaw, DragMath::kYawSnapStep), qPrintable(QString::number(yaw)));
    QVERIFY2(near(yaw, DragMath::snap(0.3f + 0.75f, DragMath::kYawSnapStep), 1e-3f), qPrintable(QString::number(yaw)));
    QVERIFY(near(turned.position, start.position));
    // The head swings around the base's position.
    const float headRadius = (m_scene.pose(kHead).position - start.position).head<2>().norm();
    QVERIFY(near(headRadius, Eigen::Vector2f(0.1f, 0.05f).norm(), 1e-3f));
  }

  void escapeRestoresTheStartAndReportsCancel() {
    const Eigen::Vector2f pixel = m_camera.project(m_scene.pose(kHead).position);
    const Pose headBefore = m_scene.pose(kHead);
    QCOMPARE(m_edit.press(pixel, m_camera, m_scene), Press::Grabbed);
    QVERIFY(m_edit.move(pixel + Eigen::Vector2f(40, 40), false, m_camera, m_scene));
    QVERIFY(!near(m_scene.pose(kHead).position, headBefore.position));
    QVERIFY(m_edit.cancel(m_scene));
    QCOMPARE(m_recorder.cancelled, std::vector<int>{kRobotTarget});
    QVERIFY(near(m_scene.pose(kHead).position, headBefore.position));
    // The rest of the gesture does nothing, and the release reports no finish.
    QVERIFY(!m_edit.move(pixel + Eigen::Vector2f(80, 0), false, m_camera, m_scene));
    QVERIFY(!m_edit.cancel(m_scene));
    m_edit.release();
    QVERIFY(m_recorder.finished.empty());
    QVERIFY(near(m_edit.targets()[kRobotTarget].pose.position, {1.5f, 0, 0.1f}));
  }

  void clicksThatDoNotMoveReportNoDrag() {
    // Within the click slop nothing moves.
    const Eigen::Vector2f pixel = m_camera.project(m_scene.pose(kBox).position);
    QCOMPARE(m_edit.press(pixel, m_camera, m_scene), Press::Grabbed);
    QVERIFY(!m_edit.move(pixel + Eigen::Vector2f(2, 1), false, m_camera, m_scene));
    m_edit.release();
    QVERIFY(m_recorder.dragged.empty() && m_recorder.finished.empty());
    // A fixed marker is selected but not grabbed.
    QCOMPARE(m_edit.press(m_camera.project(m_scene.pose(kMarker).position), m_camera, m_scene), Press::Selected);
    QCOMPARE(m_edit.selected(), int(kMarkerTarget));
    QVERIFY(!m_edit.gizmo(m_camera).has_value());
    // The ground belongs to no target; a click there clears the selection.
    QCOMPARE(m_edit.press(m_camera.project(Eigen::Vector3f(-1, -2, 0)), m_camera, m_scene), Press::None);
    m_edit.clickEmpty();
    QCOMPARE(m_edit.selected(), -1);
    QCOMPARE(m_recorder.selected, (std::vector<int>{kBoxTarget, kMarkerTarget, -1}));
  }

  void newTargetsKeepOrClearTheSelection() {
    m_edit.select(kRobotTarget);
    m_targets[kRobotTarget].pose.position.x() = 2.0f;
    m_edit.setTargets(m_targets);
    QCOMPARE(m_edit.selected(), int(kRobotTarget));
    QVERIFY(near(m_edit.gizmo(m_camera)->centre, {2.0f, 0, 0.1f}));
    m_targets.pop_back();
    m_edit.setTargets(m_targets);
    QCOMPARE(m_edit.selected(), -1);
    m_edit.select(7);
    QCOMPARE(m_edit.selected(), -1);
    // Snap step: negative or NaN turns snapping off.
    m_edit.setSnapStep(-1.0f);
    QCOMPARE(m_edit.snapStep(), 0.0f);
    m_edit.setSnapStep(std::nanf(""));
    QCOMPARE(m_edit.snapStep(), 0.0f);
  }

  void hoverHighlightsAHandle() {
    m_edit.select(kBoxTarget);
    const auto view = m_edit.gizmo(m_camera);
    const Eigen::Vector2f tip = m_camera.project(view->centre + 0.9f * view->length * Eigen::Vector3f::UnitY());
    QVERIFY(m_edit.hover(tip, m_camera));
    QCOMPARE(m_edit.gizmo(m_camera)->active, GizmoHandle::AxisY);
    QVERIFY(!m_edit.hover(tip, m_camera));
    QVERIFY(m_edit.hover({2, 2}, m_camera));
    QCOMPARE(m_edit.gizmo(m_camera)->active, GizmoHandle::None);
    QVERIFY(m_edit.hover(tip, m_camera));
    QVERIFY(m_edit.clearHover());
    QCOMPARE(m_edit.gizmo(m_camera)->active, GizmoHandle::None);
    QVERIFY(!m_edit.clearHover());
  }

 private:
  SceneDrawList m_scene;
  std::vector<EditTarget> m_targets;
  OrbitCamera m_camera;
  ViewportEditController m_edit;
  Recorder m_recorder;
};

QTEST_APPLESS_MAIN(ViewportEditControllerTest)
#include "viewport_edit_controller_test.moc"
