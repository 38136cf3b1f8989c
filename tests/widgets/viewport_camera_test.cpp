// OrbitCamera math: orbit, zoom and pan move the view as a user expects; the target projects to the centre.

#include <QtTest>

#include <cmath>

#include "widgets/viewport/orbit_camera.h"

using dojo::widgets::OrbitCamera;

namespace {

bool near(float a, float b, float tolerance = 1e-3f) { return std::fabs(a - b) <= tolerance; }

OrbitCamera makeCamera() {
  OrbitCamera camera;
  camera.setViewportSize(800, 600);
  camera.reset(Eigen::Vector3f(0.5f, -0.25f, 0.3f), 4.0f);
  return camera;
}

}  // namespace

class ViewportCameraTest : public QObject {
  Q_OBJECT

 private slots:
  void targetProjectsToScreenCentre() {
    OrbitCamera camera = makeCamera();
    // Whatever the angles, distance and viewport, the target sits in the middle of the image.
    for (float yaw : {-2.5f, -1.0f, 0.0f, 0.7f, 3.0f})
      for (float pitch : {-1.2f, 0.0f, 0.45f, 1.5f}) {
        camera.setAngles(yaw, pitch);
        const Eigen::Vector2f pixel = camera.project(camera.target());
        QVERIFY2(
            near(pixel.x(), 400.0f, 0.05f) && near(pixel.y(), 300.0f, 0.05f),
            qPrintable(QStringLiteral("yaw %1 pitch %2 → %3, %4").arg(yaw).arg(pitch).arg(pixel.x()).arg(pixel.y())));
      }
  }

  void viewMatrixPutsEyeAtOriginAndTargetAhead() {
    const OrbitCamera camera = makeCamera();
    const Eigen::Matrix4f view = camera.viewMatrix();
    const Eigen::Vector4f eye = view * camera.eye().homogeneous();
    const Eigen::Vector4f target = view * camera.target().homogeneous();
    QVERIFY(eye.head<3>().norm() < 1e-4f);
    // OpenGL eye space looks down −z.
    QVERIFY(target.head<2>().norm() < 1e-4f);
    QVERIFY(near(target.z(), -4.0f));
    // The rotation part is orthonormal and world z points up on screen (positive eye y).
    const Eigen::Matrix3f r = view.block<3, 3>(0, 0);
    QVERIFY((r * r.transpose() - Eigen::Matrix3f::Identity()).norm() < 1e-5f);
    QVERIFY((r * Eigen::Vector3f::UnitZ()).y() > 0.0f);
  }

  void orbitKeepsTargetAndDistanceButMovesEye() {
    OrbitCamera camera = makeCamera();
    const Eigen::Matrix4f before = camera.viewMatrix();
    const Eigen::Vector3f eyeBefore = camera.eye();
    const float yawBefore = camera.yaw(), pitchBefore = camera.pitch();
    camera.orbit(50.0f, 20.0f);
    // Drag right turns the eye clockwise (yaw down), drag down lifts it (pitch up).
    QVERIFY(near(camera.yaw(), yawBefore - 50.0f * OrbitCamera::kRadiansPerPixel, 1e-5f));
    QVERIFY(near(camera.pitch(), pitchBefore + 20.0f * OrbitCamera::kRadiansPerPixel, 1e-5f));
    QVERIFY(near((camera.eye() - camera.target()).norm(), 4.0f));
    QVERIFY((camera.eye() - eyeBefore).norm() > 0.1f);
    QVERIFY((camera.viewMatrix() - before).norm() > 0.01f);
    QVERIFY(camera.eye().z() > eyeBefore.z());
    // The view never flips over the pole.
    camera.orbit(0.0f, 1e5f);
    QVERIFY(near(camera.pitch(), OrbitCamera::kMaxPitch, 1e-5f));
    camera.orbit(0.0f, -1e5f);
    QVERIFY(near(camera.pitch(), -OrbitCamera::kMaxPitch, 1e-5f));
  }

