// ViewportWidget pushes: Ctrl+left drag on a body emits the spring (body, grabbed point in the
// body's frame, target on the camera-facing plane) while dragging and pushReleased at the end;
// a plain drag orbits instead, and pushes are off until enabled.

#include <QtTest>

#include <cmath>

#include <QSignalSpy>

#include "widgets/viewport/viewport_widget.h"

using dojo::core::BodyVisual;
using dojo::core::Pose;
using dojo::core::PushSpring;
using dojo::widgets::ViewportWidget;

Q_DECLARE_METATYPE(dojo::core::PushSpring)

namespace {

// A small marker sphere far away and one box at the origin, 0.5 m on a side, centred 0.25 m up.
dojo::core::RenderDescription scene() {
  dojo::core::RenderDescription d;
  d.bodies.push_back({.name = "marker", .shape = BodyVisual::Shape::Sphere, .size = {0.01f, 0, 0}});
  d.bodies.push_back({.name = "box", .shape = BodyVisual::Shape::Box, .size = {0.5f, 0.5f, 0.5f}});
  d.cameraTarget = {0, 0, 0.25f};
  d.cameraDistance = 4.0f;
  return d;
}

std::vector<Pose> poses() {
  Pose ground, box;
  ground.position = {50, 50, 50};
  box.position = {0, 0, 0.25f};
  return {ground, box};
}

void dragTo(QWidget* widget, const QPoint& position, Qt::KeyboardModifiers modifiers) {
  QMouseEvent move(QEvent::MouseMove, QPointF(position), widget->mapToGlobal(QPointF(position)), Qt::NoButton,
                   Qt::LeftButton, modifiers);
  QApplication::sendEvent(widget, &move);
}

QPoint toPoint(const Eigen::Vector2f& p) {
  return QPoint(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

}  // namespace

class ViewportPushTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    qRegisterMetaType<PushSpring>();
    m_view = std::make_unique<ViewportWidget>();
    m_view->resize(800, 600);
    m_view->setRenderDescription(scene());
    m_view->setPoses(dojo::core::PoseSnapshot{poses()});
  }
  // The view's camera at the widget's size (as the widget uses it for mouse events).
  dojo::widgets::OrbitCamera camera() const {
    dojo::widgets::OrbitCamera c = m_view->camera();
    c.setViewportSize(800, 600);
    return c;
  }
  void cleanup() { m_view.reset(); }

  void ctrlDragOnABodyEmitsTheSpringAndReleases() {
    m_view->setPushEnabled(true);
    m_view->setPushSpring(250.0, 80.0);
    std::vector<PushSpring> springs;
    connect(m_view.get(), &ViewportWidget::pushMoved, this, [&](const PushSpring& s) { springs.push_back(s); });
    QSignalSpy released(m_view.get(), &ViewportWidget::pushReleased);
    const float yaw = m_view->camera().yaw();
    const QPoint start = toPoint(camera().project(Eigen::Vector3f(0, 0, 0.25f)));
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::ControlModifier, start);
    QCOMPARE(int(springs.size()), 1);
    QCOMPARE(springs[0].body, 1);
    QCOMPARE(springs[0].stiffness, 250.0);
    QCOMPARE(springs[0].maxForce, 80.0);
    // The grabbed point is on the box's surface, in its frame (within the 0.25 m half extents).
    QVERIFY(springs[0].localAnchor.cwiseAbs().maxCoeff() <= 0.2501f);
    QVERIFY(std::fabs(springs[0].localAnchor.cwiseAbs().maxCoeff() - 0.25f) < 1e-3f);
    for (int step = 1; step <= 4; ++step) dragTo(m_view.get(), start + QPoint(20 * step, 0), Qt::ControlModifier);
    QVERIFY(springs.size() >= 5u);
    QCOMPARE(m_view->currentPush().body, 1);
    // Dragging right moves the target along the camera's right vector, on the grab plane.
    const Eigen::Vector3f moved = springs.back().target - springs.front().target;
    QVERIFY(moved.dot(camera().right()) > 0.1f);
    QVERIFY(std::fabs(moved.dot(camera().forward())) < 1e-4f);
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::ControlModifier, start + QPoint(80, 0));
    QCOMPARE(released.count(), 1);
    QCOMPARE(m_view->currentPush().body, -1);
    // The camera stayed where it was.
    QCOMPARE(m_view->camera().yaw(), yaw);
  }

  void ctrlDragOnNothingOrWhenDisabledPushesNothing() {
    QSignalSpy moved(m_view.get(), &ViewportWidget::pushMoved);
    const QPoint box = toPoint(camera().project(Eigen::Vector3f(0, 0, 0.25f)));
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::ControlModifier, box);
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::ControlModifier, box);
    QCOMPARE(moved.count(), 0);  // not enabled
    m_view->setPushEnabled(true);
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::ControlModifier, QPoint(5, 5));  // the sky
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::ControlModifier, QPoint(5, 5));
    QCOMPARE(moved.count(), 0);
  }

 private:
  std::unique_ptr<ViewportWidget> m_view;
};

QTEST_MAIN(ViewportPushTest)
#include "viewport_push_test.moc"
