// The steps-to-goal figure from run folders: goal reaches read from metrics.csv (rows with
// reward/steps_to_goal > 0), running median per seed, median over seeds on a common grid, task
// boundaries from config.yaml; a study window shows it for the selected maze cells; a malformed
// metrics.csv is reported with its file and line.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cmath>

#include "app/studio/study_steps_to_goal.h"
#include "app/studio/study_steps_to_goal_panel.h"
#include "app/studio/study_window.h"
#include "test_files.h"
#include "widgets/study/study_browser_widget.h"

using namespace dojo::app;

namespace {

// A maze run of 300 steps, 100 per task, whose reaches take the given steps (one episode each;
// a truncated episode without a reach in between).
void writeRun(const QString& dir, const std::vector<int>& taken) {
  writeText(dir + "/config.yaml",
            "scene:\n  id: maze\n  params: {steps_per_task: 100, task: battery}\ntrainer:\n  steps: 300\n");
  QByteArray csv = "step,episode,behaviour,agent,return,length,success,wall_time,reward/steps_to_goal\n";
  int step = 0, episode = 0;
  for (int t : taken) {
    step += t;
    csv += QByteArray::number(step) + "," + QByteArray::number(++episode) + ",agent,0,1," + QByteArray::number(t) +
           ",1,0.1," + QByteArray::number(t) + "\n";
    if (episode == 2) csv += QByteArray::number(step) + "," + QByteArray::number(++episode) + ",agent,0,0,0,0,0.1,0\n";
  }
  writeText(dir + "/metrics.csv", csv);
}

}  // namespace

class StudioMazeStepsToGoalTest : public QObject {
  Q_OBJECT

 private slots:
  void readsTheReaches() {
    QTemporaryDir dir;
    writeRun(dir.path(), {10, 30, 20});
    GoalReachSeries reaches;
    QVERIFY(readGoalReaches(dir.path(), reaches));
    QCOMPARE(reaches.steps, (std::vector<double>{10, 40, 60}));
    QCOMPARE(reaches.stepsTaken, (std::vector<double>{10, 30, 20}));
    const MazeTaskLayout layout = readMazeTaskLayout(dir.path());
    QCOMPARE(layout.stepsPerTask, 100LL);
    QCOMPARE(layout.totalSteps, 300LL);
  }

  void figureCombinesSeedsOnOneGrid() {
    QTemporaryDir dir;
    writeRun(dir.filePath("a1"), {10, 30, 20, 100, 140});  // reaches at 10 40 60 160 300
    writeRun(dir.filePath("a2"), {50, 50, 50, 50, 50, 50});
    StepsToGoalOptions options;
    options.window = 2;
    options.gridPoints = 3;  // x = 100, 200, 300
    StepsToGoalFigure figure;
    QVERIFY(computeStepsToGoal({{"a", {dir.filePath("a1"), dir.filePath("a2")}}}, options, figure));
    QCOMPARE(figure.taskBoundaries, (std::vector<double>{100, 200}));
    QCOMPARE(figure.curves.size(), std::size_t{1});
    const auto& curve = figure.curves[0];
    QCOMPARE(curve.x, (std::vector<double>{100, 200, 300}));
    // a1 running medians (window 2): 10, 20, 25, 60, 120; a2: 50 everywhere.
    // At 100: a1 = 25, a2 = 50 → 37.5; at 200: a1 = 60 → 55; at 300: a1 = 120 → 85.
    QCOMPARE(curve.y, (std::vector<double>{37.5, 55, 85}));
    QCOMPARE(curve.lo[2], 50.0);
    QCOMPARE(curve.hi[2], 120.0);
    QVERIFY(curve.name.contains("2 seeds"));
  }

  void malformedMetricsNameTheLine() {
    QTemporaryDir dir;
    writeRun(dir.path(), {10, 30, 20});
    writeText(dir.filePath("metrics.csv"), "step,episode,reward/steps_to_goal\n10,1,10\nx,2,5\n30,3,3\n");
    StepsToGoalFigure figure;
    QString error;
    QVERIFY(!computeStepsToGoal({{"a", {dir.path()}}}, {}, figure, &error));
    QVERIFY2(error.contains("metrics.csv:3"), qPrintable(error));
  }

  void studyWindowPlotsSelectedMazeCells() {
    QTemporaryDir dir;
    writeRun(dir.filePath("runs/m/seed1"), {10, 30, 20});
    writeText(dir.filePath("study.json"),
              R"({"name":"s","cells":[{"name":"m","scene":"maze","algorithm":"dqn","levels":{"method":"m"}}],)"
              R"("runs":[{"cell":"m","seed":1,"folder":"runs/m/seed1","status":"finished","wall_time":1}]})");
    StudyWindow window;
    QVERIFY(window.openStudy(dir.path()));
    window.browser()->selectCells({"m"});
    QCOMPARE(window.stepsToGoal()->plot()->curves().size(), std::size_t{1});
    QCOMPARE(window.stepsToGoal()->plot()->verticalLineCount(), 2);
    window.stepsToGoal()->setWindow(1);
    QCOMPARE(window.stepsToGoal()->plot()->curves()[0].y.back(), 20.0);
  }
};

QTEST_MAIN(StudioMazeStepsToGoalTest)
#include "studio_maze_steps_to_goal_test.moc"
