// The camera images and view (offscreen): depth colour-mapped with far as black, a distinct colour
// per drawable in the mask, the view painting every camera's three images (grabbed pixels are
// not uniform), the note without cameras, and the replay player showing the recorded images of the
// frame on its timeline.
#include <QtTest>

#include "core/train/replay_file.h"
#include "screenshot_checks.h"
#include "tests/core/train/camera_test_scene.h"
#include "widgets/camera/camera_images.h"
#include "widgets/camera/camera_view_widget.h"
#include "widgets/replay/replay_player_widget.h"

using dojo::core::CameraFrame;
using dojo::core::testing::CameraCountingEnv;

namespace {

// What camera_counting's camera sees after `count` steps.
CameraFrame frameAfter(int count) {
  CameraCountingEnv env(100);
  Eigen::VectorXf observation;
  env.reset(1, observation);
  dojo::core::StepResult result;
  for (int i = 0; i < count; ++i) env.step(Eigen::VectorXf::Zero(1), result);
  std::vector<CameraFrame> frames;
  env.cameraFrames(frames);
  return frames.at(0);
}

// A 6-step episode of camera_counting with its camera track.
dojo::core::ReplayEpisode recordedEpisode() {
  dojo::core::ReplayEpisode e;
  e.header.sceneId = "camera_counting";
  e.header.render = CameraCountingEnv(6).renderDescription();
  const int steps = 6;
  e.poses = Eigen::MatrixXf::Zero(dojo::core::kReplayPoseFloats * 2, steps);
  for (int t = 0; t < steps; ++t) e.poses(3, t) = 1.0f;  // identity quaternions
  for (int t = 0; t < steps; ++t) e.poses(10, t) = 1.0f;
  e.observations = Eigen::MatrixXf::Zero(1, steps);
  e.actions = Eigen::MatrixXf::Zero(1, steps);
  e.rewards = Eigen::VectorXf::Zero(steps);
  e.termValues = Eigen::MatrixXd::Zero(1, steps);
  e.header.terms = {{"action", "Action", 1.0}};
  dojo::core::ReplayCameraTrack track = dojo::core::ReplayCameraTrack::layoutOf(frameAfter(0));
  track.reserveSteps(steps);
  for (int t = 0; t < steps; ++t) track.store(t, frameAfter(t));
  e.cameras.push_back(track);
  return e;
}

}  // namespace

class CameraViewTest : public QObject {
  Q_OBJECT

 private slots:
  void imagesMapDepthColourAndMask() {
    const CameraFrame f = frameAfter(0);
    const QImage depth = dojo::widgets::depthImage(f);
    QCOMPARE(depth.size(), QSize(CameraCountingEnv::kWidth, CameraCountingEnv::kHeight));
    // Depth rises along the row, so the colours differ; near is violet-dark, farther greener.
    QVERIFY(depth.pixel(0, 0) != depth.pixel(7, 0));
    QCOMPARE(depth.pixel(0, 0), dojo::widgets::depthColor((0.5 - 0.1) / 3.9).rgb());
    // After 12 steps the right part is beyond far: black (nothing seen), its mask black too.
    const CameraFrame late = frameAfter(12);
    QCOMPARE(QColor(dojo::widgets::depthImage(late).pixel(7, 5)), QColor(0, 0, 0));
    QCOMPARE(QColor(dojo::widgets::maskImage(late).pixel(7, 5)), QColor(0, 0, 0));
    // Mask rows alternate between drawables 0 and 1: two different, non-black colours.
    const QImage mask = dojo::widgets::maskImage(f);
    QVERIFY(mask.pixel(0, 0) != mask.pixel(0, 1));
    QVERIFY(QColor(mask.pixel(0, 0)) != QColor(0, 0, 0));
    for (int i = 0; i < 12; ++i)
      for (int j = i + 1; j < 12; ++j)
        QVERIFY2(dojo::widgets::maskColor(i) != dojo::widgets::maskColor(j),
                 qPrintable(QString("%1 %2").arg(i).arg(j)));
    // RGB as given.
    const QImage rgb = dojo::widgets::rgbImage(f);
    QCOMPARE(qRed(rgb.pixel(3, 2)), static_cast<int>(CameraCountingEnv::cameraRgb(2 * 8 + 3, 0, 0)));
    QCOMPARE(qBlue(rgb.pixel(3, 2)), static_cast<int>(CameraCountingEnv::cameraRgb(2 * 8 + 3, 2, 0)));
    // A frame without images gives null images.
    QVERIFY(dojo::widgets::rgbImage(CameraFrame{}).isNull());
  }

  void viewPaintsEveryCameraAndANoteWithout() {
    dojo::widgets::CameraViewWidget view;
    view.resize(600, 260);
    const QImage empty = view.grab().toImage();
    QCOMPARE(view.cameraCount(), 0);
    CameraFrame second = frameAfter(2);
    second.name = "wrist";
    second.rgb.clear();
    view.setFrames({frameAfter(0), second});
    QCOMPARE(view.cameraCount(), 2);
    const QImage shown = view.grab().toImage();
    // The images fill much of the widget with many colours.
    const QString check = dojo::widgets_test::checkNotBlank(shown, shown.rect(), 24, 0.2);
    QVERIFY2(check.isEmpty(), qPrintable(check));
    QVERIFY(shown != empty);
    view.clear();
    QCOMPARE(view.cameraCount(), 0);
  }

  void replayPlayerShowsTheRecordedImagesInSync() {
    // Not shown: the offscreen platform has no OpenGL for the player's viewport.
    dojo::widgets::ReplayPlayerWidget player;
    player.resize(1000, 640);
    player.setEpisode(recordedEpisode(), "camera.dreplay");
    QVERIFY(!player.cameraView()->isHidden());
    player.cameraView()->resize(400, 200);
    QCOMPARE(player.cameraView()->cameraCount(), 1);
    const QImage first = player.cameraView()->grab().toImage();
    player.setFrame(5);
    const QImage last = player.cameraView()->grab().toImage();
    QVERIFY(first != last);
    player.setFrame(0);
    QCOMPARE(player.cameraView()->grab().toImage(), first);
    // An episode without cameras hides the view.
    dojo::core::ReplayEpisode plain = recordedEpisode();
    plain.cameras.clear();
    player.setEpisode(plain, "plain.dreplay");
    QVERIFY(player.cameraView()->isHidden());
  }
};

QTEST_MAIN(CameraViewTest)
#include "camera_view_test.moc"
