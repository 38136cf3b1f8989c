// Export from the studio (offscreen): the current plot and all plots as PNG / PDF / SVG / CSV,
// a report folder, the model as JSON and the native checkpoint; every file is checked for its
// format. Bad files opened from the GUI raise a real error dialog naming the file, and the
// studio keeps running.

#include <QtTest>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QXmlStreamReader>

#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"

using dojo::app::MainWindow;
using dojo::widgets::ImageFormat;

namespace {

constexpr int kWaitMs = 60000;

QByteArray readBytes(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// True when the file is what its suffix says: PNG magic, PDF header, SVG XML root, CSV header.
bool validFile(const QString& path, QString* why) {
  const QByteArray bytes = readBytes(path);
  *why = path;
  if (bytes.isEmpty()) return *why += ": empty or missing", false;
  if (path.endsWith(".png")) return bytes.startsWith("\x89PNG\r\n\x1a\n") || (*why += ": no PNG magic", false);
  if (path.endsWith(".pdf")) return bytes.startsWith("%PDF-") || (*why += ": no PDF header", false);
  if (path.endsWith(".svg")) {
    QXmlStreamReader xml(bytes);
    while (!xml.atEnd() && !xml.isStartElement()) xml.readNext();
    return (xml.isStartElement() && xml.name() == QStringLiteral("svg")) || (*why += ": root is not <svg>", false);
  }
  if (path.endsWith(".csv")) {
    const QList<QByteArray> lines = bytes.split('\n');
    return (lines.size() >= 2 && lines[0].contains(",") && !lines[1].isEmpty()) ||
           (*why += ": no header and row", false);
  }
  return true;
}

}  // namespace

class StudioExportTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_workspace;
  QTemporaryDir m_out;
  std::unique_ptr<MainWindow> m_window;
  QString m_runDir;

