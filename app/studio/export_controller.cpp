#include "app/studio/export_controller.h"
#include "app/app_catalog.h"

#include <filesystem>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QSaveFile>

#include "app/studio/studio_workspace.h"
#include "app/studio/training_controller.h"
#include "core/train/checkpoint.h"
#include "core/train/model_export.h"
#include "core/train/onnx_model_writer.h"
#include "core/train/restored_run.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/runs/run_browser_widget.h"
#include "widgets/runs/run_details_widget.h"
#include "widgets/runs/run_report_writer.h"

namespace dojo::app {

namespace {

// The size of exported plot images, pixels.
const QSize kExportSize(900, 560);

}  // namespace

ExportController::ExportController(TrainingController* controller, widgets::MetricSeriesModel* model,
                                   widgets::PlotPanel* plots, widgets::RunBrowserWidget* browser, QWidget* dialogParent)
    : QObject(dialogParent),
      m_controller(controller),
      m_model(model),
      m_plots(plots),
      m_browser(browser),
      m_dialogParent(dialogParent) {}

void ExportController::populateMenu(QMenu* menu) {
  // Plots (current view or all at once), a report folder, and the model of the subject run.
  const std::pair<QString, widgets::ImageFormat> images[] = {{tr("Plot as PNG…"), widgets::ImageFormat::Png},
                                                             {tr("Plot as PDF…"), widgets::ImageFormat::Pdf},
                                                             {tr("Plot as SVG…"), widgets::ImageFormat::Svg}};
  for (const auto& [label, format] : images) {
    menu->addAction(label, this, [this, format = format] {
      const QString suffix = widgets::imageFormatSuffix(format);
      const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export plot"), "plot." + suffix,
                                                        tr("%1 (*.%2)").arg(suffix.toUpper(), suffix));
      if (!path.isEmpty()) exportCurrentPlot(path, format);
    });
  }
  menu->addAction(tr("Plot data as CSV…"), this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(m_dialogParent, tr("Export plot data"), "plot.csv", tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCurrentPlotCsv(path);
  });
  menu->addAction(tr("All plots (PNG, PDF, SVG, CSV)…"), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(m_dialogParent, tr("Export all plots into"));
    if (!folder.isEmpty()) exportAllPlots(folder);
  });
  menu->addAction(tr("Report…"), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(m_dialogParent, tr("Write the report into"));
    if (!folder.isEmpty()) exportReport(folder);
  });
  menu->addSeparator();
  menu->addAction(tr("Model as JSON…"), this, [this] {
    const QString source = subjectRunDirectory();
    if (source.isEmpty())
      return emit problem(tr("Cannot export the model"), tr("No run is selected and no run has started."));
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export model"),
                                                      QFileInfo(source).fileName() + ".json", tr("JSON (*.json)"));
    if (!path.isEmpty()) exportModel(source, path);
  });
  menu->addAction(tr("Model as ONNX…"), this, [this] {
    const QString source = subjectRunDirectory();
    if (source.isEmpty())
      return emit problem(tr("Cannot export the model"), tr("No run is selected and no run has started."));
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export model"),
                                                      QFileInfo(source).fileName() + ".onnx", tr("ONNX (*.onnx)"));
    if (!path.isEmpty()) exportModel(source, path);
  });
  menu->addAction(tr("Checkpoint file…"), this, [this] {
    const QString source = subjectRunDirectory();
    if (source.isEmpty())
      return emit problem(tr("Cannot export the checkpoint"), tr("No run is selected and no run has started."));
    const QString path = QFileDialog::getSaveFileName(
        m_dialogParent, tr("Export checkpoint"), QFileInfo(source).fileName() + ".ckpt", tr("Checkpoints (*.ckpt)"));
    if (!path.isEmpty()) exportCheckpoint(source, path);
  });
}

QString ExportController::subjectRunDirectory() const {
  const QString current = m_browser->currentRunPath();
  return current.isEmpty() ? m_controller->runDirectory() : current;
}

