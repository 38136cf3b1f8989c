// The replay player at 1280 × 800 under Xvfb, mid-episode with an edited weight, saved as
// DOJO_ARTIFACT_DIR/replay_player.png.
#include <QtTest>

#include <QDir>
#include <QImage>
#include <QTemporaryDir>

#include "replay_test_episode.h"
#include "screenshot_checks.h"
#include "widgets/replay/replay_player_widget.h"
#include "widgets/viewport/viewport_widget.h"

class ReplayPlayerScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshotMidEpisode() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath("ep000042_best.dreplay");
    dojo::core::writeReplayFile(file.toStdString(), dojo::widgets_test::cartpoleLikeEpisode());

    dojo::widgets::ReplayPlayerWidget player;
    QString error;
    QVERIFY2(player.openFile(file, &error), qPrintable(error));
    player.resize(1280, 800);
    player.show();
    QVERIFY(QTest::qWaitForWindowExposed(&player));
    QVERIFY(player.viewport()->isRendererReady());
    player.setFrame(60);
    QVERIFY(player.setWeight("center", -2.0));
    QTest::qWait(300);

    // The whole widget, the GL viewport included.
    const QImage image = player.grab().toImage();
    QCOMPARE(image.size(), QSize(1280, 800) * player.devicePixelRatio());
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("replay_player.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    // The 3D view shows the episode (track, cart, pole), not an empty clear colour.
    const QString view =
        dojo::widgets_test::checkNotBlank(image, dojo::widgets_test::regionIn(image, player.viewport(), &player));
    QVERIFY2(view.isEmpty(), qPrintable("viewport: " + view));
  }
};

QTEST_MAIN(ReplayPlayerScreenshotTest)
#include "replay_player_screenshot_gl_test.moc"
