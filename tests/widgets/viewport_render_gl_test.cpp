// ViewportWidget under a real OpenGL context (Xvfb): renders every shape, saves a screenshot, picks.

#include <QtTest>

#include <QDir>
#include <QImage>
#include <QSignalSpy>

#include "widgets/viewport/viewport_widget.h"

using dojo::core::BodyVisual;
using dojo::widgets::ViewportWidget;
using Shape = BodyVisual::Shape;

namespace {

// Body indices of the test scene.
enum { kGround, kBox, kSphere, kCylinder, kCapsule, kMesh, kBodyCount };

BodyVisual body(std::string name, Shape shape, Eigen::Vector3f size, Eigen::Vector4f color) {
  BodyVisual b;
  b.name = std::move(name);
  b.shape = shape;
  b.size = size;
  b.color = color;
  return b;
}

// One body of each shape standing on a ground plane.
dojo::core::RenderDescription testScene() {
  dojo::core::RenderDescription d;
  d.bodies = {body("ground", Shape::Plane, {6, 6, 0}, {0.42f, 0.44f, 0.46f, 1}),
              body("box", Shape::Box, {0.5f, 0.5f, 0.5f}, {0.85f, 0.25f, 0.2f, 1}),
              body("sphere", Shape::Sphere, {0.3f, 0, 0}, {0.25f, 0.75f, 0.3f, 1}),
              body("cylinder", Shape::Cylinder, {0.2f, 0.6f, 0}, {0.25f, 0.45f, 0.9f, 1}),
              body("capsule", Shape::Capsule, {0.15f, 0.5f, 0}, {0.9f, 0.75f, 0.2f, 1}),
              body("tetrahedron", Shape::Mesh, {1, 1, 1}, {0.7f, 0.35f, 0.85f, 1})};
  BodyVisual& mesh = d.bodies[kMesh];
  mesh.meshVertices.resize(3, 4);
  mesh.meshVertices << -0.3f, 0.3f, 0.0f, 0.0f,  //
      -0.25f, -0.25f, 0.3f, 0.0f,                //
      0.0f, 0.0f, 0.0f, 0.5f;
  mesh.meshTriangles.resize(3, 4);
  mesh.meshTriangles << 0, 0, 1, 2,  //
      2, 1, 2, 0,                    //
      1, 3, 3, 3;
  d.cameraTarget = {0, 0, 0.3f};
  d.cameraDistance = 4.5f;
  return d;
}

dojo::core::PoseSnapshot testPoses() {
  dojo::core::PoseSnapshot s;
  s.poses.resize(kBodyCount);
  s.poses[kBox].position = {-1.0f, 0.0f, 0.25f};
  s.poses[kBox].orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()));
  s.poses[kSphere].position = {0.0f, 0.0f, 0.3f};
  s.poses[kCylinder].position = {1.0f, 0.0f, 0.3f};
  s.poses[kCapsule].position = {0.3f, 1.2f, 0.4f};
  s.poses[kCapsule].orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.6f, Eigen::Vector3f::UnitX()));
  s.poses[kMesh].position = {-0.2f, -1.2f, 0.0f};
  return s;
}

QString artifactPath(const QString& name) {
  QDir().mkpath(QStringLiteral(DOJO_ARTIFACT_DIR));
  return QStringLiteral(DOJO_ARTIFACT_DIR) + QLatin1Char('/') + name;
}

QPoint pixelOf(const ViewportWidget& view, int index) {
  const Eigen::Vector2f p = view.camera().project(view.drawList().pose(index).position);
  return QPoint(static_cast<int>(p.x()), static_cast<int>(p.y()));
}

}  // namespace

class ViewportRenderGlTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    m_view = std::make_unique<ViewportWidget>();
    m_view->resize(800, 600);
    m_view->setRenderDescription(testScene());
    m_view->setPoses(testPoses());
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    // The first frame initializes GL.
    m_view->grabFramebuffer();
    QVERIFY2(m_view->isRendererReady(), "no OpenGL 3.3 core context (is Xvfb with Mesa available?)");
  }

  void cleanup() { m_view.reset(); }

  void rendersLitShapesAndSavesScreenshot() {
    const QString path = artifactPath(QStringLiteral("viewport_render.png"));
    QVERIFY(m_view->screenshot(path));
    QImage image(path);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(800, 600) * m_view->devicePixelRatio());
    image = image.scaled(800, 600).convertToFormat(QImage::Format_RGB32);

    // Not uniform: many pixels differ from the background in the top-left corner.
    const QRgb background = image.pixel(2, 2);
    int differing = 0;
    for (int y = 0; y < image.height(); y += 4)
      for (int x = 0; x < image.width(); x += 4) differing += image.pixel(x, y) != background;
    QVERIFY2(differing > (image.width() / 4) * (image.height() / 4) / 10, qPrintable(QString::number(differing)));

    // Each body's centre shows its own hue (lighting changes brightness, not which channel leads).
    const QColor sphere = image.pixelColor(pixelOf(*m_view, kSphere));
    QVERIFY2(sphere.green() > sphere.red() && sphere.green() > sphere.blue(), qPrintable(sphere.name()));
    const QColor box = image.pixelColor(pixelOf(*m_view, kBox));
    QVERIFY2(box.red() > box.green() && box.red() > box.blue(), qPrintable(box.name()));
    const QColor cylinder = image.pixelColor(pixelOf(*m_view, kCylinder));
    QVERIFY2(cylinder.blue() > cylinder.red() && cylinder.blue() > cylinder.green(), qPrintable(cylinder.name()));
    // Lit, not flat: the sphere's shading varies across its disc.
    const Eigen::Vector2f centre = m_view->camera().project(m_view->drawList().pose(kSphere).position);
    int darkest = 255, brightest = 0;
    for (int dx = -15; dx <= 15; dx += 5) {
      const int g = image.pixelColor(static_cast<int>(centre.x()) + dx, static_cast<int>(centre.y())).green();
      darkest = std::min(darkest, g), brightest = std::max(brightest, g);
    }
    QVERIFY2(brightest - darkest > 8, qPrintable(QStringLiteral("%1..%2").arg(darkest).arg(brightest)));
  }

  void pickingAtABodyCentreReturnsIt() {
    for (int index : {kBox, kSphere, kCylinder, kCapsule}) QCOMPARE(m_view->bodyAt(pixelOf(*m_view, index)), index);
    QCOMPARE(m_view->bodyAt(QPoint(3, 3)), -1);

    // A click selects, emits the name and exposes the pose.
    QSignalSpy spy(m_view.get(), &ViewportWidget::bodySelected);
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::NoModifier, pixelOf(*m_view, kSphere));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), int(kSphere));
    QCOMPARE(spy.at(0).at(1).toString(), QStringLiteral("sphere"));
    QCOMPARE(m_view->selectedBody(), int(kSphere));
    QVERIFY(m_view->selectedPose().has_value());
    QVERIFY(m_view->selectedBodyInfo().startsWith(QStringLiteral("sphere")));
    QVERIFY(m_view->screenshot(artifactPath(QStringLiteral("viewport_render_selected.png"))));

    // Clicking empty sky clears the selection.
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
    QCOMPARE(spy.count(), 2);
    QCOMPARE(spy.at(1).at(0).toInt(), -1);
    QVERIFY(!m_view->selectedPose().has_value());
  }

  void newPosesMoveBodiesAndFollowModeTracksThem() {
    m_view->setFollowBody(kSphere);
    const Eigen::Vector3f targetBefore = m_view->camera().target();
    dojo::core::PoseSnapshot moved = testPoses();
    moved.poses[kSphere].position += Eigen::Vector3f(0.4f, 0.3f, 0.0f);
    m_view->setPoses(moved);
    QVERIFY((m_view->camera().target() - targetBefore - Eigen::Vector3f(0.4f, 0.3f, 0.0f)).norm() < 1e-5f);
    // The sphere stays under the screen centre and is still picked there.
    QCOMPARE(m_view->bodyAt(QPoint(400, 300)), int(kSphere));
    m_view->setShowFps(true);
    QVERIFY(m_view->screenshot(artifactPath(QStringLiteral("viewport_render_follow.png"))));
    m_view->resetView();
    m_view->setFollowBody(-1);
    QCOMPARE(m_view->followBody(), -1);
  }

  void mouseDragsMoveTheCamera() {
    const float yaw = m_view->camera().yaw();
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(400, 300));
    QMouseEvent move(QEvent::MouseMove, QPointF(460, 300), m_view->mapToGlobal(QPointF(460, 300)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_view.get(), &move);
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(460, 300));
    QVERIFY(m_view->camera().yaw() < yaw);
    QCOMPARE(m_view->selectedBody(), -1);  // a drag is not a click
    const float distance = m_view->camera().distance();
    QWheelEvent wheel(QPointF(400, 300), m_view->mapToGlobal(QPointF(400, 300)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(m_view.get(), &wheel);
    QVERIFY(m_view->camera().distance() < distance);
    QTest::keyClick(m_view.get(), Qt::Key_R);
    QVERIFY(std::fabs(m_view->camera().distance() - 4.5f) < 1e-5f);
  }

 private:
  std::unique_ptr<ViewportWidget> m_view;
};

QTEST_MAIN(ViewportRenderGlTest)
#include "viewport_render_gl_test.moc"
