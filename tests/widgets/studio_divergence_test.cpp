// The studio's divergence banner (offscreen): SAC on the pendulum trains to a checkpoint, a live
// edit of the learning rate to 1 makes its losses NaN; the guard pauses the run, the banner shows
// the statistic and the last good checkpoint, and its fork button forks the run from that
// checkpoint with changed parameters through the fork dialog's hook, and the fork trains finitely.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTemporaryDir>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/training_controller.h"
#include "core/train/run_config.h"
#include "widgets/common/divergence_banner.h"

using dojo::app::MainWindow;

namespace {

constexpr int kWaitMs = 90000;

QString readText(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

}  // namespace

class StudioDivergenceTest : public QObject {
  Q_OBJECT

 private slots:
  void aDivergedRunShowsTheBannerAndForksFromTheLastGoodCheckpoint() {
    QTemporaryDir workspace;
    QVERIFY(workspace.isValid());
    MainWindow window(workspace.path());
    QStringList messages;
    window.setMessageHook([&](const QString& title, const QString& text) { messages << title + "\n" + text; });
    window.setCloseQuestionHook([] { return true; });
    window.setQuestionHook([](const QString&, const QString&) { return true; });
    window.resize(1280, 800);
    QVERIFY(window.divergenceBanner()->isHidden());

    // SAC on the pendulum, a checkpoint every 200 steps, no evaluation.
    dojo::core::RunConfig config = dojo::app::presetConfig("pendulum", "sac");
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"trainer.steps", "100000"}, {"trainer.checkpoint_every", "200"}, {"trainer.eval_every", "0"}})
      dojo::core::applyOverride(config, {key, value});
    window.setConfig(config);
    window.controller()->train();
    const QString run = window.controller()->runDirectory();
    QVERIFY(!run.isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(QDir(run).filePath("checkpoints/step_200.ckpt")), kWaitMs);

    // The live edit that blows SAC up; the guard pauses it and the banner says so.
    QVERIFY(window.controller()->editParam("algorithm", "learning_rate", dojo::core::ParamValue(1.0)));
    QTRY_VERIFY_WITH_TIMEOUT(!window.divergenceBanner()->isHidden(), kWaitMs);
    const QString message = window.divergenceBanner()->message();
    QVERIFY2(message.contains("train/") || message.contains("parameters/"), qPrintable(message));
    QVERIFY2(message.contains("the newest valid checkpoint is checkpoints/step_"), qPrintable(message));
    QVERIFY(window.divergenceBanner()->forkButton()->isEnabled());
    QVERIFY(window.logView()->toPlainText().contains("Training diverged"));
    QVERIFY(readText(QDir(run).filePath("events.jsonl")).contains("\"reason\":\"diverged\""));
    const QString checkpoint = message.section("checkpoints/", 1).section(".ckpt", 0, 0);
    const long long goodStep = checkpoint.section('_', 1).toLongLong();
    QVERIFY(goodStep >= 200);

    // Fork from it with the learning rate back at 1e-3 and a few hundred steps more.
    window.setForkEditHook([goodStep](const dojo::core::RunConfig& base, const QString&) {
      dojo::core::RunConfig edited = base;
      edited.algorithm.set("learning_rate", dojo::core::ParamValue(1.0e-3));
      edited.trainer.set("steps", dojo::core::ParamValue(goodStep + 300));
      return std::optional<dojo::core::RunConfig>(edited);
    });
    window.divergenceBanner()->forkButton()->click();
    QVERIFY2(messages.isEmpty(), qPrintable(messages.join("\n")));
    const QString fork = window.controller()->runDirectory();
    QCOMPARE(QFileInfo(fork).fileName(), QFileInfo(run).fileName() + "-fork");
    QVERIFY(window.divergenceBanner()->isHidden());
    QTRY_COMPARE_WITH_TIMEOUT(window.controller()->phase(), dojo::app::TrainingController::Phase::Ready, kWaitMs);
    QVERIFY(readText(QDir(fork).filePath("parent.json")).contains("checkpoints/step_" + QString::number(goodStep)));
    QVERIFY2(readText(QDir(fork).filePath("summary.json")).contains("\"status\":\"finished\""),
             qPrintable(readText(QDir(fork).filePath("summary.json"))));
    QVERIFY2(!readText(QDir(fork).filePath("summary.json")).contains("\"divergence\":{"),
             qPrintable(readText(QDir(fork).filePath("summary.json"))));
    // The diverged parent kept no checkpoint after the good one.
    for (const QString& name : QDir(QDir(run).filePath("checkpoints")).entryList({"step_*.ckpt"}))
      QVERIFY2(name.section('_', 1).section('.', 0, 0).toLongLong() <= goodStep, qPrintable(name));
  }
};

QTEST_MAIN(StudioDivergenceTest)
#include "studio_divergence_test.moc"
