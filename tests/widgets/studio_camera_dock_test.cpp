// The studio's camera dock (offscreen): the session bridge copies agent 0's camera frames at the
// pose safe point at a bounded rate (never for scenes without cameras); the main window shows
// published frames in the Cameras dock, which opens for a scene with cameras and hides for one
// without; the default scene (no cameras) leaves it hidden.
#include <QtTest>

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include "app/studio/main_window.h"
#include "app/studio/session_bridge.h"
#include "core/env/vec_env.h"
#include "screenshot_checks.h"
#include "tests/core/env/test_envs.h"
#include "tests/core/train/camera_test_scene.h"
#include "widgets/camera/camera_view_widget.h"

using dojo::core::CameraFrame;
using dojo::core::testing::CameraCountingEnv;

namespace {

// Two copies of camera_counting (or of the camera-less counting env) as a batch env, reset.
std::unique_ptr<dojo::core::VecEnv> batchOf(bool cameras) {
  std::vector<std::unique_ptr<dojo::core::Env>> envs;
  for (int i = 0; i < 2; ++i) {
    if (cameras)
      envs.push_back(std::make_unique<CameraCountingEnv>(50));
    else
      envs.push_back(std::make_unique<dojo::core::testing::CountingEnv>(50));
  }
  auto env = std::make_unique<dojo::core::VecEnv>(std::move(envs));
  env->reset(3);
  return env;
}

}  // namespace

class StudioCameraDockTest : public QObject {
  Q_OBJECT

 private slots:
  void bridgeCopiesFramesAtABoundedRate() {
    auto env = batchOf(true);
    dojo::app::SessionBridge bridge({env->behaviour(0)});
    int calls = 0;
    std::vector<CameraFrame> last;
    bridge.setCameraSink([&](const std::vector<CameraFrame>& frames) {
      ++calls;
      last = frames;
    });
    // 2000 steps in well under a second: at most a few copies (10 a second, the first at once).
    QElapsedTimer clock;
    clock.start();
    for (int step = 0; step < 2000; ++step) {
      env->batch(0).actions.setZero();
      env->step();
      bridge.onStep(*env, step);
    }
    const auto elapsedMs = clock.elapsed();
    QVERIFY(calls >= 1);
    QVERIFY2(calls <= 2 + static_cast<int>(elapsedMs / 100), qPrintable(QString::number(calls)));
    QCOMPARE(last.size(), std::size_t{1});
    QCOMPARE(last[0].name, std::string("front"));

    // A scene without cameras never calls the sink.
    auto plain = batchOf(false);
    dojo::app::SessionBridge quiet({plain->behaviour(0)});
    int quietCalls = 0;
    quiet.setCameraSink([&](const std::vector<CameraFrame>&) { ++quietCalls; });
    for (int step = 0; step < 50; ++step) quiet.onStep(*plain, step);
    QCOMPARE(quietCalls, 0);
  }

  void dockShowsPublishedFramesAndHidesWithoutCameras() {
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    // Not shown: the offscreen platform has no OpenGL for the viewport; docks are checked by isHidden().
    // The default scene has no cameras: the dock stays hidden.
    QTest::qWait(100);
    QVERIFY(window.cameraDock()->isHidden());

    // Frames published as the session's bridge does: the dock opens and paints them.
    CameraCountingEnv env(10);
    Eigen::VectorXf observation;
    env.reset(1, observation);
    std::vector<CameraFrame> frames;
    env.cameraFrames(frames);
    window.controller()->publishCameraFrames(frames);
    QTRY_VERIFY_WITH_TIMEOUT(!window.cameraDock()->isHidden(), 5000);
    QTRY_COMPARE_WITH_TIMEOUT(window.cameraView()->cameraCount(), 1, 5000);
    window.cameraView()->resize(480, 200);
    const QImage image = window.cameraView()->grab().toImage();
    const QString check = dojo::widgets_test::checkNotBlank(image, image.rect(), 16, 0.05);
    QVERIFY2(check.isEmpty(), qPrintable(check));

    // No frames (a scene without cameras): empty and hidden again.
    window.controller()->publishCameraFrames({});
    QTRY_VERIFY_WITH_TIMEOUT(window.cameraDock()->isHidden(), 5000);
    QCOMPARE(window.cameraView()->cameraCount(), 0);
  }
};

QTEST_MAIN(StudioCameraDockTest)
#include "studio_camera_dock_test.moc"
