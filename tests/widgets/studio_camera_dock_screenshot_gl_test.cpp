// The studio at 1280 × 800 under Xvfb with its Cameras dock showing what a camera of a scene file
// sees: a tray with three objects on a table, rendered by core/sim's camera (depth, RGB, mask),
// published to the training controller as a session's bridge does. The window is saved as
// DOJO_ARTIFACT_DIR/studio_camera_dock.png (the copy in resources/screenshots is that file).
#include <QtTest>

#include <QDir>
#include <QDockWidget>
#include <QImage>
#include <QTemporaryDir>

#include "app/studio/main_window.h"
#include "core/sim/camera_scene_file.h"
#include "core/sim/scene_file.h"
#include "core/sim/world.h"
#include "screenshot_checks.h"
#include "widgets/camera/camera_view_widget.h"

namespace {

// A table, a tray of four walls and three objects, seen by a camera straight above.
const char* kScene = R"(bodies:
  - {name: floor, shape: plane, size: [3, 3], static: true, color: [0.55, 0.55, 0.6, 1]}
  - {name: table, shape: box, size: [0.8, 0.6, 0.4], static: true, position: [0, 0, 0.2], color: [0.6, 0.45, 0.3, 1]}
  - {name: tray_n, shape: box, size: [0.4, 0.02, 0.06], static: true, position: [0, 0.15, 0.43], color: [0.3, 0.3, 0.35, 1]}
  - {name: tray_s, shape: box, size: [0.4, 0.02, 0.06], static: true, position: [0, -0.15, 0.43], color: [0.3, 0.3, 0.35, 1]}
  - {name: tray_e, shape: box, size: [0.02, 0.3, 0.06], static: true, position: [0.2, 0, 0.43], color: [0.3, 0.3, 0.35, 1]}
  - {name: tray_w, shape: box, size: [0.02, 0.3, 0.06], static: true, position: [-0.2, 0, 0.43], color: [0.3, 0.3, 0.35, 1]}
  - {name: ball, shape: sphere, size: [0.035], mass: 0.1, position: [-0.09, 0.05, 0.435], color: [0.85, 0.2, 0.2, 1]}
  - {name: can, shape: cylinder, size: [0.03, 0.09], mass: 0.1, position: [0.08, 0.04, 0.445], color: [0.2, 0.5, 0.85, 1]}
  - {name: block, shape: box, size: [0.06, 0.04, 0.05], mass: 0.1, position: [0.02, -0.07, 0.425], rotation: {rpy_deg: [0, 0, 45]}, color: [0.25, 0.75, 0.3, 1]}
cameras:
  - {name: overview, position: [0, 0, 1.0], rotation: [0, 1, 0, 0], width: 96, height: 72, fx: 100, fy: 100, cx: 48, cy: 36, near: 0.3, far: 1.2, focal_jitter: 0, principal_jitter: 0, translation_jitter: 0, rotation_jitter: 0}
)";

// The scene's camera images now, as the CameraFrames a scene hands out.
std::vector<dojo::core::CameraFrame> renderFrames() {
  const dojo::sim::SceneDescription scene = dojo::sim::parseSceneText(kScene, "tray.yaml");
  dojo::sim::World world;
  dojo::sim::buildWorld(scene, world);
  std::vector<dojo::sim::CameraSensor> cameras = dojo::sim::makeSceneCameras(scene, world);
  std::vector<dojo::core::CameraFrame> frames;
  for (dojo::sim::CameraSensor& camera : cameras) {
    dojo::sim::CameraImage image;
    camera.render(world, image);
    dojo::core::CameraFrame& f = frames.emplace_back();
    f.name = camera.name();
    f.width = image.width;
    f.height = image.height;
    f.nearPlane = static_cast<float>(camera.config().near);
    f.farPlane = static_cast<float>(camera.config().far);
    f.depth = image.depth;
    f.rgb = image.rgb;
    f.mask = image.mask;
  }
  return frames;
}

}  // namespace

class StudioCameraDockScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshotOfTheCameraDock() {
    const std::vector<dojo::core::CameraFrame> frames = renderFrames();
    QCOMPARE(frames.size(), std::size_t{1});

    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.controller()->publishCameraFrames(frames);
    QTRY_VERIFY_WITH_TIMEOUT(window.cameraDock()->isVisible(), 5000);
    window.resizeDocks({window.cameraDock()}, {560}, Qt::Horizontal);
    QTest::qWait(400);

    // The dock's images: many colours over most of it; saved with the whole window.
    const QImage image = window.grab().toImage();
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("studio_camera_dock.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    const QRect dock = dojo::widgets_test::regionIn(image, window.cameraView(), &window);
    QVERIFY(!dock.isEmpty());
    const QString check = dojo::widgets_test::checkNotBlank(image, dock, 32, 0.3);
    QVERIFY2(check.isEmpty(), qPrintable(check));
    window.controller()->stopAndWait();
  }
};

QTEST_MAIN(StudioCameraDockScreenshotTest)
#include "studio_camera_dock_screenshot_gl_test.moc"
