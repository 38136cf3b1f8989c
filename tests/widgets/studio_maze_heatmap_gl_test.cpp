// Under Xvfb: the maze editor with a value heatmap over maze 1 and the study window with a cell's
// curves, saved as DOJO_ARTIFACT_DIR/maze_heatmap.png and study_browser.png.
//
// The heatmap comes from a short DQN maze run trained here (or from DOJO_SCREENSHOT_MAZE_RUN, a
// maze run folder); the study from a generated folder (or DOJO_SCREENSHOT_STUDY, a study folder).

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QUndoStack>

#include <cmath>

#include "app/app_catalog.h"
#include "app/studio/maze_editor_widget.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/study_steps_to_goal_panel.h"
#include "app/studio/study_window.h"
#include "core/base/resource_dir.h"
#include "core/train/session.h"
#include "screenshot_checks.h"
#include "test_files.h"
#include "widgets/study/study_browser_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace {

// A DQN run on maze 1 short enough for a test, with one checkpoint at its end.
void trainTinyMazeRun(const QString& runDir) {
  dojo::core::RunConfig config = dojo::app::presetConfig("maze", "dqn");
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"scene.maze_file", (dojo::core::resourceDir() / "mazes/maze1.txt").string()},
           {"scene.steps_per_task", "1000"},
           {"trainer.steps", "2000"},
           {"trainer.checkpoint_every", "2000"},
           {"algorithm.exploration_steps", "1000"}})
    dojo::core::applyOverride(config, {key, value});
  dojo::core::Session session(dojo::app::appCatalog(), config, runDir.toStdString());
  session.start();
  session.wait();
}

// A finished two-cell study whose curves fall over 3 tasks.
void writeStudy(const QString& dir) {
  QByteArray json = R"({"name":"maze_demo","cells":[)";
  json += R"({"name":"dqn__maze1","scene":"maze","algorithm":"dqn","levels":{"method":"dqn","maze":"maze1"}},)";
  json +=
      R"({"name":"random__maze1","scene":"maze","algorithm":"random","levels":{"method":"random","maze":"maze1"}}],"runs":[)";
  QByteArray aggregate = "cell,method,maze,runs,total_goals_mean,total_goals_pm,total_goals_n\n";
  aggregate += "dqn__maze1,dqn,maze1,3,812,140,3\nrandom__maze1,random,maze1,3,95,12,3\n";
  for (const char* cell : {"dqn__maze1", "random__maze1"}) {
    QByteArray curve = "step,mean,lo,hi,n\n";
    const bool learner = QByteArray(cell).startsWith("dqn");
    for (int i = 1; i <= 60; ++i) {
      const double mean = learner ? 20 + 300.0 / (1 + i % 20) : 310 + 20 * std::sin(i);
      curve += QByteArray::number(i * 5000) + "," + QByteArray::number(mean) + "," + QByteArray::number(mean * 0.8) +
               "," + QByteArray::number(mean * 1.2) + ",3\n";
    }
    writeText(dir + "/curves/" + cell + ".csv", curve);
    for (int seed = 1; seed <= 3; ++seed)
      json += QByteArray(seed == 1 && QByteArray(cell).startsWith("dqn") ? "" : ",") + R"({"cell":")" + cell +
              R"(","seed":)" + QByteArray::number(seed) + R"(,"folder":"runs/)" + cell + "/seed" +
              QByteArray::number(seed) + R"(","status":"finished","wall_time":42.5})";
  }
  writeText(dir + "/study.json", json + "]}");
  writeText(dir + "/aggregate.csv", aggregate);
}

}  // namespace

class StudioMazeHeatmapGlTest : public QObject {
  Q_OBJECT

 private slots:
  void mazeHeatmapScreenshot() {
    QTemporaryDir scratch;
    QString run = qEnvironmentVariable("DOJO_SCREENSHOT_MAZE_RUN");
    if (run.isEmpty()) {
      run = scratch.filePath("dqn_maze1");
      trainTinyMazeRun(run);
    }
    dojo::app::MazeEditorWidget editor;
    editor.setQuiet(true);
    editor.resize(900, 760);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    QString error;
    QVERIFY2(editor.loadHeatmap(run, &error), qPrintable(error));
    QVERIFY(editor.heatmap().has_value());
    QVERIFY(editor.isValid());
    QVERIFY(editor.scene().heatMax > editor.scene().heatMin);
    // A slightly tilted view from the south.
    editor.viewport()->camera().setAngles(-1.5708f, 1.0f);
    editor.viewport()->update();
    QTest::qWait(200);
    QVERIFY(editor.viewport()->isRendererReady());
    QDir().mkpath(DOJO_ARTIFACT_DIR);
    const QString path = QString(DOJO_ARTIFACT_DIR) + "/maze_heatmap.png";
    QVERIFY2(editor.exportPng(path, &error), qPrintable(error));
    const QImage heatmap(path);
    QVERIFY(heatmap.width() > 100);
    // Heat colours on the floor tiles, walls and markers: not an empty frame.
    const QString shown = dojo::widgets_test::checkNotBlank(heatmap, heatmap.rect());
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
    QVERIFY(editor.exportHeatmapCsv(QString(DOJO_ARTIFACT_DIR) + "/maze_heatmap.csv"));
    // Clicking a floor tile through the viewport toggles it (the picking path of the editor).
    const int before = editor.undoStack()->count();
    editor.viewport()->camera().setAngles(-1.5708f, 1.5f);
    editor.viewport()->update();
    QTest::qWait(100);
    const QPoint centre = editor.viewport()->rect().center();
    const int body = editor.viewport()->bodyAt(centre);
    QVERIFY(body >= 0);
    const auto role = editor.scene().roles[static_cast<std::size_t>(body)];
    QTest::mouseClick(editor.viewport(), Qt::LeftButton, {}, centre);
    const bool marker =
        role.kind == dojo::app::MazeBodyRole::Kind::Start || role.kind == dojo::app::MazeBodyRole::Kind::Goal;
    QCOMPARE(editor.undoStack()->count(), before + (marker ? 0 : 1));
  }

  void studyBrowserScreenshot() {
    QTemporaryDir scratch;
    QString study = qEnvironmentVariable("DOJO_SCREENSHOT_STUDY");
    if (study.isEmpty()) {
      study = scratch.filePath("study");
      writeStudy(study);
    }
    dojo::app::StudyWindow window;
    window.resize(1200, 860);
    QVERIFY(window.openStudy(study));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QStringList cells;
    for (const auto& cell : window.browser()->study().cells) cells << cell.name;
    const QString pick = qEnvironmentVariable("DOJO_SCREENSHOT_CELLS");
    window.browser()->selectCells(pick.isEmpty() ? cells.mid(0, 2) : pick.split(','));
    if (qEnvironmentVariableIsSet("DOJO_SCREENSHOT_STEPS_TAB")) window.browser()->plotTabs()->setCurrentIndex(1);
    QTest::qWait(200);
    QVERIFY(!window.browser()->selectedCells().isEmpty());
    const QImage image = window.grab().toImage();
    const QString saved = dojo::widgets_test::saveScreenshot(image, QString(DOJO_ARTIFACT_DIR) + "/study_browser.png");
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    const QString shown = dojo::widgets_test::checkNotBlank(image, image.rect(), 24, 0.03);
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
  }
};

QTEST_MAIN(StudioMazeHeatmapGlTest)
#include "studio_maze_heatmap_gl_test.moc"
