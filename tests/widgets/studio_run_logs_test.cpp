// The studio's readers of run folders sit on core's one run log reader: a folder written by a
// real Session (one and two behaviours), and one whose behaviour name holds a comma and quotes,
// load into the plots (openRunInModel: the run browser's "open plots" and `robodojo plots`) and
// into the steps-to-goal figure, with the keys the live plots (SessionBridge) use.

#include <QtTest>

#include <QDir>
#include <QTemporaryDir>

#include "app/app_catalog.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/session_bridge.h"
#include "app/studio/study_steps_to_goal.h"
#include "core/train/run_directory.h"
#include "core/train/run_log_writer.h"
#include "core/train/session.h"
#include "test_files.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/runs/run_metrics_loader.h"

using namespace dojo;

namespace {

const std::string kCommaName = "left, \"big\" hand";

// The line count of a text file.
int lineCount(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return -1;
  return static_cast<int>(file.readAll().count('\n'));
}

// A maze-like run of two behaviours (one named with a comma), written as Session writes it.
void writeCommaRun(const QString& dir) {
  core::BehaviourInfo left, right;
  left.name = kCommaName;
  left.rewardTerms = {{"goal", "goal", "", 1.0}, {"steps_to_goal", "steps", "", 0.0}};
  right.name = "right";
  right.rewardTerms = {{"goal", "goal", "", 1.0}};
  const core::RunLogWriter writer(core::RunLogSchema({left, right}, {"loss"}), "test_algo");
  core::RunDirectory run(dir.toStdString());
  run.create(writer.headers());
  for (int i = 1; i <= 4; ++i) {
    core::EpisodeRecord record;
    record.step = 10 * i;
    record.episode = i;
    record.behaviour = i % 2;
    record.behaviourName = record.behaviour == 0 ? kCommaName : "right";
    record.summary.episodeReturn = i;
    record.summary.length = 10;
    record.summary.termSums = Eigen::VectorXd::Ones(record.behaviour == 0 ? 2 : 1);
    if (record.behaviour == 0) record.summary.termSums[1] = 5.0 * i;
    run.append(core::RunLog::Metrics, writer.episodeRow(record));
  }
  core::UpdateRecord update;
  update.step = 20;
  update.update = 1;
  update.behaviourName = kCommaName;
  update.stats = {{"loss", 0.25}};
  run.append(core::RunLog::Train, writer.updateRow(update));
  run.sync();
}

}  // namespace

class StudioRunLogsTest : public QObject {
  Q_OBJECT

 private slots:
  void aRealSessionsFolderLoadsIntoThePlots() {
    QTemporaryDir dir;
    core::RunConfigSources sources;
    sources.text =
        "scene: {id: cartpole, params: {max_episode_steps: 60}}\n"
        "algorithm: {id: ppo, params: {n_steps: 32, batch_size: 32, n_epochs: 2}}\n"
        "trainer: {seed: 7, steps: 800, n_envs: 2, eval_every: 400, eval_episodes: 2, checkpoint_every: 400}\n";
    sources.textName = "test.yaml";
    {
      core::Session session(app::appCatalog(), core::resolveRunConfig(app::appCatalog(), sources),
                            dir.filePath("run").toStdString());
      session.start();
      session.wait();
      QCOMPARE(session.state().status, core::RunStatus::Finished);
    }

    // The folder (given with a trailing slash) is run "run", one point per logged row.
    widgets::MetricSeriesModel model;
    QString error;
    QVERIFY2(widgets::openRunInModel(model, dir.filePath("run") + "/", {}, &error), qPrintable(error));
    QVERIFY(model.hasRun("run"));
    const widgets::MetricSeries* returns = model.series("run", "rollout/ep_return");
    QVERIFY(returns);
    QCOMPARE(static_cast<int>(returns->size()), lineCount(dir.filePath("run/metrics.csv")) - 1);
    QVERIFY(model.series("run", "reward/alive"));
    QVERIFY(model.series("run", "train/value_loss"));
    QCOMPARE(static_cast<int>(model.series("run", "eval/mean_return")->size()), 2);
  }

