// The studio main window at 1280 × 800 under Xvfb while the default session trains; the
// screenshot is saved as DOJO_ARTIFACT_DIR/studio_training.png.

#include <QtTest>

#include <QAction>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>

#include "app/studio/main_window.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/viewport/viewport_widget.h"

class StudioScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshotWhileTraining() {
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.viewport()->isRendererReady());

    // Train until the plots have a few dozen episodes and at least one update.
    window.trainAction()->trigger();
    const QString runId = window.controller()->runId();
    auto count = [&](const char* key) {
      const auto* series = window.plotModel()->series(runId, QString::fromLatin1(key));
      return series ? series->size() : std::size_t{0};
    };
    QTRY_VERIFY_WITH_TIMEOUT(count("rollout/ep_return") >= 20, 60000);
    // A live learning-rate edit, so the plots show its marker.
    QVERIFY(window.controller()->editParam("algorithm", "learning_rate", dojo::core::ParamValue(5e-4)));
    QTRY_VERIFY_WITH_TIMEOUT(!window.plotModel()->events(runId).empty(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(count("rollout/ep_return") >= 60 && count("train/value_loss") >= 3, 60000);
    QTest::qWait(300);

    // The plotted episodes are the session's: never past its step count, counted by episode.
    const auto* returns = window.plotModel()->series(runId, "rollout/ep_return");
    const auto last = returns->point(returns->size() - 1);
    const auto state = window.controller()->session()->state();
    qInfo("plotted %zu episodes, last at step %.0f (episode %.0f); session at step %lld, episode %lld",
          returns->size(), last.step, last.episode, state.steps, state.episodes);
    QVERIFY(last.step <= static_cast<double>(state.steps));
    QVERIFY(last.episode <= static_cast<double>(state.episodes));

    // Grab the whole window (the GL viewport included) and keep it as an artifact.
    const QImage image = window.grab().toImage();
    QCOMPARE(image.size(), QSize(1280, 800) * window.devicePixelRatio());
    QVERIFY(QDir().mkpath(DOJO_ARTIFACT_DIR));
    const QString path = QDir(DOJO_ARTIFACT_DIR).filePath("studio_training.png");
    QVERIFY(image.save(path));
    QVERIFY(QFileInfo(path).size() > 10000);
    window.controller()->stopAndWait();
  }
};

QTEST_MAIN(StudioScreenshotTest)
#include "studio_screenshot_gl_test.moc"
