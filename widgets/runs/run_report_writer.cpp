#include "widgets/runs/run_report_writer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "widgets/plots/metric_key.h"
#include "widgets/plots/plot_export.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/runs/run_record.h"

namespace dojo::widgets {
namespace {

// The run files a report copies, in index order.
const QStringList kRunFiles = {"config.yaml", "summary.json", "events.jsonl", "metrics.csv",
                               "train.csv",   "eval.csv",     "parent.json"};

// Notes a written file or an error.
void note(RunReport& report, bool ok, const QString& path, const QString& error) {
  if (ok) {
    report.files << QFileInfo(path).absoluteFilePath();
  } else {
    report.ok = false;
    report.errors << (error.isEmpty() ? "cannot write " + path : error);
  }
}

// Copies a file over any older copy.
bool copyFile(const QString& from, const QString& to, QString* error) {
  QFile::remove(to);
  QFile source(from);
  if (source.copy(to)) return true;
  if (error) *error = QString("cannot copy %1 to %2: %3").arg(from, to, source.errorString());
  return false;
}

}  // namespace

RunReport writeRunReport(PlotPanel& plots, const QStringList& runDirs, const QString& folder, QSize size) {
  RunReport report;
  const QDir root(folder);
  for (const char* sub : {"plots", "data", "runs"})
    if (!QDir().mkpath(root.filePath(QString::fromLatin1(sub)))) {
      report.ok = false;
      report.errors << "cannot create " + root.filePath(QString::fromLatin1(sub));
      return report;
    }

  // Every shown plot as PNG and SVG, and its data as CSV.
  QStringList stems;
  for (PlotWidget* plot : plots.shownPlots()) {
    const QString stem = metricFileStem(plot->metricKey());
    stems << stem;
    for (ImageFormat format : {ImageFormat::Png, ImageFormat::Svg}) {
      const QString path = root.filePath("plots/" + stem + "." + imageFormatSuffix(format));
      QString error;
      note(report, plot->saveImage(path, format, size.width(), size.height(), &error), path, error);
    }
    const QString csv = root.filePath("data/" + stem + ".csv");
    QString error;
    note(report, plot->saveCsv(csv, &error), csv, error);
  }

  // The whole plot model in long form, and its markers.
  QString error;
  const QString longCsv = root.filePath("data/metrics_long.csv");
  const QString eventsCsv = root.filePath("data/events.csv");
  if (const MetricSeriesModel* model = plots.model()) {
    note(report, writeLongCsv(*model, longCsv, &error), longCsv, error);
    note(report, writeEventsCsv(*model, eventsCsv, &error), eventsCsv, error);
  }

  // The run files behind the plots.
  QStringList runLines;
  for (const QString& runDir : runDirs) {
    const RunRecord record = readRunRecord(runDir);
    const QString target = root.filePath("runs/" + record.id);
    QDir().mkpath(target);
    for (const QString& name : kRunFiles) {
      const QString from = QDir(runDir).filePath(name);
      if (!QFileInfo::exists(from)) continue;
      const QString to = QDir(target).filePath(name);
      QString copyError;
      note(report, copyFile(from, to, &copyError), to, copyError);
    }
    runLines << QString("- **%1** — %2 / %3, %4, step %5%6")
                    .arg(record.id, record.scene, record.algorithm, record.statusText())
                    .arg(record.steps)
                    .arg(record.bestEval ? QString(", best eval %1").arg(*record.bestEval, 0, 'f', 1) : QString());
  }

  // index.md: what is where.
  QString index =
      "# RoboDojo report\n\nWritten " + QDateTime::currentDateTime().toString(Qt::ISODate) + "\n\n## Runs\n\n";
  index += runLines.isEmpty() ? QString("(none)\n") : runLines.join('\n') + "\n";
  index +=
      "\nEach run's files are in `runs/<run>/` (config.yaml, summary.json, events.jsonl, metrics.csv, "
      "train.csv, eval.csv).\nPlot data: `data/<plot>.csv`, all points `data/metrics_long.csv`, markers "
      "`data/events.csv`.\n\n## Plots\n\n";
  for (const QString& stem : stems) index += QString("![%1](plots/%1.png)\n\n").arg(stem);
  QSaveFile file(root.filePath("index.md"));
  const bool written = file.open(QIODevice::WriteOnly) && file.write(index.toUtf8()) >= 0 && file.commit();
  note(report, written, root.filePath("index.md"), written ? QString() : file.errorString());
  return report;
}

}  // namespace dojo::widgets
