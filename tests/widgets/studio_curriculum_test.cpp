// The curriculum in the studio, on the offscreen platform: the status bar shows the level only for
// runs with a curriculum; the live bridge turns the level into the curriculum/level plot and each
// advance into a marker; a run folder read back gives the same key and markers.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>

#include "app/studio/session_bridge.h"
#include "app/studio/session_status_controller.h"
#include "app/studio/training_controller.h"
#include "core/train/run_directory.h"
#include "core/train/run_log_writer.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/runs/run_metrics_loader.h"

using namespace dojo;

namespace {

// One behaviour that defines success, as a curriculum scene has.
core::BehaviourInfo successBehaviour() {
  core::BehaviourInfo info;
  info.name = "agent";
  info.definesSuccess = true;
  info.rewardTerms = {{"task", "task", "", 1.0}};
  return info;
}

// The events.jsonl line of an advance from 0.25 to 0.375 at step 800, as Session writes it.
const std::string kAdvance =
    "{\"step\":800,\"type\":\"curriculum\",\"reason\":\"advance\",\"episode\":200,\"old\":0.25,\"new\":0.375,"
    "\"success_rate\":0.91,\"window_episodes\":100,\"wall_time\":2.5}";
// A live edit of the level: its "param" line marks the plots, its curriculum line does not again.
const std::string kEdit =
    "{\"step\":900,\"type\":\"curriculum\",\"reason\":\"edit\",\"episode\":220,\"old\":0.375,\"new\":1,"
    "\"success_rate\":0.4,\"window_episodes\":20,\"wall_time\":2.7}";

// An episode record at `step` logged at curriculum level `level`.
core::EpisodeRecord episodeAt(long long step, long long episode, double level) {
  core::EpisodeRecord record;
  record.step = step;
  record.episode = episode;
  record.behaviourName = "agent";
  record.summary.episodeReturn = 1.0;
  record.summary.length = 4;
  record.summary.success = true;
  record.summary.termSums = Eigen::VectorXd::Ones(1);
  record.curriculumLevel = level;
  return record;
}

}  // namespace

class StudioCurriculumTest : public QObject {
  Q_OBJECT

 private slots:
  void statusBarShowsTheLevelOnlyWithACurriculum() {
    QTemporaryDir workspace;
    widgets::MetricSeriesModel model;
    app::TrainingController controller(workspace.path(), &model);
    QStatusBar bar;
    app::SessionStatusController status(&controller, &bar);
    bar.show();
    QVERIFY(status.curriculumText().isEmpty());

    core::SessionState state;
    state.curriculumEnabled = true;
    state.curriculumLevel = 0.375;
    emit controller.stateUpdated(state);
    QCOMPARE(status.curriculumText(), QString::fromUtf8("Level λ 0.375"));
    bool shown = false;
    for (QLabel* label : bar.findChildren<QLabel*>())
      if (label->text() == status.curriculumText()) shown = label->isVisible();
    QVERIFY(shown);

    state.curriculumEnabled = false;
    emit controller.stateUpdated(state);
    QVERIFY(status.curriculumText().isEmpty());
  }

  void liveBridgePlotsTheLevelAndMarksAdvances() {
    app::SessionBridge bridge({successBehaviour()});
    bridge.onEpisode(episodeAt(40, 10, 0.25));
    bridge.onEpisode(episodeAt(800, 200, 0.375));
    bridge.onEvent({800, "curriculum", kAdvance});
    bridge.onEvent({900, "curriculum", kEdit});
    app::SessionBridge::Pending pending;
    bridge.take(pending);

    // The level is a plot of its own, one point per episode.
    QVERIFY(pending.points.count("curriculum/level"));
    const auto& points = pending.points.at("curriculum/level");
    QCOMPARE(static_cast<int>(points.size()), 2);
    QCOMPARE(points[0].value, 0.25);
    QCOMPARE(points[1].value, 0.375);
    QCOMPARE(points[1].step, 800.0);

    // One marker, for the advance; both events reach the log.
    QCOMPARE(static_cast<int>(pending.markers.size()), 1);
    QCOMPARE(pending.markers[0].step, 800.0);
    QCOMPARE(pending.markers[0].label, QString::fromUtf8("λ 0.375"));
    QVERIFY2(pending.markers[0].tooltip.contains(QString::fromUtf8("0.25 → 0.375")),
             qPrintable(pending.markers[0].tooltip));
    QVERIFY(pending.markers[0].tooltip.contains("0.91"));
    QCOMPARE(static_cast<int>(pending.log.size()), 2);
    QVERIFY(!app::curriculumEventMarker(kEdit).has_value());
    QVERIFY(!app::curriculumEventMarker("{\"type\":\"curriculum\"").has_value());  // malformed
  }

  void aRunFolderGivesTheSameKeyAndMarkers() {
    // metrics.csv with the curriculum_level column and events.jsonl with an advance, as Session writes them.
    QTemporaryDir dir;
    const QString runDir = dir.filePath("run");
    const core::RunLogWriter writer(core::RunLogSchema({successBehaviour()}, {"loss"}, true), "test_algo");
    core::RunDirectory run(runDir.toStdString());
    run.create(writer.headers());
    run.append(core::RunLog::Metrics, writer.episodeRow(episodeAt(40, 10, 0.25)));
    run.append(core::RunLog::Metrics, writer.episodeRow(episodeAt(800, 200, 0.375)));
    run.append(core::RunLog::Events, kAdvance);
    run.append(core::RunLog::Events, kEdit);
    run.sync();

    widgets::MetricBatch batch;
    QString error;
    QVERIFY2(widgets::loadRunMetrics(runDir, "run", batch, &error), qPrintable(error));
    bool found = false;
    for (const auto& series : batch.series)
      if (series.key == "curriculum/level") {
        found = true;
        QCOMPARE(static_cast<int>(series.points.size()), 2);
        QCOMPARE(series.points[1].value, 0.375);
      }
    QVERIFY(found);
    QCOMPARE(static_cast<int>(batch.events.size()), 1);
    QCOMPARE(batch.events[0].label, QString::fromUtf8("λ 0.375"));
    QCOMPARE(batch.events[0].step, 800.0);
  }
};

QTEST_MAIN(StudioCurriculumTest)
#include "studio_curriculum_test.moc"
