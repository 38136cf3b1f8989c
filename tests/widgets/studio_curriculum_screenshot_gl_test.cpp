// The studio at 1280 × 800 under Xvfb training the first scene of the executable's catalog that
// declares a curriculum: the status bar shows the level, the curriculum/level plot rises and its
// advances are marked; the screenshot is saved as DOJO_ARTIFACT_DIR/studio_curriculum.png.
// Skipped while no registered scene declares a curriculum.

#include <QtTest>

#include <QComboBox>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/session_status_controller.h"
#include "app/studio/training_controller.h"
#include "screenshot_checks.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"

class StudioCurriculumScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshotOfACurriculumRun() {
    // The first scene with a curriculum, with its default algorithm's preset.
    const dojo::core::SceneEntry* scene = nullptr;
    for (const auto& entry : dojo::app::appCatalog().scenes.entries())
      if (!entry.curriculum.empty()) {
        scene = &entry;
        break;
      }
    if (!scene) QSKIP("no registered scene declares a curriculum");
    // The gripper's SAC from pixels needs thousands of episodes before its first advance; a scene
    // whose curriculum a fresh policy can pass within a GUI test has yet to declare one.
    if (scene->id == "gripper_grasp") QSKIP("gripper_grasp's curriculum does not advance within a GUI test");
    dojo::core::RunConfig config = dojo::app::presetConfig(scene->id, scene->defaultAlgorithm);
    // A short window and an easy threshold, so advances come within seconds.
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"trainer.curriculum.enabled", "true"},
                                                          {"trainer.curriculum.window", "10"},
                                                          {"trainer.curriculum.threshold", "0.2"},
                                                          {"trainer.curriculum.steps", "8"}})
      dojo::core::applyOverride(config, {key, value});

    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.setConfig(config);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.speedCombo()->setCurrentIndex(window.speedCombo()->count() - 1);  // as fast as possible

    // Train until at least two advances are marked and the status bar shows a level above 0.
    window.trainAction()->trigger();
    const QString runId = window.controller()->runId();
    QTRY_VERIFY_WITH_TIMEOUT(window.plotModel()->events(runId).size() >= 2, 120000);
    QTRY_VERIFY_WITH_TIMEOUT(window.controller()->session()->state().curriculumLevel > 0.0, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(window.sessionStatus()->curriculumText().startsWith("Level"), 60000);
    QVERIFY(window.plotModel()->events(runId).front().label.startsWith(QString::fromUtf8("λ ")));
    // Show only the level's plots ("curriculum/level", suffixed when the scene has several
    // behaviours), so they are on screen; the returns' plots show the same markers.
    QStringList levelKeys;
    for (const QString& key : window.plotModel()->keysOfRun(runId))
      if (key.startsWith("curriculum/level")) levelKeys << key;
    QVERIFY(!levelKeys.isEmpty());
    window.plotPanel()->setShownKeys(levelKeys);
    QVERIFY(window.plotPanel()->selectPlot(levelKeys.front()));
    QTest::qWait(300);

    // The whole window, the level plot in front, kept as an artifact and checked for content.
    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) plot->replotNow();
    const QImage image = window.grab().toImage();
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("studio_curriculum.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    for (const QString& key : levelKeys) {
      dojo::widgets::PlotWidget* level = window.plotPanel()->plotForKey(key);
      QVERIFY(level);
      const QString curves = dojo::widgets_test::checkPlotCurves(*level, image, &window);
      QVERIFY2(curves.isEmpty(), qPrintable(curves));
    }
    qInfo("%s", qPrintable(window.sessionStatus()->curriculumText()));
    window.controller()->stopAndWait();
  }
};

QTEST_MAIN(StudioCurriculumScreenshotTest)
#include "studio_curriculum_screenshot_gl_test.moc"
