// The studio main window at 1280 × 800 under Xvfb while the default session trains; the
// screenshot is saved as DOJO_ARTIFACT_DIR/studio_training.png (and studio_crawler.png for the
// 25-agent crawler).

#include <QtTest>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "core/base/resource_dir.h"
#include "core/train/session.h"
#include "screenshot_checks.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/runs/run_details_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace {

using dojo::widgets_test::checkNotBlank;
using dojo::widgets_test::checkPlotCurves;
using dojo::widgets_test::regionIn;

// Which dock holds the bottom area in a shot: the plots (then they must show curves) or the runs.
enum class BottomDock { Plots, Runs };

// Saves a window grab as DOJO_ARTIFACT_DIR/<name> and checks that the 3D view shows a scene and,
// with the plot dock in front, that at least one plot is on screen and each one on screen has
// drawn its curves.
QString checkStudioShot(const dojo::app::MainWindow& window, const QImage& image, const QString& name,
                        BottomDock bottom = BottomDock::Plots) {
  QStringList problems;
  const QString saved = dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath(name));
  if (!saved.isEmpty()) problems << saved;
  if (window.viewport()->isVisible()) {
    const QString view = checkNotBlank(image, regionIn(image, window.viewport(), &window));
    if (!view.isEmpty()) problems << "viewport: " + view;
  }
  if (bottom != BottomDock::Plots) return problems.join('\n');
  int plots = 0;
  for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) {
    if (!dojo::widgets_test::plotDataVisibleIn(*plot, &window)) continue;
    ++plots;
    const QString curves = checkPlotCurves(*plot, image, &window);
    if (!curves.isEmpty()) problems << curves;
  }
  if (plots == 0) problems << "the plot dock shows no plot";
  return problems.join('\n');
}

}  // namespace

class StudioScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void screenshotOfTheDefaultSession() {
    // The session the studio opens with: the two-arm reach, one CACLA learner per hand.
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.viewport()->isRendererReady());
    QCOMPARE(QString::fromStdString(window.controller()->config().sceneId), QString("bimanual_reach"));
    window.speedCombo()->setCurrentIndex(window.speedCombo()->count() - 1);  // as fast as possible

    window.trainAction()->trigger();
    const QString runId = window.controller()->runId();
    auto count = [&](const char* key) {
      const auto* series = window.plotModel()->series(runId, QString::fromLatin1(key));
      return series ? series->size() : std::size_t{0};
    };
    QTRY_VERIFY_WITH_TIMEOUT(count("rollout/ep_return/right_hand") >= 40, 60000);
    // A live exploration edit for both hands' learner, marked on the plots.
    QVERIFY(window.controller()->editParam("algorithm", "sigma_decay", dojo::core::ParamValue(0.995)));
    QTRY_VERIFY_WITH_TIMEOUT(!window.plotModel()->events(runId).empty(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(
        count("rollout/ep_return/right_hand") >= 150 && count("rollout/ep_return/left_hand") >= 150, 90000);
    QTest::qWait(300);

    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) plot->replotNow();
    const QImage image = window.grab().toImage();
    const QString check = checkStudioShot(window, image, "studio_bimanual.png");
    QVERIFY2(check.isEmpty(), qPrintable(check));
    window.controller()->stopAndWait();
  }

  void screenshotOfTheCrawler() {
    // The crawler's PPO preset: 25 agents of one behaviour in a shared world, all drawn.
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.setConfig(dojo::app::presetConfig("crawler", "ppo"));
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.viewport()->isRendererReady());
    window.speedCombo()->setCurrentIndex(window.speedCombo()->count() - 1);
    window.trainAction()->trigger();
    const QString runId = window.controller()->runId();
    auto count = [&](const char* key) {
      const auto* series = window.plotModel()->series(runId, QString::fromLatin1(key));
      return series ? series->size() : std::size_t{0};
    };
    QTRY_VERIFY_WITH_TIMEOUT(count("rollout/ep_return") >= 100, 240000);
    QTest::qWait(300);
    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) plot->replotNow();
    const QImage image = window.grab().toImage();
    const QString check = checkStudioShot(window, image, "studio_crawler.png");
    QVERIFY2(check.isEmpty(), qPrintable(check));
    window.controller()->stopAndWait();
  }

  void screenshotWhileTraining() {
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.setConfig(dojo::app::presetConfig("cartpole", "ppo"));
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
    qInfo("plotted %zu episodes, last at step %.0f (episode %.0f); session at step %lld, episode %lld", returns->size(),
          last.step, last.episode, state.steps, state.episodes);
    // The session publishes its counters just after it hands out the episode, so under load the
    // state may lag the newest point for a moment; it must catch up.
    QTRY_VERIFY_WITH_TIMEOUT(last.step <= static_cast<double>(window.controller()->session()->state().steps), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(last.episode <= static_cast<double>(window.controller()->session()->state().episodes),
                             5000);

    // Grab the whole window (the GL viewport included) and keep it as an artifact.
    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) plot->replotNow();
    const QImage image = window.grab().toImage();
    QCOMPARE(image.size(), QSize(1280, 800) * window.devicePixelRatio());
    const QString check = checkStudioShot(window, image, "studio_training.png");
    QVERIFY2(check.isEmpty(), qPrintable(check));
    // One run per plot: no legend over the data; the step ticks fit their axis.
    for (dojo::widgets::PlotWidget* plot : window.plotPanel()->shownPlots()) QVERIFY(!plot->isLegendShown());
    window.controller()->stopAndWait();
  }

  void screenshotOfTheRunBrowser() {
    // A workspace with two finished runs (one with a live edit), a fork, a crashed run and a corrupt folder.
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    const QDir runs(QDir(workspace.path()).filePath("runs"));
    QVERIFY(QDir().mkpath(runs.path()));
    auto config = [](long long steps, const char* lr) {
      dojo::core::RunConfig c = dojo::app::presetConfig("cartpole", "ppo");
      for (const auto& [key, value] :
           std::vector<std::pair<std::string, std::string>>{{"trainer.steps", std::to_string(steps)},
                                                            {"trainer.checkpoint_every", "2048"},
                                                            {"trainer.eval_every", "2048"},
                                                            {"trainer.eval_episodes", "3"},
                                                            {"algorithm.learning_rate", lr}})
        dojo::core::applyOverride(c, {key, value});
      return c;
    };
    {
      dojo::core::Session session(dojo::app::appCatalog(), config(8192, "1e-3"),
                                  runs.filePath("cartpole-ppo-lr1e-3").toStdString());
      session.start();
      QTest::qWait(20);
      session.submit("algorithm", "learning_rate", "5.0e-4");
      session.wait();
    }
    {
      dojo::core::Session session(dojo::app::appCatalog(), config(8192, "3e-4"),
                                  runs.filePath("cartpole-ppo-lr3e-4").toStdString());
      session.start();
      session.wait();
    }
    {
      dojo::core::Session session(dojo::app::appCatalog(), config(16384, "1e-3"),
                                  runs.filePath("cartpole-ppo-crashed").toStdString());
      session.start(true);
      session.step(256);
      QTRY_VERIFY_WITH_TIMEOUT(session.state().steps == 2048, 60000);
    }
    {
      QFile summary(runs.filePath("cartpole-ppo-crashed/summary.json"));
      QVERIFY(summary.open(QIODevice::ReadWrite));
      QByteArray text = summary.readAll().replace("\"status\":\"interrupted\"", "\"status\":\"running\"");
      summary.resize(0);
      summary.write(text);
    }
    {
      // The lock its dead process left behind.
      QFile lock(runs.filePath("cartpole-ppo-crashed/run.lock"));
      QVERIFY(lock.open(QIODevice::WriteOnly));
      lock.write("999999999\n" + QSysInfo::machineHostName().toUtf8() + "\n");
    }
    QVERIFY(QDir().mkpath(runs.filePath("broken-run")));
    {
      QFile summary(runs.filePath("broken-run/summary.json"));
      QVERIFY(summary.open(QIODevice::WriteOnly));
      summary.write("{\"status\": ");
    }

    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(static_cast<int>(window.runBrowser()->records().size()), 4);

    // Compare the two finished runs in the plots, then show the browser with the edited run selected.
    window.runBrowser()->selectRuns({runs.filePath("cartpole-ppo-lr1e-3"), runs.filePath("cartpole-ppo-lr3e-4")});
    window.runBrowser()->openPlotsOfSelection();
    QDockWidget* dock = window.runsDock();
    dock->raise();
    window.logDock()->hide();
    window.resizeDocks({dock}, {window.height() * 55 / 100}, Qt::Vertical);
    QTest::qWait(300);
    QVERIFY(window.runBrowser()->details()->timelineTable()->rowCount() > 0);
    QCOMPARE(window.runBrowser()->interruptedRuns().size(), std::size_t{1});
    const QImage image = window.grab().toImage();
    const QString check = checkStudioShot(window, image, "run_browser.png", BottomDock::Runs);
    QVERIFY2(check.isEmpty(), qPrintable(check));
    const QString browser = checkNotBlank(image, regionIn(image, window.runBrowser(), &window), 24, 0.03);
    QVERIFY2(browser.isEmpty(), qPrintable("run browser: " + browser));

    // The two runs overlaid in the plots: both curves drawn, named in a legend outside the data.
    window.plotDock()->raise();
    QTest::qWait(300);
    dojo::widgets::PlotWidget* returns = window.plotPanel()->plotForKey("rollout/ep_return");
    QVERIFY(returns);
    returns->replotNow();
    QVERIFY(returns->isLegendShown());
    QCOMPARE(returns->legendNames().size(), 2);
    const QImage compared = window.grab().toImage();
    const QString curves = checkStudioShot(window, compared, "studio_two_runs.png");
    QVERIFY2(curves.isEmpty(), qPrintable(curves));
  }
  void editedSceneTrainsInTheStudio() {
    // The Edit scene tab opens the session's scene file; a saved edit becomes the session's
    // scene_file, the editor locks while the run trains, and the run keeps a copy of the file.
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    dojo::app::MainWindow window(workspace.path());
    window.setCloseQuestionHook([] { return true; });
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString shipped =
        QString::fromStdString((dojo::core::resourceDir() / "scenes" / "bimanual_reach.yaml").string());
    QCOMPARE(QFileInfo(window.sceneEditor()->currentFile()), QFileInfo(shipped));
    QVERIFY(window.centralTabs()->tabText(1).contains("bimanual_reach.yaml"));

    // Edit a copy: one more box, saved from the editor's own Save action.
    const QString copy = QDir(workspace.path()).filePath("my_reach.yaml");
    QVERIFY(QFile::copy(shipped, copy));
    QVERIFY(window.sceneEditor()->openFile(copy));
    window.centralTabs()->setCurrentIndex(1);
    QVERIFY(window.sceneEditor()->addItem(dojo::widgets::PaletteKind::Box));
    const auto* document = window.sceneEditor()->document();
    const std::string boxName = dojo::widgets::sceneItemName(document->scene(), document->selection());
    QVERIFY(!boxName.empty());
    QVERIFY(window.centralTabs()->tabText(1).endsWith("*"));
    window.sceneEditor()->action("save")->trigger();
    QVERIFY(!window.sceneEditor()->document()->isDirty());
    const auto& sceneParams = window.controller()->config().section("scene");
    QCOMPARE(QFileInfo(QString::fromStdString(std::get<std::string>(sceneParams.value("scene_file")))),
             QFileInfo(copy));
    QTest::qWait(300);
    QDockWidget* plotDock = window.plotDock();
    QVERIFY(!plotDock->isVisible());  // the editor has the window to itself
    const QImage image = window.grab().toImage();
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("studio_scene_editor.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    const QString editorView = checkNotBlank(image, regionIn(image, window.sceneEditor()->viewport(), &window));
    QVERIFY2(editorView.isEmpty(), qPrintable("scene editor view: " + editorView));
    window.centralTabs()->setCurrentIndex(0);
    QVERIFY(plotDock->isVisible());

    // Train on it: edits lock, and the run folder records the scene file it used.
    window.speedCombo()->setCurrentIndex(window.speedCombo()->count() - 1);
    window.trainAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window.controller()->isSessionActive(), 30000);
    QVERIFY(window.sceneEditor()->isReadOnly());
    QFile used(QDir(window.controller()->runDirectory()).filePath("scene.yaml"));
    QTRY_VERIFY_WITH_TIMEOUT(used.exists(), 30000);
    QVERIFY(used.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(used.readAll()).contains(QString::fromStdString(boxName)));
    window.controller()->stopAndWait();
    QTRY_VERIFY_WITH_TIMEOUT(!window.sceneEditor()->isReadOnly(), 30000);
  }
};

QTEST_MAIN(StudioScreenshotTest)
#include "studio_screenshot_gl_test.moc"
