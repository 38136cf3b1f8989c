// The run browser inside the studio (offscreen): a workspace with a finished run (with a live
// edit), a crashed run and a corrupt folder is listed with the right statuses; selecting shows
// the edit timeline; a fork records its parent and applies its edits; continue resumes the
// crashed run; two runs overlay in the plots; acting on the corrupt run reports it.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "core/train/session.h"
#include "test_files.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/runs/run_details_widget.h"
#include "widgets/runs/run_record.h"

using dojo::app::MainWindow;
using dojo::widgets::RunStatus;

namespace {

constexpr int kWaitMs = 60000;

// The cartpole + PPO preset shortened to `steps`, checkpointing and evaluating every 1024 steps.
dojo::core::RunConfig shortConfig(long long steps) {
  dojo::core::RunConfig config = dojo::app::presetConfig("cartpole", "ppo");
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"trainer.steps", std::to_string(steps)},
                                                        {"trainer.checkpoint_every", "1024"},
                                                        {"trainer.eval_every", "1024"},
                                                        {"trainer.eval_episodes", "2"},
                                                        {"algorithm.n_epochs", "2"}})
    dojo::core::applyOverride(config, {key, value});
  return config;
}

QString readText(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

// The rows of a CSV log as header → value maps.
std::vector<std::map<QString, QString>> csvRows(const QString& path) {
  std::vector<std::map<QString, QString>> rows;
  QStringList lines = readText(path).split('\n', Qt::SkipEmptyParts);
  if (lines.isEmpty()) return rows;
  const QStringList header = lines.takeFirst().split(',');
  for (const QString& line : lines) {
    const QStringList fields = line.split(',');
    std::map<QString, QString> row;
    for (int i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

class RunBrowserTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_workspace;
  QString m_finished, m_crashed, m_corrupt;
  std::unique_ptr<MainWindow> m_window;
  QStringList m_messages;

  dojo::widgets::RunBrowserWidget* browser() const { return m_window->runBrowser(); }
  const dojo::widgets::RunRecord* record(const QString& path) const { return browser()->record(path); }

 private slots:
  void initTestCase() {
    QVERIFY(m_workspace.isValid());
    const QDir runs(QDir(m_workspace.path()).filePath("runs"));
    QVERIFY(QDir().mkpath(runs.path()));
    m_finished = runs.filePath("a-finished");
    m_crashed = runs.filePath("b-crashed");
    m_corrupt = runs.filePath("c-corrupt");

    // A finished run with a live learning-rate edit.
    {
      dojo::core::Session session(dojo::app::appCatalog(), shortConfig(2048), m_finished.toStdString());
      session.submit("algorithm", "learning_rate", "5.0e-4");
      session.start();
      session.wait();
    }
    // A run stopped after its first checkpoint, then made to look like its process died.
    {
      dojo::core::Session session(dojo::app::appCatalog(), shortConfig(3072), m_crashed.toStdString());
      session.start(true);
      session.step(128);
      QTRY_VERIFY_WITH_TIMEOUT(
          session.state().steps == 1024 && session.state().phase == dojo::core::SessionState::Phase::Paused, kWaitMs);
    }
    QString summary = readText(QDir(m_crashed).filePath("summary.json"));
    summary.replace("\"status\":\"interrupted\"", "\"status\":\"running\"");
    writeText(QDir(m_crashed).filePath("summary.json"), summary.toUtf8());
    writeText(QDir(m_crashed).filePath("run.lock"), "999999999\n" + QSysInfo::machineHostName().toUtf8() + "\n");
    // A folder whose summary is garbage.
    QVERIFY(QDir().mkpath(m_corrupt));
    writeText(QDir(m_corrupt).filePath("summary.json"), "{\"status\": \"fini");

    m_window = std::make_unique<MainWindow>(m_workspace.path());
    m_window->setMessageHook([this](const QString& title, const QString& text) { m_messages << title + "\n" + text; });
    m_window->setCloseQuestionHook([] { return true; });
    m_window->setQuestionHook([](const QString&, const QString&) { return true; });
    m_window->resize(1280, 800);
  }

  void cleanupTestCase() {
    m_window->controller()->stopAndWait();
    m_window.reset();
  }

  void findsTheRunsOfAStudyByCellAndSeed() {
    // A study's layout: runs/<cell>/seed<k>; an empty folder is still listed (as unreadable).
    QTemporaryDir root;
    const QDir runs(root.path());
    for (const char* seedDir : {"ppo/seed1", "ppo/seed2", "dqn/seed1"}) {
      QVERIFY(runs.mkpath(seedDir));
      writeText(runs.filePath(QString(seedDir) + "/summary.json"), "{}");
    }
    QVERIFY(runs.mkpath("empty"));
    const QStringList found = dojo::widgets::findRunFolders(root.path());
    QCOMPARE(found.size(), 4);
    QStringList names;
    for (const QString& path : found) names << dojo::widgets::runDisplayName(path);
    QCOMPARE(names, (QStringList{"dqn/seed1", "empty", "ppo/seed1", "ppo/seed2"}));
  }

  void listsEveryRunWithItsStatus() {
    QCOMPARE(static_cast<int>(browser()->records().size()), 3);
    QVERIFY(record(m_finished) && record(m_crashed) && record(m_corrupt));
    QCOMPARE(record(m_finished)->status, RunStatus::Finished);
    QCOMPARE(record(m_finished)->steps, 2048LL);
    QVERIFY(record(m_finished)->bestEval.has_value());
    QCOMPARE(record(m_finished)->scene, QString("cartpole"));
    QCOMPARE(record(m_finished)->algorithm, QString("ppo"));
    QCOMPARE(record(m_crashed)->status, RunStatus::Interrupted);
    QVERIFY(record(m_crashed)->resumable());
    QCOMPARE(record(m_crashed)->statusText(), QString("interrupted, resumable"));
    QCOMPARE(record(m_corrupt)->status, RunStatus::Unreadable);
    QVERIFY2(record(m_corrupt)->statusText().startsWith("unreadable: summary.json"),
             qPrintable(record(m_corrupt)->statusText()));
    // Crash recovery: the interrupted run is named in the log and selected for resuming.
    QVERIFY(m_window->logView()->toPlainText().contains("b-crashed was interrupted"));
    QCOMPARE(browser()->currentRunPath(), QFileInfo(m_crashed).absoluteFilePath());
    QCOMPARE(browser()->details()->continueButton()->text(), QString("Resume"));
  }

  void selectingShowsTheEditTimeline() {
    browser()->selectRuns({QFileInfo(m_finished).absoluteFilePath()});
    const QTableWidget* timeline = browser()->details()->timelineTable();
    int edits = 0;
    for (int row = 0; row < timeline->rowCount(); ++row) {
      if (timeline->item(row, 1)->text() != "param") continue;
      ++edits;
      QCOMPARE(timeline->item(row, 2)->text(), QString("algorithm.learning_rate"));
      QCOMPARE(timeline->item(row, 3)->text(), QString::fromUtf8("0.001 → 0.0005"));
    }
    QCOMPARE(edits, 1);
    QVERIFY(browser()->details()->configView()->toPlainText().contains("learning_rate"));
    QVERIFY(browser()->details()->checkpointList()->count() >= 2);
  }

  void forkRecordsItsParentAndAppliesTheEdit() {
    // The hook plays the dialog: a new constant learning rate and more steps.
    m_window->setForkEditHook([](const dojo::core::RunConfig& base, const QString&) {
      dojo::core::RunConfig config = base;
      config.algorithm.set("learning_rate", dojo::core::ParamValue(1.25e-4));
      config.algorithm.set("lr_schedule", dojo::core::ParamValue(std::string("constant")));
      config.trainer.set("steps", dojo::core::ParamValue(4096LL));
      return std::optional<dojo::core::RunConfig>(config);
    });
    browser()->selectRuns({QFileInfo(m_finished).absoluteFilePath()});
    browser()->forkCurrent();
    QVERIFY2(m_messages.isEmpty(), qPrintable(m_messages.join("\n")));
    const QString fork = QDir(QDir(m_workspace.path()).filePath("runs")).filePath("a-finished-fork");
    QCOMPARE(QFileInfo(m_window->controller()->runDirectory()).absoluteFilePath(), QFileInfo(fork).absoluteFilePath());
    QTRY_COMPARE_WITH_TIMEOUT(m_window->controller()->phase(), dojo::app::TrainingController::Phase::Ready, kWaitMs);

    // The parent is recorded; the edits are in the config, the timeline and the training rows.
    const QJsonObject parent = QJsonDocument::fromJson(readText(QDir(fork).filePath("parent.json")).toUtf8()).object();
    QCOMPARE(parent.value("run").toString(), QString("a-finished"));
    QCOMPARE(parent.value("checkpoint").toString(), QString("checkpoints/step_2048.ckpt"));
    QCOMPARE(parent.value("step").toInt(), 2048);
    QVERIFY(readText(QDir(fork).filePath("config.yaml")).contains("learning_rate: 0.000125"));
    const QString events = readText(QDir(fork).filePath("events.jsonl"));
    QVERIFY(events.contains("\"type\":\"fork\""));
    QVERIFY(events.contains("\"key\":\"learning_rate\",\"old\":0.0005,\"new\":0.000125"));
    int after = 0;
    for (const auto& row : csvRows(QDir(fork).filePath("train.csv"))) {
      if (row.at("step").toLongLong() <= 2048) continue;
      ++after;
      QCOMPARE(row.at("train/learning_rate").toDouble(), 1.25e-4);
    }
    QVERIFY(after >= 1);
    const QString summary = readText(QDir(fork).filePath("summary.json"));
    QVERIFY(summary.contains("\"status\":\"finished\"") && summary.contains("\"steps\":4096"));
    // The parent is untouched and the browser shows the fork with its parent.
    QVERIFY(readText(QDir(m_finished).filePath("summary.json")).contains("\"steps\":2048"));
    browser()->refresh();
    QVERIFY(record(QFileInfo(fork).absoluteFilePath()));
    QCOMPARE(record(QFileInfo(fork).absoluteFilePath())->parentRun, QString("a-finished"));
    QCOMPARE(record(QFileInfo(fork).absoluteFilePath())->status, RunStatus::Finished);
  }

  void continueResumesTheInterruptedRun() {
    browser()->selectRuns({QFileInfo(m_crashed).absoluteFilePath()});
    browser()->continueCurrent();
    QVERIFY2(m_messages.isEmpty(), qPrintable(m_messages.join("\n")));
    QCOMPARE(QFileInfo(m_window->controller()->runDirectory()).absoluteFilePath(),
             QFileInfo(m_crashed).absoluteFilePath());
    // While it runs the browser sees this studio's lock.
    browser()->refresh();
    QVERIFY(record(QFileInfo(m_crashed).absoluteFilePath())->status == RunStatus::Running ||
            m_window->controller()->phase() == dojo::app::TrainingController::Phase::Ready);
    QTRY_COMPARE_WITH_TIMEOUT(m_window->controller()->phase(), dojo::app::TrainingController::Phase::Ready, kWaitMs);
    const QString summary = readText(QDir(m_crashed).filePath("summary.json"));
    QVERIFY2(summary.contains("\"status\":\"finished\"") && summary.contains("\"steps\":3072"), qPrintable(summary));
    QVERIFY(readText(QDir(m_crashed).filePath("events.jsonl")).contains("resume_from_checkpoint"));
    QVERIFY(!QFileInfo::exists(QDir(m_crashed).filePath("run.lock")));
    browser()->refresh();
    QCOMPARE(record(QFileInfo(m_crashed).absoluteFilePath())->status, RunStatus::Finished);
    // The plots hold the whole run: the episodes before the crash and after the resume.
    const auto* returns = m_window->plotModel()->series("b-crashed", "rollout/ep_return");
    QVERIFY(returns && returns->size() > 0);
    QVERIFY(returns->point(0).step <= 1024.0 && returns->point(returns->size() - 1).step > 1024.0);
  }

  void multiSelectOverlaysTwoRuns() {
    browser()->selectRuns({QFileInfo(m_finished).absoluteFilePath(), QFileInfo(m_crashed).absoluteFilePath()});
    QCOMPARE(browser()->selectedRunPaths().size(), 2);
    browser()->openPlotsOfSelection();
    QVERIFY2(m_messages.isEmpty(), qPrintable(m_messages.join("\n")));
    const QStringList ids = m_window->plotModel()->runIds();
    QVERIFY(ids.contains("a-finished") && ids.contains("b-crashed"));
    QVERIFY(!ids.contains("a-finished-fork"));
    for (const char* id : {"a-finished", "b-crashed"}) {
      QVERIFY(m_window->plotModel()->series(id, "rollout/ep_return"));
      QVERIFY(m_window->plotModel()->series(id, "train/value_loss"));
      QVERIFY(m_window->plotModel()->series(id, "eval/mean_return"));
    }
    QCOMPARE(m_window->plotModel()->events("a-finished").size(), std::size_t{1});
    // One plot draws both runs, each named in its legend.
    dojo::widgets::PlotWidget* plot = m_window->plotPanel()->plotForKey("rollout/ep_return");
    QVERIFY(plot);
    plot->replotNow();
    const QStringList names = plot->legendNames();
    QVERIFY(plot->isLegendShown());
    QVERIFY2(names.join(' ').contains("a-finished") && names.join(' ').contains("b-crashed"),
             qPrintable(names.join(", ")));
  }

  void actingOnTheCorruptRunReportsIt() {
    m_messages.clear();
    browser()->selectRuns({QFileInfo(m_corrupt).absoluteFilePath()});
    browser()->openPlotsOfSelection();
    QCOMPARE(m_messages.size(), 1);
    QVERIFY(m_messages.front().contains("c-corrupt") && m_messages.front().contains("summary.json"));
    browser()->forkCurrent();
    QCOMPARE(m_messages.size(), 2);
    // A malformed log of a readable run is named with its line.
    m_messages.clear();
    QFile metrics(QDir(m_finished).filePath("metrics.csv"));
    QVERIFY(metrics.open(QIODevice::Append));
    metrics.write("4096,999,agent,0,abc,10,1.0,1\n");
    metrics.close();
    QVERIFY(!m_window->openRunPlots({m_finished}));
    QCOMPARE(m_messages.size(), 1);
    QVERIFY2(m_messages.front().contains("metrics.csv:"), qPrintable(m_messages.front()));
  }
};

QTEST_MAIN(RunBrowserTest)
#include "run_browser_test.moc"