  void zoomMovesTowardsTargetAlongViewAxis() {
    OrbitCamera camera = makeCamera();
    const Eigen::Vector3f forward = camera.forward();
    camera.zoom(1.0f);
    QVERIFY(near(camera.distance(), 4.0f * OrbitCamera::kZoomPerStep));
    QVERIFY((camera.forward() - forward).norm() < 1e-5f);
    // In eye space the target is now closer (still straight ahead).
    const Eigen::Vector4f target = camera.viewMatrix() * camera.target().homogeneous();
    QVERIFY(near(target.z(), -4.0f * OrbitCamera::kZoomPerStep));
    camera.zoom(-1.0f);
    QVERIFY(near(camera.distance(), 4.0f));
    // Distances are clamped.
    camera.zoom(1000.0f);
    QVERIFY(near(camera.distance(), OrbitCamera::kMinDistance, 1e-6f));
    camera.zoom(-1000.0f);
    QVERIFY(near(camera.distance(), OrbitCamera::kMaxDistance, 1e-2f));
  }

  void panMakesTheSceneFollowTheMouse() {
    OrbitCamera camera = makeCamera();
    const Eigen::Vector3f oldTarget = camera.target();
    const Eigen::Vector3f forward = camera.forward();
    camera.pan(30.0f, -12.0f);
    // The target moved in the view plane only; angles and distance stay.
    QVERIFY(std::fabs((camera.target() - oldTarget).dot(forward)) < 1e-5f);
    QVERIFY((camera.forward() - forward).norm() < 1e-5f);
    // The point that was in the centre is now where the mouse went.
    const Eigen::Vector2f pixel = camera.project(oldTarget);
    QVERIFY2(near(pixel.x(), 430.0f, 0.05f) && near(pixel.y(), 288.0f, 0.05f),
             qPrintable(QStringLiteral("%1, %2").arg(pixel.x()).arg(pixel.y())));
  }

  void resetRestoresTargetAndDistance() {
    OrbitCamera camera = makeCamera();
    camera.orbit(100.0f, 40.0f);
    camera.pan(10.0f, 10.0f);
    camera.zoom(3.0f);
    camera.reset(Eigen::Vector3f(1.0f, 2.0f, 3.0f), 5.0f);
    QVERIFY((camera.target() - Eigen::Vector3f(1.0f, 2.0f, 3.0f)).norm() < 1e-6f);
    QVERIFY(near(camera.distance(), 5.0f));
    const OrbitCamera fresh = makeCamera();
    QVERIFY(near(camera.yaw(), fresh.yaw()) && near(camera.pitch(), fresh.pitch()));
  }

  void raysGoThroughTheirPixels() {
    OrbitCamera camera = makeCamera();
    camera.setAngles(0.3f, 0.6f);
    // The centre ray is the view axis.
    const dojo::widgets::Ray centre = camera.rayThroughPixel(400.0f, 300.0f);
    QVERIFY((centre.origin - camera.eye()).norm() < 1e-5f);
    QVERIFY((centre.direction - camera.forward()).norm() < 1e-5f);
    // A ray through the pixel where a point projects passes through that point.
    const Eigen::Vector3f point(1.2f, 0.4f, -0.3f);
    const Eigen::Vector2f pixel = camera.project(point);
    const dojo::widgets::Ray ray = camera.rayThroughPixel(pixel.x(), pixel.y());
    QVERIFY(near(ray.direction.norm(), 1.0f, 1e-5f));
    const Eigen::Vector3f toPoint = point - ray.origin;
    QVERIFY((toPoint - toPoint.dot(ray.direction) * ray.direction).norm() < 1e-3f);
  }

  void degenerateViewportDoesNotBreakMath() {
    OrbitCamera camera;
    camera.setViewportSize(0, -5);
    QCOMPARE(camera.width(), 1);
    QCOMPARE(camera.height(), 1);
    QVERIFY(camera.projectionMatrix().allFinite());
    camera.setDistance(std::nanf(""));
    QVERIFY(std::isfinite(camera.distance()));
  }
};

QTEST_APPLESS_MAIN(ViewportCameraTest)
#include "viewport_camera_test.moc"