 private slots:
  void initTestCase() {
    QVERIFY(m_workspace.isValid() && m_out.isValid());
    m_window = std::make_unique<MainWindow>(m_workspace.path());
    m_window->setCloseQuestionHook([] { return true; });
    // A short cartpole run with an evaluation and two checkpoints.
    dojo::core::RunConfig config = dojo::app::presetConfig("cartpole", "ppo");
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"trainer.steps", "2048"},
                                                          {"trainer.checkpoint_every", "1024"},
                                                          {"trainer.eval_every", "1024"},
                                                          {"trainer.eval_episodes", "2"},
                                                          {"algorithm.n_epochs", "2"}})
      dojo::core::applyOverride(config, {key, value});
    m_window->setConfig(config);
    m_window->trainAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(m_window->controller()->phase(), dojo::app::TrainingController::Phase::Ready, kWaitMs);
    m_runDir = m_window->controller()->runDirectory();
    QVERIFY(!m_window->plotPanel()->shownKeys().isEmpty());
  }

  void cleanupTestCase() { m_window.reset(); }

  void currentPlotInEveryFormat() {
    const QDir out(m_out.filePath("current"));
    QVERIFY(QDir().mkpath(out.path()));
    for (const auto& [name, format] : {std::pair{"plot.png", ImageFormat::Png}, std::pair{"plot.pdf", ImageFormat::Pdf},
                                       std::pair{"plot.svg", ImageFormat::Svg}})
      QVERIFY(m_window->exportCurrentPlot(out.filePath(name), format));
    QVERIFY(m_window->exportCurrentPlotCsv(out.filePath("plot.csv")));
    QString why;
    for (const char* name : {"plot.png", "plot.pdf", "plot.svg", "plot.csv"})
      QVERIFY2(validFile(out.filePath(name), &why), qPrintable(why));
    QVERIFY(readBytes(out.filePath("plot.csv")).startsWith("run,run_name,step,episode,wall_time,value,smoothed\n"));
  }

  void allPanelsAtOnce() {
    const QDir out(m_out.filePath("all"));
    QVERIFY(m_window->exportAllPlots(out.path()));
    const QStringList keys = m_window->plotPanel()->shownKeys();
    QVERIFY(keys.contains("rollout/ep_return") && keys.contains("eval/mean_return"));
    QString why;
    for (const QString& key : keys) {
      QString stem = key;
      stem.replace('/', '_');
      for (const char* suffix : {".png", ".pdf", ".svg", ".csv"})
        QVERIFY2(validFile(out.filePath(stem + suffix), &why), qPrintable(why));
    }
    QVERIFY(readBytes(out.filePath("metrics_long.csv")).startsWith("run,key,step,episode,wall_time,value\n"));
    QVERIFY(readBytes(out.filePath("events.csv")).startsWith("run,step,wall_time,label,tooltip\n"));
  }

  void reportFolder() {
    const QDir out(m_out.filePath("report"));
    QVERIFY(m_window->exportReport(out.path()));
    QString why;
    for (const QString& key : m_window->plotPanel()->shownKeys()) {
      QString stem = key;
      stem.replace('/', '_');
      QVERIFY2(validFile(out.filePath("plots/" + stem + ".png"), &why), qPrintable(why));
      QVERIFY2(validFile(out.filePath("plots/" + stem + ".svg"), &why), qPrintable(why));
      QVERIFY2(validFile(out.filePath("data/" + stem + ".csv"), &why), qPrintable(why));
    }
    QVERIFY2(validFile(out.filePath("data/metrics_long.csv"), &why), qPrintable(why));
    const QDir run(out.filePath("runs/" + QFileInfo(m_runDir).fileName()));
    for (const char* name : {"config.yaml", "summary.json", "events.jsonl", "metrics.csv", "train.csv", "eval.csv"})
      QCOMPARE(readBytes(run.filePath(name)), readBytes(QDir(m_runDir).filePath(name)));
    QVERIFY(readBytes(run.filePath("metrics.csv")).startsWith("step,episode,behaviour,agent,return,length"));
    QVERIFY(QJsonDocument::fromJson(readBytes(run.filePath("summary.json"))).object().value("status") == "finished");
    QVERIFY(readBytes(out.filePath("index.md")).contains("plots/rollout_ep_return.png"));
  }

  void modelAndCheckpoint() {
    QVERIFY(m_window->exportModel(m_runDir, m_out.filePath("model.json")));
    const QJsonObject model = QJsonDocument::fromJson(readBytes(m_out.filePath("model.json"))).object();
    QCOMPARE(model.value("format").toString(), QString("robodojo-model"));
    QCOMPARE(model.value("scene").toString(), QString("cartpole"));
    QVERIFY(m_window->exportCheckpoint(m_runDir, m_out.filePath("model.ckpt")));
    QVERIFY(readBytes(m_out.filePath("model.ckpt")).startsWith("DOJOCKPT"));
    QCOMPARE(readBytes(m_out.filePath("model.ckpt")), readBytes(QDir(m_runDir).filePath("checkpoints/step_2048.ckpt")));
  }

  void corruptFilesShowAnErrorDialog() {
    // A watcher closes each modal box and keeps its text (the default hook is a real QMessageBox).
    QStringList seen;
    QTimer watcher;
    watcher.setInterval(20);
    connect(&watcher, &QTimer::timeout, this, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        seen << box->text();
        box->close();
      }
    });
    watcher.start();

    // A config that is not YAML, a checkpoint that is not one, a run whose log is torn apart.
    const QString config = m_out.filePath("broken.yaml");
    {
      QFile f(config);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("scene: [unclosed\n  id: : :\n");
    }
    QVERIFY(!m_window->openConfig(config));
    QCOMPARE(seen.size(), 1);
    QVERIFY2(seen.last().contains("broken.yaml"), qPrintable(seen.last()));

    const QString checkpoint = m_out.filePath("garbage.ckpt");
    {
      QFile f(checkpoint);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("DOJOCKPT but not really");
    }
    QVERIFY(!m_window->exportModel(checkpoint, m_out.filePath("never.json")));
    QCOMPARE(seen.size(), 2);
    QVERIFY2(seen.last().contains("garbage.ckpt"), qPrintable(seen.last()));
    QVERIFY(!QFileInfo::exists(m_out.filePath("never.json")));

    const QString run = QDir(m_workspace.filePath("runs")).filePath("torn");
    QVERIFY(QDir().mkpath(run));
    {
      QFile f(QDir(run).filePath("metrics.csv"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("step,episode\n1,2,3\n");
    }
    QVERIFY(!m_window->openRunPlots({run}));
    QCOMPARE(seen.size(), 3);
    QVERIFY2(seen.last().contains("metrics.csv:2"), qPrintable(seen.last()));

    // The studio still works: the current session's config is intact and another export succeeds.
    QCOMPARE(QString::fromStdString(m_window->controller()->config().sceneId), QString("cartpole"));
    QVERIFY(m_window->exportCurrentPlot(m_out.filePath("after.png"), ImageFormat::Png));
  }
};

QTEST_MAIN(StudioExportTest)
#include "studio_export_test.moc"
