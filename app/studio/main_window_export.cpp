// MainWindow, part 2: the Export menu — plots, report folder, model JSON and checkpoint copies.
#include <filesystem>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QSaveFile>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "core/train/checkpoint.h"
#include "core/train/model_export.h"
#include "core/train/restored_run.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/runs/run_details_widget.h"
#include "widgets/runs/run_report_writer.h"

namespace dojo::app {

void MainWindow::buildExportMenu() {
  // Plots (current view or all at once), a report folder, and the model of the subject run.
  QMenu* menu = menuBar()->addMenu("E&xport");
  const std::pair<const char*, widgets::ImageFormat> images[] = {{"Plot as PNG…", widgets::ImageFormat::Png},
                                                                 {"Plot as PDF…", widgets::ImageFormat::Pdf},
                                                                 {"Plot as SVG…", widgets::ImageFormat::Svg}};
  for (const auto& [label, format] : images) {
    menu->addAction(QString::fromUtf8(label), this, [this, format = format] {
      const QString suffix = widgets::imageFormatSuffix(format);
      const QString path = QFileDialog::getSaveFileName(this, "Export plot", "plot." + suffix,
                                                        QString("%1 (*.%2)").arg(suffix.toUpper(), suffix));
      if (!path.isEmpty()) exportCurrentPlot(path, format);
    });
  }
  menu->addAction(QString::fromUtf8("Plot data as CSV…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export plot data", "plot.csv", "CSV (*.csv)");
    if (!path.isEmpty()) exportCurrentPlotCsv(path);
  });
  menu->addAction(QString::fromUtf8("All plots (PNG, PDF, SVG, CSV)…"), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, "Export all plots into");
    if (!folder.isEmpty()) exportAllPlots(folder);
  });
  menu->addAction(QString::fromUtf8("Report…"), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, "Write the report into");
    if (!folder.isEmpty()) exportReport(folder);
  });
  menu->addSeparator();
  menu->addAction(QString::fromUtf8("Model as JSON…"), this, [this] {
    const QString source = subjectRunDirectory();
    if (source.isEmpty()) return showMessage("Cannot export the model", "No run is selected and no run has started.");
    const QString path =
        QFileDialog::getSaveFileName(this, "Export model", QFileInfo(source).fileName() + ".json", "JSON (*.json)");
    if (!path.isEmpty()) exportModel(source, path);
  });
  menu->addAction(QString::fromUtf8("Checkpoint file…"), this, [this] {
    const QString source = subjectRunDirectory();
    if (source.isEmpty())
      return showMessage("Cannot export the checkpoint", "No run is selected and no run has started.");
    const QString path = QFileDialog::getSaveFileName(this, "Export checkpoint", QFileInfo(source).fileName() + ".ckpt",
                                                      "Checkpoints (*.ckpt)");
    if (!path.isEmpty()) exportCheckpoint(source, path);
  });
}

QString MainWindow::subjectRunDirectory() const {
  const QString current = m_runs->currentRunPath();
  return current.isEmpty() ? m_controller->runDirectory() : current;
}

bool MainWindow::exportCurrentPlot(const QString& path, widgets::ImageFormat format) {
  QString error;
  if (!m_plots->currentPlot())
    error = "There is no plot to export yet.";
  else if (m_plots->exportCurrent(path, format, QSize(900, 560), &error))
    return true;
  showMessage("Cannot export the plot", QString("%1\n\n%2").arg(path, error));
  return false;
}

bool MainWindow::exportCurrentPlotCsv(const QString& path) {
  QString error;
  widgets::PlotWidget* plot = m_plots->currentPlot();
  if (!plot)
    error = "There is no plot to export yet.";
  else if (plot->saveCsv(path, &error))
    return true;
  showMessage("Cannot export the plot data", QString("%1\n\n%2").arg(path, error));
  return false;
}

bool MainWindow::exportAllPlots(const QString& folder) {
  const widgets::PlotExportReport report = m_plots->exportAll(folder);
  if (report.ok) {
    appendLog(QString("Exported %1 files into %2").arg(report.files.size()).arg(folder), false);
    return true;
  }
  showMessage("Cannot export every plot", report.errors.join("\n"));
  return false;
}

bool MainWindow::exportReport(const QString& folder) {
  // The runs in the plots that have a folder in the workspace (the live one included).
  QStringList runDirs;
  for (const QString& id : m_model->runIds()) {
    const QString dir = QDir(runsFolder()).filePath(id);
    if (QFileInfo(dir).isDir()) runDirs << dir;
  }
  const widgets::RunReport report = widgets::writeRunReport(*m_plots, runDirs, folder);
  if (report.ok) {
    appendLog(QString("Report with %1 files written to %2").arg(report.files.size()).arg(folder), false);
    return true;
  }
  showMessage("Cannot write the report", report.errors.join("\n"));
  return false;
}

bool MainWindow::exportModel(const QString& source, const QString& path) {
  // The checkpoint chosen in the browser wins over the run folder's newest one.
  QString from = source;
  if (source == m_runs->currentRunPath() && !m_runs->details()->selectedCheckpoint().isEmpty())
    from = m_runs->details()->selectedCheckpoint();
  try {
    const core::RestoredRun run = core::restoreRun(appCatalog(), from.toStdString());
    const std::string json = core::exportModelJson(run);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(json.data(), static_cast<qint64>(json.size())) < 0 ||
        !file.commit())
      throw std::runtime_error(file.errorString().toStdString());
    appendLog(QString("Model of %1 (step %2) written to %3").arg(from).arg(run.checkpoint.steps).arg(path), false);
    return true;
  } catch (const std::exception& e) {
    showMessage("Cannot export the model", QString("%1\n\n%2").arg(from, QString::fromUtf8(e.what())));
    return false;
  }
}

bool MainWindow::exportCheckpoint(const QString& source, const QString& path) {
  try {
    // A run folder gives its newest checkpoint that reads back intact.
    std::filesystem::path checkpoint = source.toStdString();
    if (source == m_runs->currentRunPath() && !m_runs->details()->selectedCheckpoint().isEmpty())
      checkpoint = m_runs->details()->selectedCheckpoint().toStdString();
    if (std::filesystem::is_directory(checkpoint))
      checkpoint = core::readNewestValidCheckpoint(core::RunDirectory(checkpoint)).second;
    else
      core::readCheckpoint(checkpoint);
    QFile::remove(path);
    if (!QFile::copy(QString::fromStdString(checkpoint.string()), path))
      throw std::runtime_error("cannot write " + path.toStdString());
    appendLog(QString("Checkpoint %1 copied to %2").arg(QString::fromStdString(checkpoint.string()), path), false);
    return true;
  } catch (const std::exception& e) {
    showMessage("Cannot export the checkpoint", QString("%1\n\n%2").arg(source, QString::fromUtf8(e.what())));
    return false;
  }
}

}  // namespace dojo::app
