// Exports: PNG/PDF/SVG images of a plot, per-plot and long-format CSV, events CSV, exportAll.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <cmath>

#include "screenshot_checks.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_export.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"

using namespace dojo::widgets;

namespace {
// Two runs: "a" logs 50 returns and 20 losses, "b, tuned" logs 30 returns.
void fill(MetricSeriesModel& model) {
  model.addRun({QStringLiteral("a"), QStringLiteral("PPO"), QColor(31, 119, 180)});
  model.addRun({QStringLiteral("b"), QStringLiteral("PPO, tuned"), QColor(214, 39, 40)});
  std::vector<MetricPoint> points;
  for (int i = 0; i < 50; ++i) points.push_back({100.0 * i, double(i), 0.5 * i, std::sqrt(double(i))});
  model.appendBatch(QStringLiteral("a"), QStringLiteral("rollout/ep_return"), points);
  points.resize(30);
  model.appendBatch(QStringLiteral("b"), QStringLiteral("rollout/ep_return"), points);
  points.resize(20);
  for (auto& p : points) p.value = 1.0 / (1.0 + p.step);
  model.appendBatch(QStringLiteral("a"), QStringLiteral("train/policy_loss"), points);
  model.addEvent(QStringLiteral("a"), {1000.0, 5.0, QStringLiteral("lr"), QStringLiteral("learning_rate 3e-4 → 1e-3")});
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QList<QByteArray> lines(const QString& path) {
  QList<QByteArray> rows = readAll(path).split('\n');
  if (!rows.isEmpty() && rows.back().isEmpty()) rows.pop_back();
  return rows;
}

bool isPng(const QByteArray& bytes) { return bytes.startsWith(QByteArray("\x89PNG\r\n\x1a\n", 8)); }
}  // namespace

class PlotExportTest : public QObject {
  Q_OBJECT

