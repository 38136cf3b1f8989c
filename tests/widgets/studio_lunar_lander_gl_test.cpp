// The studio drawing lunar_lander at 1280 × 800 under Xvfb while PPO trains: terrain, pad flags,
// hull, legs and flames in the 3D viewport. The screenshot is saved as
// DOJO_ARTIFACT_DIR/studio_lunar_lander.png.

#include <QtTest>

#include <QDir>
#include <QImage>
#include <QTemporaryDir>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "core/train/session.h"
#include "screenshot_checks.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/viewport/viewport_widget.h"

class StudioLunarLanderTest : public QObject {
  Q_OBJECT

 private slots:
  void drawsTheLanderWhileTraining() {
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.setConfig(dojo::app::presetConfig("lunar_lander", "ppo"));
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.viewport()->isRendererReady());

    // Train until a few episodes have been plotted, so the viewport shows a lander in flight.
    window.trainAction()->trigger();
    const QString runId = window.controller()->runId();
    auto episodes = [&] {
      const auto* series = window.plotModel()->series(runId, QStringLiteral("rollout/ep_return"));
      return series ? series->size() : std::size_t{0};
    };
    QTRY_VERIFY_WITH_TIMEOUT(episodes() >= 3, 60000);
    QTest::qWait(300);

    const QImage image = window.grab().toImage();
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("studio_lunar_lander.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    const QString view =
        dojo::widgets_test::checkNotBlank(image, dojo::widgets_test::regionIn(image, window.viewport(), &window));
    QVERIFY2(view.isEmpty(), qPrintable(view));
    window.controller()->stopAndWait();
  }
};

QTEST_MAIN(StudioLunarLanderTest)
#include "studio_lunar_lander_gl_test.moc"