QString ExportController::selectedCheckpointOr(const QString& source) const {
  // The checkpoint chosen in the browser wins over the run folder's newest one.
  const QString selected = m_browser->details()->selectedCheckpoint();
  return source == m_browser->currentRunPath() && !selected.isEmpty() ? selected : source;
}

bool ExportController::exportCurrentPlot(const QString& path, widgets::ImageFormat format) {
  QString error;
  if (!m_plots->currentPlot())
    error = tr("There is no plot to export yet.");
  else if (m_plots->exportCurrent(path, format, kExportSize, &error))
    return true;
  emit problem(tr("Cannot export the plot"), QString("%1\n\n%2").arg(path, error));
  return false;
}

bool ExportController::exportCurrentPlotCsv(const QString& path) {
  QString error;
  if (!m_plots->currentPlot())
    error = tr("There is no plot to export yet.");
  else if (m_plots->exportCurrentCsv(path, &error))
    return true;
  emit problem(tr("Cannot export the plot data"), QString("%1\n\n%2").arg(path, error));
  return false;
}

bool ExportController::exportAllPlots(const QString& folder) {
  const widgets::PlotExportReport report = m_plots->exportAll(folder);
  if (report.ok) {
    emit logMessage(tr("Exported %1 files into %2").arg(report.files.size()).arg(folder), false);
    return true;
  }
  emit problem(tr("Cannot export every plot"), report.errors.join("\n"));
  return false;
}

bool ExportController::exportReport(const QString& folder) {
  // The runs in the plots that have a folder in the workspace (the live one included).
  QStringList runDirs;
  for (const QString& id : m_model->runIds()) {
    const QString dir = QDir(workspaceRunsFolder(m_controller->workspace())).filePath(id);
    if (QFileInfo(dir).isDir()) runDirs << dir;
  }
  const widgets::RunReport report = widgets::writeRunReport(*m_plots, runDirs, folder);
  if (report.ok) {
    emit logMessage(tr("Report with %1 files written to %2").arg(report.files.size()).arg(folder), false);
    return true;
  }
  emit problem(tr("Cannot write the report"), report.errors.join("\n"));
  return false;
}

bool ExportController::exportModel(const QString& source, const QString& path) {
  const QString from = selectedCheckpointOr(source);
  try {
    const core::RestoredRun run = core::restoreRun(appCatalog(), from.toStdString());
    // ONNX by the file's suffix, else the JSON model.
    const core::PolicyModel model = core::policyModelOf(run);
    const std::string json = path.endsWith(".onnx", Qt::CaseInsensitive)
                                 ? core::writeOnnxModel(model, run.checkpointPath.string())
                                 : core::modelJson(model, run.checkpointPath.string());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(json.data(), static_cast<qint64>(json.size())) < 0 ||
        !file.commit())
      throw std::runtime_error(file.errorString().toStdString());
    emit logMessage(tr("Model of %1 (step %2) written to %3").arg(from).arg(run.checkpoint.steps).arg(path), false);
    return true;
  } catch (const std::exception& e) {
    emit problem(tr("Cannot export the model"), QString("%1\n\n%2").arg(from, QString::fromUtf8(e.what())));
    return false;
  }
}

bool ExportController::exportCheckpoint(const QString& source, const QString& path) {
  try {
    // A run folder gives its newest checkpoint that reads back intact.
    std::filesystem::path checkpoint = selectedCheckpointOr(source).toStdString();
    if (std::filesystem::is_directory(checkpoint))
      checkpoint = core::readNewestValidCheckpoint(core::RunDirectory(checkpoint)).second;
    else
      core::readCheckpoint(checkpoint);
    QFile::remove(path);
    if (!QFile::copy(QString::fromStdString(checkpoint.string()), path))
      throw std::runtime_error(tr("cannot write %1").arg(path).toStdString());
    emit logMessage(tr("Checkpoint %1 copied to %2").arg(QString::fromStdString(checkpoint.string()), path), false);
    return true;
  } catch (const std::exception& e) {
    emit problem(tr("Cannot export the checkpoint"), QString("%1\n\n%2").arg(source, QString::fromUtf8(e.what())));
    return false;
  }
}

}  // namespace dojo::app
