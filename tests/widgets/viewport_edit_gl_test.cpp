// ViewportWidget edit mode under a real OpenGL context (Xvfb): dragging a box with the mouse
// (snapped), an arrow drag along one axis, Escape, the scene-replacing API, and a screenshot of the
// gizmo with a translucent marker and a warning highlight.

#include <QtTest>

#include <cmath>

#include <QDir>
#include <QImage>
#include <QSignalSpy>

#include "widgets/viewport/drag_math.h"
#include "widgets/viewport/edit_gizmo.h"
#include "widgets/viewport/viewport_widget.h"

using dojo::core::BodyVisual;
using dojo::core::Pose;
using dojo::widgets::EditGizmo;
using dojo::widgets::EditTarget;
using dojo::widgets::ViewportWidget;
using Shape = BodyVisual::Shape;

namespace {

// Bodies: ground, two boxes, a translucent marker sphere. Targets: the boxes and the marker.
enum { kGround, kRedBox, kBlueBox, kMarker, kBodyCount };
enum { kRedTarget, kBlueTarget, kMarkerTarget };

BodyVisual body(Shape shape, Eigen::Vector3f size, Eigen::Vector4f color) {
  BodyVisual b;
  b.name = "body";
  b.shape = shape;
  b.size = size;
  b.color = color;
  return b;
}

dojo::core::RenderDescription testScene(float markerAlpha = 0.35f) {
  dojo::core::RenderDescription d;
  d.bodies = {body(Shape::Plane, {6, 6, 0}, {0.42f, 0.44f, 0.46f, 1}),
              body(Shape::Box, {0.5f, 0.5f, 0.5f}, {0.85f, 0.25f, 0.2f, 1}),
              body(Shape::Box, {0.4f, 0.4f, 0.4f}, {0.25f, 0.45f, 0.9f, 1}),
              body(Shape::Sphere, {0.35f, 0, 0}, {0.2f, 0.95f, 0.3f, markerAlpha})};
  d.cameraTarget = {0, 0, 0.2f};
  d.cameraDistance = 4.0f;
  return d;
}

Pose at(Eigen::Vector3f position) {
  Pose p;
  p.position = position;
  return p;
}

std::vector<Pose> startPoses() {
  return {at({0, 0, 0}), at({-0.6f, -0.3f, 0.25f}), at({0.7f, 0.2f, 0.2f}), at({0.0f, 1.0f, 0.35f})};
}

std::vector<EditTarget> testTargets() {
  const std::vector<Pose> p = startPoses();
  return {EditTarget{{kRedBox}, p[kRedBox], true}, EditTarget{{kBlueBox}, p[kBlueBox], true},
          EditTarget{{kMarker}, p[kMarker], true}};
}

QString artifactPath(const QString& name) {
  QDir().mkpath(QStringLiteral(DOJO_ARTIFACT_DIR));
  return QStringLiteral(DOJO_ARTIFACT_DIR) + QLatin1Char('/') + name;
}

QPoint toPoint(const Eigen::Vector2f& p) {
  return QPoint(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

// Sends a mouse move with the left button held (QTest::mouseMove carries no buttons on every platform).
void dragTo(QWidget* widget, const QPoint& position) {
  QMouseEvent move(QEvent::MouseMove, QPointF(position), widget->mapToGlobal(QPointF(position)), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &move);
}

bool onGrid(float v, float step) { return std::fabs(v / step - std::round(v / step)) < 1e-3f; }

}  // namespace

class ViewportEditGlTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    m_view = std::make_unique<ViewportWidget>();
    m_view->resize(800, 600);
    m_view->setRenderDescription(testScene());
    m_view->setPoses(dojo::core::PoseSnapshot{startPoses()});
    m_view->setEditMode(true);
    m_view->setEditTargets(testTargets());
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    m_view->grabFramebuffer();
    QVERIFY2(m_view->isRendererReady(), "no OpenGL 3.3 core context (is Xvfb with Mesa available?)");
  }

  void cleanup() { m_view.reset(); }