  void liveKeysAreTheKeysReadBack() {
    // Two behaviours (left_hand, right_hand): the plots of a live run and of its folder agree.
    QTemporaryDir dir;
    core::RunConfig config = app::presetConfig("bimanual_reach", "cacla");
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"trainer.steps", "600"}, {"trainer.eval_every", "300"}, {"trainer.eval_episodes", "1"}})
      core::applyOverride(config, {key, value});
    app::SessionBridge::Pending live;
    {
      core::Session session(app::appCatalog(), config, dir.filePath("run").toStdString());
      app::SessionBridge bridge(session.behaviours());
      session.addCallback(&bridge);
      session.start();
      session.wait();
      QCOMPARE(session.state().status, core::RunStatus::Finished);
      bridge.take(live);
    }
    QStringList liveKeys;
    for (const auto& [key, points] : live.points) liveKeys << key;
    widgets::MetricSeriesModel model;
    QString error;
    QVERIFY2(widgets::openRunInModel(model, dir.filePath("run"), {}, &error), qPrintable(error));
    QStringList fileKeys = model.keysOfRun("run");
    fileKeys.sort();
    liveKeys.sort();
    QCOMPARE(fileKeys, liveKeys);
    QVERIFY2(fileKeys.contains("rollout/ep_return/left_hand"), qPrintable(fileKeys.join(" | ")));
    QVERIFY(fileKeys.contains("eval/success_rate"));
    for (const auto& [key, points] : live.points)
      QCOMPARE(static_cast<int>(model.series("run", key)->size()), static_cast<int>(points.size()));
  }

  void aBehaviourNameWithACommaLoadsWhole() {
    QTemporaryDir dir;
    writeCommaRun(dir.filePath("comma"));

    // The plots: keys suffixed with the whole name, term columns only where the behaviour has them.
    widgets::MetricBatch batch;
    QString error;
    QVERIFY2(widgets::loadRunMetrics(dir.filePath("comma"), "comma", batch, &error), qPrintable(error));
    QStringList keys;
    for (const auto& series : batch.series) keys << series.key;
    const QString left = QString::fromStdString(kCommaName);
    QVERIFY2(keys.contains("rollout/ep_return/" + left), qPrintable(keys.join(" | ")));
    QVERIFY(keys.contains("rollout/ep_return/right"));
    QVERIFY(keys.contains("reward/steps_to_goal/" + left));
    QVERIFY(!keys.contains("reward/steps_to_goal/right"));
    QVERIFY(keys.contains("train/loss/" + left));
    widgets::MetricSeriesModel model;
    QVERIFY2(widgets::openRunInModel(model, dir.filePath("comma"), {}, &error), qPrintable(error));
    QCOMPARE(static_cast<int>(model.series("comma", "rollout/ep_return/" + left)->size()), 2);

    // The steps-to-goal figure reads the same rows: reaches at steps 20 and 40 (episodes 2, 4).
    app::GoalReachSeries reaches;
    QVERIFY2(app::readGoalReaches(dir.filePath("comma"), reaches, &error), qPrintable(error));
    QCOMPARE(reaches.steps, (std::vector<double>{20, 40}));
    QCOMPARE(reaches.stepsTaken, (std::vector<double>{10, 20}));
  }

  void aMalformedRowIsNamedWithFileAndLine() {
    QTemporaryDir dir;
    writeCommaRun(dir.filePath("bad"));
    QFile metrics(dir.filePath("bad/metrics.csv"));
    QVERIFY(metrics.open(QIODevice::Append));
    metrics.write("50,5,\"unclosed,0,1,10,0.000,1,\n60,6,right,0,1,10,0.000,1,\n70,7,ri");  // torn last line
    metrics.close();
    widgets::MetricBatch batch;
    QString error;
    QVERIFY(!widgets::loadRunMetrics(dir.filePath("bad"), "bad", batch, &error));
    QVERIFY2(error.contains("metrics.csv:6: a quoted field is not closed"), qPrintable(error));
  }
};

QTEST_MAIN(StudioRunLogsTest)
#include "studio_run_logs_test.moc"
