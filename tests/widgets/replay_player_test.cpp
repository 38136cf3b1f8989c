// ReplayPlayerWidget (offscreen, never shown: a QOpenGLWidget without a context cannot be
// flushed there; the GL screenshot test shows it under Xvfb): load a replay written by the test, scrub, step, change
// speed, play to the end, re-score, and refuse corrupt files with an error naming them.
#include <QtTest>

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>

#include "core/base/atomic_file.h"
#include "replay_test_episode.h"
#include "widgets/replay/replay_player_widget.h"
#include "widgets/viewport/viewport_widget.h"

using dojo::widgets::ReplayPlayerWidget;

class ReplayPlayerTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  QString m_file;

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_file = m_dir.filePath("ep000042_best.dreplay");
    dojo::core::writeReplayFile(m_file.toStdString(), dojo::widgets_test::cartpoleLikeEpisode());
  }

  void loadsAndShowsTheFirstFrame() {
    ReplayPlayerWidget player;
    QSignalSpy loaded(&player, &ReplayPlayerWidget::episodeLoaded);
    QString error;
    QVERIFY2(player.openFile(m_file, &error), qPrintable(error));
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(player.frameCount(), 120);
    QCOMPARE(player.currentFrame(), 0);
    QCOMPARE(player.timeline()->maximum(), 119);
    QVERIFY(player.overlayText().contains("step 1 / 120"));
    QVERIFY(player.overlayText().contains("alive: 1"));
    QVERIFY(player.viewport()->drawList().items().size() >= 3);  // a capsule draws as several items
  }

  void scrubbingTheSliderMovesFrameOverlayAndPlotCursor() {
    ReplayPlayerWidget player;
    QVERIFY(player.openFile(m_file, nullptr));
    player.resize(1100, 700);
    QSignalSpy frames(&player, &ReplayPlayerWidget::frameChanged);
    player.timeline()->setValue(51);
    QCOMPARE(player.currentFrame(), 51);
    QCOMPARE(frames.count(), 1);
    QVERIFY(player.overlayText().contains("step 52 / 120"));
    QVERIFY(player.overlayText().contains("action: [1]"));  // odd steps push right
    const auto& e = player.episode();
    QVERIFY(player.overlayText().contains(QString("reward: %1").arg(QString::number(e.rewards[51], 'g', 6))));
    QCOMPARE(player.plotCursorFrame(), 51.0);
    // The overlay label over the viewport shows the same text.
    auto* overlay = player.viewport()->findChild<QLabel*>("replayOverlay");
    QVERIFY(overlay);
    QCOMPARE(overlay->text(), player.overlayText());
    // Keyboard on the slider scrubs too.
    player.timeline()->setFocus();
    QTest::keyClick(player.timeline(), Qt::Key_Right);
    QCOMPARE(player.currentFrame(), 52);
  }

  void frameButtonsStepAndClamp() {
    ReplayPlayerWidget player;
    QVERIFY(player.openFile(m_file, nullptr));
    player.setFrame(10);
    auto buttons = player.findChildren<QPushButton*>();
    QPushButton* forward = nullptr;
    QPushButton* back = nullptr;
    for (auto* b : buttons) {
      if (b->text() == ">") forward = b;
      if (b->text() == "<") back = b;
    }
    QVERIFY(forward && back);
    forward->click();
    QCOMPARE(player.currentFrame(), 11);
    back->click();
    back->click();
    QCOMPARE(player.currentFrame(), 9);
    QCOMPARE(player.timeline()->value(), 9);
    player.setFrame(-5);
    QCOMPARE(player.currentFrame(), 0);
    player.stepBackward();
    QCOMPARE(player.currentFrame(), 0);
    player.setFrame(1000);
    QCOMPARE(player.currentFrame(), 119);
    // Keys on the player itself.
    QTest::keyClick(&player, Qt::Key_Home);
    QCOMPARE(player.currentFrame(), 0);
    QTest::keyClick(&player, Qt::Key_Right);
    QCOMPARE(player.currentFrame(), 1);
    QTest::keyClick(&player, Qt::Key_End);
    QCOMPARE(player.currentFrame(), 119);
    QTest::keyClick(&player, Qt::Key_Left);
    QCOMPARE(player.currentFrame(), 118);
  }

  void speedIsClampedAndSetsTheFrameRate() {
    ReplayPlayerWidget player;
    QVERIFY(player.openFile(m_file, nullptr));
    QCOMPARE(player.speed(), 1.0);
    QCOMPARE(player.framesPerSecond(), 50.0);  // 0.02 s per step in real time
    player.speedBox()->setValue(2.0);
    QCOMPARE(player.speed(), 2.0);
    QCOMPARE(player.framesPerSecond(), 100.0);
    player.setSpeed(50.0);
    QCOMPARE(player.speed(), 10.0);
    QCOMPARE(player.speedBox()->value(), 10.0);
    player.setSpeed(0.01);
    QCOMPARE(player.speed(), 0.1);
  }

  void playRunsToTheEndAndStops() {
    ReplayPlayerWidget player;
    QVERIFY(player.openFile(m_file, nullptr));
    player.setSpeed(10.0);
    QSignalSpy playing(&player, &ReplayPlayerWidget::playingChanged);
    player.playButton()->click();
    QVERIFY(player.isPlaying());
    QCOMPARE(player.playButton()->text(), QString("Pause"));
    QTRY_VERIFY_WITH_TIMEOUT(player.currentFrame() > 0, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(!player.isPlaying(), 10000);
    QCOMPARE(player.currentFrame(), 119);
    QCOMPARE(playing.count(), 2);
    // Play again from the end restarts at the first frame; pause holds the frame.
    player.setSpeed(0.1);
    player.play();
    QCOMPARE(player.currentFrame(), 0);
    player.pause();
    const int held = player.currentFrame();
    QTest::qWait(100);
    QCOMPARE(player.currentFrame(), held);
  }

  void rescoringChangesTheNewReturn() {
    ReplayPlayerWidget player;
    QVERIFY(player.openFile(m_file, nullptr));
    const double recorded = player.episode().header.recordedReturn;
    QCOMPARE(player.oldReturn(), recorded);
    QCOMPARE(player.newReturn(), recorded);
    QSignalSpy rescored(&player, &ReplayPlayerWidget::rescored);
    // Dropping the centre penalty leaves 1 per step.
    QVERIFY(!player.overlayText().contains("re-scored"));
    QVERIFY(player.setWeight("center", 0.0));
    QCOMPARE(player.newReturn(), 120.0);
    QVERIFY(player.overlayText().contains("re-scored reward: 1"));
    QVERIFY(player.newReturnText().contains("120"));
    QCOMPARE(player.oldReturn(), recorded);
    // Editing the spin box itself re-scores too.
    player.weightBox("alive")->setValue(2.0);
    QCOMPARE(player.newReturn(), 240.0);
    QVERIFY(rescored.count() >= 2);
    QCOMPARE(rescored.last().at(1).toDouble(), 240.0);
    QVERIFY(!player.setWeight("missing", 1.0));
    player.resetWeights();
    QCOMPARE(player.newReturn(), recorded);
  }

  void corruptAndTruncatedFilesGiveAnErrorNamingThem() {
    ReplayPlayerWidget player;
    QVERIFY(player.openFile(m_file, nullptr));
    QSignalSpy failed(&player, &ReplayPlayerWidget::loadFailed);

    const QString garbage = m_dir.filePath("garbage.dreplay");
    {
      QFile f(garbage);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("this is not a replay");
    }
    QString error;
    QVERIFY(!player.openFile(garbage, &error));
    QVERIFY2(error.contains("garbage.dreplay"), qPrintable(error));
    QCOMPARE(failed.count(), 1);

    const std::string bytes = dojo::core::readWholeFile(m_file.toStdString());
    const QString cut = m_dir.filePath("cut.dreplay");
    dojo::core::writeFileAtomically(cut.toStdString(), bytes.substr(0, bytes.size() / 2));
    QVERIFY(!player.openFile(cut, &error));
    QVERIFY2(error.contains("cut.dreplay"), qPrintable(error));
    QVERIFY(!player.openFile(m_dir.filePath("missing.dreplay"), &error));
    QVERIFY(error.contains("no such file"));
    // The episode shown before stays.
    QVERIFY(player.hasEpisode());
    QCOMPARE(player.filePath(), m_file);
    QCOMPARE(player.frameCount(), 120);
  }
};

QTEST_MAIN(ReplayPlayerTest)
#include "replay_player_test.moc"
