// Under Xvfb: the sweep window over a sweep folder, saved as DOJO_ARTIFACT_DIR/studio_sweep.png
// (the trials table beside the importance chart), and its importance chart as
// DOJO_ARTIFACT_DIR/sweep_importances.png. The folder is DOJO_SCREENSHOT_SWEEP (a real sweep,
// refreshed once through the worker program) or the tests' generated one.

#include <QtTest>

#include <QTabWidget>
#include <QTemporaryDir>

#include "app/studio/sweep_window.h"
#include "screenshot_checks.h"
#include "sweep_test_state.h"

class StudioSweepScreenshotGlTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshot() {
    QTemporaryDir generated;
    QString folder = qEnvironmentVariable("DOJO_SCREENSHOT_SWEEP");
    if (folder.isEmpty()) {
      writeTinySweepState(generated.path());
      folder = generated.path();
    }
    dojo::app::SweepWindow window;
    QVERIFY(window.openSweep(folder));
    if (qEnvironmentVariableIsSet("DOJO_SCREENSHOT_SWEEP")) {
      QSignalSpy shown(&window, &dojo::app::SweepWindow::stateShown);
      QVERIFY(shown.wait(30000));
    }
    window.setRefreshInterval(0);
    window.tabs()->setCurrentIndex(qEnvironmentVariableIntValue("DOJO_SCREENSHOT_SWEEP_TAB"));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTest::qWait(300);
    const QImage image = window.grab().toImage();
    const QString saved = dojo::widgets_test::saveScreenshot(image, QString(DOJO_ARTIFACT_DIR) + "/studio_sweep.png");
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    const QString shown = dojo::widgets_test::checkNotBlank(image, image.rect(), 24, 0.03);
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
    QVERIFY(window.exportImportances(QString(DOJO_ARTIFACT_DIR) + "/sweep_importances.png"));
  }
};

QTEST_MAIN(StudioSweepScreenshotGlTest)
#include "studio_sweep_screenshot_gl_test.moc"