 private slots:
  void imagesHaveTheirFormatSignatures() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, QStringLiteral("rollout/ep_return"));
    plot.resize(700, 450);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());

    const QString png = dir.filePath("plot.png"), pdf = dir.filePath("plot.pdf"), svg = dir.filePath("plot.svg");
    QString error;
    QVERIFY2(plot.saveImage(png, ImageFormat::Png, 900, 560, &error), qPrintable(error));
    QVERIFY2(plot.saveImage(pdf, ImageFormat::Pdf, 900, 560, &error), qPrintable(error));
    QVERIFY2(plot.saveImage(svg, ImageFormat::Svg, 900, 560, &error), qPrintable(error));

    // PNG: signature and the requested size.
    QVERIFY(isPng(readAll(png)));
    QImage image(png);
    QCOMPARE(image.size(), QSize(900, 560));
    // PDF: header and trailer.
    const QByteArray pdfBytes = readAll(pdf);
    QVERIFY(pdfBytes.startsWith("%PDF"));
    QVERIFY(pdfBytes.contains("%%EOF"));
    // SVG: an svg element with drawn paths and the plot's text.
    const QByteArray svgBytes = readAll(svg);
    QVERIFY(svgBytes.contains("<svg"));
    QVERIFY(svgBytes.contains("</svg>"));
    QVERIFY(svgBytes.contains("<path") || svgBytes.contains("<polyline"));
    QVERIFY(svgBytes.contains("rollout/ep_return"));
    // The SVG parses and renders; keep the rendering as an artifact to look at.
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QImage rendered(900, 560, QImage::Format_ARGB32);
    rendered.fill(Qt::white);
    QPainter painter(&rendered);
    renderer.render(&painter);
    painter.end();
    QVERIFY(QDir().mkpath(DOJO_ARTIFACT_DIR));
    QVERIFY(rendered.save(QStringLiteral(DOJO_ARTIFACT_DIR "/plot_export_svg_rendered.png")));
  }

  void unwritablePathReportsAnError() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, QStringLiteral("rollout/ep_return"));
    QString error;
    QVERIFY(!plot.saveImage("/nonexistent-dir/x.png", ImageFormat::Png, 300, 200, &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!plot.saveCsv("/nonexistent-dir/x.csv", &error));
    QVERIFY(error.contains("/nonexistent-dir/x.csv"));
  }

  void plotCsvHasOneRowPerPointOfEveryVisibleRun() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, QStringLiteral("rollout/ep_return"));
    plot.setSmoothing(0.5);
    QTemporaryDir dir;
    const QString path = dir.filePath("ep_return.csv");
    QVERIFY(plot.saveCsv(path));
    const QList<QByteArray> rows = lines(path);
    QCOMPARE(rows.front(), QByteArray("run,run_name,step,episode,wall_time,value,smoothed"));
    QCOMPARE(rows.size(), 1 + 50 + 30);
    // Exact numbers; the name with a comma is quoted; the smoothed column is the debiased EMA.
    QCOMPARE(rows[1], QByteArray("a,PPO,0,0,0,0,0"));
    // Row 5 is point 4 (value 2); its EMA with w = 0.5 weighs values 0, 1, √2, √3, 2 by 1/16 … 1.
    QVERIFY(rows[5].startsWith("a,PPO,400,4,2,2,"));
    const double expected = (0.125 * 1.0 + 0.25 * std::sqrt(2.0) + 0.5 * std::sqrt(3.0) + 2.0) / 1.9375;
    QVERIFY(std::abs(rows[5].split(',').last().toDouble() - expected) < 1e-12);
    QVERIFY(rows[51].startsWith("b,\"PPO, tuned\",0,"));

    // Hidden runs are left out.
    model.setRunVisible("b", false);
    QVERIFY(plot.saveCsv(path));
    QCOMPARE(lines(path).size(), 1 + 50);
  }

  void longCsvAndEventsCsv() {
    MetricSeriesModel model;
    fill(model);
    QTemporaryDir dir;
    const QString longPath = dir.filePath("long.csv"), eventsPath = dir.filePath("events.csv");
    QVERIFY(writeLongCsv(model, longPath));
    const QList<QByteArray> rows = lines(longPath);
    QCOMPARE(rows.front(), QByteArray("run,key,step,episode,wall_time,value"));
    QCOMPARE(rows.size(), 1 + 50 + 20 + 30);
    QVERIFY(rows.contains("a,train/policy_loss,100,1,0.5,0.009900990099009901"));
    QVERIFY(writeEventsCsv(model, eventsPath));
    const QList<QByteArray> events = lines(eventsPath);
    QCOMPARE(events.size(), 2);
    QCOMPARE(events[0], QByteArray("run,step,wall_time,label,tooltip"));
    QCOMPARE(QString::fromUtf8(events[1]), QStringLiteral("a,1000,5,lr,learning_rate 3e-4 → 1e-3"));
    QCOMPARE(csvField("say \"hi\", ok"), QStringLiteral("\"say \"\"hi\"\", ok\""));
  }

  void exportAllWritesEveryPlotInEveryFormat() {
    MetricSeriesModel model;
    fill(model);
    PlotPanel panel(&model);
    panel.resize(1000, 700);
    const QString folder = QStringLiteral(DOJO_ARTIFACT_DIR "/plot_export_all");
    QDir(folder).removeRecursively();
    const PlotExportReport report = panel.exportAll(folder, QSize(800, 500));
    QVERIFY2(report.ok, qPrintable(report.errors.join('\n')));
    // 2 plots × (png, pdf, svg, csv) + metrics_long.csv + events.csv.
    QCOMPARE(report.files.size(), 2 * 4 + 2);
    for (const QString& path : report.files) QVERIFY2(QFileInfo(path).size() > 0, qPrintable(path));
    QVERIFY(isPng(readAll(folder + "/rollout_ep_return.png")));
    // The exported picture shows both runs' curves, not just the axes.
    const QImage exported(folder + "/rollout_ep_return.png");
    QCOMPARE(exported.size(), QSize(800, 500));
    for (const QColor& colour : {QColor(31, 119, 180), QColor(214, 39, 40)}) {
      const QString drawn = dojo::widgets_test::checkCurveDrawn(exported, exported.rect(), colour);
      QVERIFY2(drawn.isEmpty(), qPrintable(drawn));
    }
    QVERIFY(readAll(folder + "/train_policy_loss.pdf").startsWith("%PDF"));
    QVERIFY(readAll(folder + "/train_policy_loss.svg").contains("<svg"));
    QCOMPARE(lines(folder + "/rollout_ep_return.csv").size(), 1 + 50 + 30);
    QCOMPARE(lines(folder + "/metrics_long.csv").size(), 1 + 100);

    // The current plot alone.
    QString error;
    QVERIFY(panel.exportCurrent(folder + "/current.svg", ImageFormat::Svg, QSize(600, 400), &error));
    QVERIFY(readAll(folder + "/current.svg").contains("<svg"));
  }
};

QTEST_MAIN(PlotExportTest)
#include "plot_export_test.moc"
