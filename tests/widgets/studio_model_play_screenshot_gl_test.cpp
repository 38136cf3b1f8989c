// The studio playing the shipped LunarLander PPO model (File ▸ Open model…, then Play) at 1280 × 800
// under Xvfb: the lander in the viewport, the played episodes' returns in the plots and the
// episode read-out in the status bar; saved as DOJO_ARTIFACT_DIR/studio_model_play.png.
#include <QtTest>

#include <QDir>
#include <QImage>

#include "app/studio/main_window.h"
#include "app/studio/model_play_controller.h"
#include "core/base/resource_dir.h"
#include "screenshot_checks.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/viewport/viewport_widget.h"

class StudioModelPlayScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshotWhilePlaying() {
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    QStringList messages;
    window.setMessageHook([&](const QString& title, const QString& text) { messages << title + ": " + text; });
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.viewport()->isRendererReady());

    // Open the model, play as fast as possible until a few landings are plotted, then at real time.
    dojo::app::ModelPlayController* play = window.modelPlay();
    QVERIFY(play->openModel(
        QString::fromStdString((dojo::core::resourceDir() / "models" / "lunar_lander_ppo.json").string())));
    QVERIFY2(messages.isEmpty(), qPrintable(messages.join('\n')));
    window.speedCombo()->setCurrentIndex(static_cast<int>(dojo::app::TrainingSpeed::Fastest));
    window.trainAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(play->tally().finishedEpisodes >= 6, 60000);
    window.speedCombo()->setCurrentIndex(static_cast<int>(dojo::app::TrainingSpeed::RealTime));
    QTRY_VERIFY_WITH_TIMEOUT(play->tally().episodeSteps >= 60, 60000);
    window.plotPanel()->selectPlot("rollout/ep_return");
    QTest::qWait(300);

    // The shot: the lander drawn, every plot on screen with its curve.
    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) plot->replotNow();
    const QImage image = window.grab().toImage();
    QStringList problems;
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("studio_model_play.png"));
    if (!saved.isEmpty()) problems << saved;
    const QString view =
        dojo::widgets_test::checkNotBlank(image, dojo::widgets_test::regionIn(image, window.viewport(), &window));
    if (!view.isEmpty()) problems << "viewport: " + view;
    int plots = 0;
    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) {
      if (!dojo::widgets_test::plotDataVisibleIn(*plot, &window)) continue;
      ++plots;
      const QString curves = dojo::widgets_test::checkPlotCurves(*plot, image, &window);
      if (!curves.isEmpty()) problems << curves;
    }
    if (plots == 0) problems << "the plot dock shows no plot";
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    QVERIFY(play->statusText().contains("lunar_lander_ppo · episode"));
    window.controller()->stopAndWait();
  }
};

QTEST_MAIN(StudioModelPlayScreenshotTest)
#include "studio_model_play_screenshot_gl_test.moc"