  void draggingABoxFinishesWithASnappedPose() {
    QSignalSpy selected(m_view.get(), &ViewportWidget::editTargetSelected);
    QSignalSpy dragged(m_view.get(), &ViewportWidget::editTargetDragged);
    QSignalSpy finished(m_view.get(), &ViewportWidget::editTargetDragFinished);
    const QPoint start = toPoint(m_view->camera().project(startPoses()[kRedBox].position));
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, start);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), int(kRedTarget));
    for (int step = 1; step <= 5; ++step) dragTo(m_view.get(), start + QPoint(12 * step, 5 * step));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(60, 25));
    QVERIFY(dragged.count() >= 1);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toInt(), int(kRedTarget));
    const Pose before = finished.at(0).at(1).value<Pose>();
    const Pose after = finished.at(0).at(2).value<Pose>();
    QVERIFY((before.position - startPoses()[kRedBox].position).norm() < 1e-5f);
    QVERIFY2(onGrid(after.position.x(), 0.05f) && onGrid(after.position.y(), 0.05f),
             qPrintable(QStringLiteral("%1 %2").arg(after.position.x()).arg(after.position.y())));
    QVERIFY(std::fabs(after.position.z() - 0.25f) < 1e-5f);
    QVERIFY((after.position - before.position).norm() > 0.1f);
    // The body was moved by the viewport; the camera did not orbit.
    QVERIFY((m_view->drawList().pose(kRedBox).position - after.position).norm() < 1e-5f);
    QVERIFY(std::fabs(m_view->camera().yaw() - (-1.0f)) < 1e-5f);
  }

  void arrowDragMovesAlongOneAxisOnly() {
    m_view->selectEditTarget(kBlueTarget);
    QCOMPARE(m_view->selectedEditTarget(), int(kBlueTarget));
    Pose before, after;
    int finishedCount = 0;
    connect(m_view.get(), &ViewportWidget::editTargetDragFinished, this,
            [&](int, const Pose& b, const Pose& a) { before = b, after = a, ++finishedCount; });
    const Eigen::Vector3f centre = startPoses()[kBlueBox].position;
    const float length = *EditGizmo::worldLength(m_view->camera(), centre);
    // Grab the y arrow near its tip and pull it 0.4 m further out, with some sideways slop.
    const Eigen::Vector3f y = Eigen::Vector3f::UnitY();
    const QPoint grab = toPoint(m_view->camera().project(centre + 0.9f * length * y));
    const QPoint release = toPoint(m_view->camera().project(centre + (0.9f * length + 0.4f) * y)) + QPoint(5, 4);
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, grab);
    for (int k = 1; k <= 4; ++k) dragTo(m_view.get(), grab + (release - grab) * k / 4);
    QVERIFY(m_view->screenshot(artifactPath(QStringLiteral("viewport_edit_arrow_drag.png"))));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, release);
    QCOMPARE(finishedCount, 1);
    QVERIFY(std::fabs(after.position.x() - before.position.x()) < 1e-5f);
    QVERIFY(std::fabs(after.position.z() - before.position.z()) < 1e-5f);
    QVERIFY2(onGrid(after.position.y(), 0.05f), qPrintable(QString::number(after.position.y())));
    QVERIFY2(std::fabs(after.position.y() - before.position.y() - 0.4f) < 0.06f,
             qPrintable(QString::number(after.position.y())));
    QCOMPARE(m_view->selectedEditTarget(), int(kBlueTarget));
  }

  void escapeCancelsADrag() {
    QSignalSpy cancelled(m_view.get(), &ViewportWidget::editTargetDragCancelled);
    QSignalSpy finished(m_view.get(), &ViewportWidget::editTargetDragFinished);
    const QPoint start = toPoint(m_view->camera().project(startPoses()[kBlueBox].position));
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, start);
    dragTo(m_view.get(), start + QPoint(30, 30));
    dragTo(m_view.get(), start + QPoint(60, 40));
    QVERIFY((m_view->drawList().pose(kBlueBox).position - startPoses()[kBlueBox].position).norm() > 0.05f);
    QTest::keyClick(m_view.get(), Qt::Key_Escape);
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(cancelled.at(0).at(0).toInt(), int(kBlueTarget));
    QVERIFY((m_view->drawList().pose(kBlueBox).position - startPoses()[kBlueBox].position).norm() < 1e-5f);
    dragTo(m_view.get(), start + QPoint(90, 40));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(90, 40));
    QCOMPARE(finished.count(), 0);
    QVERIFY((m_view->drawList().pose(kBlueBox).position - startPoses()[kBlueBox].position).norm() < 1e-5f);
  }

  void clickOnEmptySpaceClearsAndDragThereOrbits() {
    QSignalSpy selected(m_view.get(), &ViewportWidget::editTargetSelected);
    m_view->selectEditTarget(kRedTarget);
    QCOMPARE(selected.count(), 0);
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), -1);
    QCOMPARE(m_view->selectedEditTarget(), -1);
    const float yaw = m_view->camera().yaw();
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    dragTo(m_view.get(), QPoint(65, 5));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(65, 5));
    QVERIFY(m_view->camera().yaw() < yaw);
    QCOMPARE(selected.count(), 1);
  }

  void replaceKeepsCameraAndSelectionAndEditModeOffIsTheViewer() {
    m_view->camera().orbit(40, 10);
    const float yaw = m_view->camera().yaw();
    m_view->selectBody(kBlueBox);
    m_view->selectEditTarget(kRedTarget);
    m_view->replaceRenderDescription(testScene(0.6f));
    QCOMPARE(m_view->camera().yaw(), yaw);
    QCOMPARE(m_view->selectedBody(), int(kBlueBox));
    QCOMPARE(m_view->selectedEditTarget(), int(kRedTarget));
    QVERIFY((m_view->drawList().pose(kRedBox).position - startPoses()[kRedBox].position).norm() < 1e-5f);
    // Edit mode off: a click selects bodies again and edit signals stay quiet.
    m_view->setEditMode(false);
    QVERIFY(!m_view->editMode());
    QSignalSpy bodies(m_view.get(), &ViewportWidget::bodySelected);
    QSignalSpy targets(m_view.get(), &ViewportWidget::editTargetSelected);
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::NoModifier,
                      toPoint(m_view->camera().project(startPoses()[kRedBox].position)));
    QCOMPARE(bodies.count(), 1);
    QCOMPARE(bodies.at(0).at(0).toInt(), int(kRedBox));
    QCOMPARE(targets.count(), 0);
  }

  void screenshotShowsGizmoTranslucentMarkerAndWarning() {
    // The marker's centre pixel, opaque first, then translucent: blending lets the background through.
    const QPoint marker = toPoint(m_view->camera().project(startPoses()[kMarker].position));
    m_view->replaceRenderDescription(testScene(1.0f));
    const QColor opaque = m_view->grabFramebuffer().pixelColor(marker);
    m_view->replaceRenderDescription(testScene(0.35f));
    const QColor translucent = m_view->grabFramebuffer().pixelColor(marker);
    QVERIFY2(translucent.green() < opaque.green() - 30, qPrintable(opaque.name() + " " + translucent.name()));
    QVERIFY2(translucent.green() > translucent.red() && translucent.green() > translucent.blue(),
             qPrintable(translucent.name()));

    m_view->selectEditTarget(kRedTarget);
    m_view->setHighlightedBodies({kBlueBox});
    const QString path = artifactPath(QStringLiteral("viewport_edit_gizmo.png"));
    QVERIFY(m_view->screenshot(path));
    QImage image = QImage(path).scaled(800, 600).convertToFormat(QImage::Format_RGB32);
    // Each arrow near its tip shows its own colour, drawn over the box.
    const Eigen::Vector3f centre = startPoses()[kRedBox].position;
    const float length = *EditGizmo::worldLength(m_view->camera(), centre);
    for (int axis = 0; axis < 3; ++axis) {
      const QColor c =
          image.pixelColor(toPoint(m_view->camera().project(centre + 0.6f * length * Eigen::Vector3f::Unit(axis))));
      const int channel[3] = {c.red(), c.green(), c.blue()};
      QVERIFY2(channel[axis] > channel[(axis + 1) % 3] + 40 && channel[axis] > channel[(axis + 2) % 3] + 40,
               qPrintable(QStringLiteral("axis %1: %2").arg(axis).arg(c.name())));
    }
    // The warned box is tinted towards red (it is blue otherwise).
    const QColor warned = image.pixelColor(toPoint(m_view->camera().project(startPoses()[kBlueBox].position)));
    m_view->setHighlightedBodies({});
    const QColor plain =
        m_view->grabFramebuffer().pixelColor(toPoint(m_view->camera().project(startPoses()[kBlueBox].position)));
    QVERIFY2(warned.red() > plain.red() + 40, qPrintable(warned.name() + " " + plain.name()));
  }

 private:
  std::unique_ptr<ViewportWidget> m_view;
};

QTEST_MAIN(ViewportEditGlTest)
#include "viewport_edit_gl_test.moc"
