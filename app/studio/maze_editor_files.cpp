// MazeEditorWidget's file side: open, save, heatmap computation and exports.

#include <QApplication>
#include <QCloseEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QSaveFile>
#include <QTemporaryDir>
#include <QUndoStack>

#include <exception>

#include "app/app_catalog.h"
#include "app/studio/maze_editor_widget.h"
#include "core/train/restored_run.h"
#include "scenes/maze/maze_run_value_map.h"
#include "widgets/common/fail_with.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::app {

using widgets::failWith;

bool MazeEditorWidget::openFile(const QString& path) {
  // Unreadable: a message. Readable but invalid: opened, with the parser's line and column shown.
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    message(tr("Open maze"), path + ": cannot read (" + file.errorString() + ")");
    return false;
  }
  setText(QString::fromUtf8(file.readAll()), QFileInfo(path).absoluteFilePath());
  if (!isValid()) message(tr("Open maze"), m_validation);
  return true;
}

bool MazeEditorWidget::save() {
  if (m_filePath.isEmpty()) {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save maze as"), QString(), tr("Mazes (*.txt)"));
    return !path.isEmpty() && saveAs(path);
  }
  return saveAs(m_filePath);
}

bool MazeEditorWidget::saveAs(const QString& path) {
  // Refused while the parser rejects the maze, so a saved file always loads.
  if (!isValid()) {
    message(tr("Save maze"), tr("Not saved: %1").arg(m_validation));
    return false;
  }
  QSaveFile file(path);
  const QByteArray bytes = text().toUtf8();
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    message(tr("Save maze"), path + ": cannot write (" + file.errorString() + ")");
    return false;
  }
  m_filePath = QFileInfo(path).absoluteFilePath();
  m_validation = QString::fromStdString(validateMazeText(m_grid.text(), m_filePath.toStdString()));
  m_undo->setClean();
  updateStatus();
  return true;
}

bool MazeEditorWidget::loadHeatmap(const QString& runOrCheckpoint, QString* error) {
  // The same computation as `robodojo heatmap` (scenes::computeRunValueMap), default visits/seed.
  QApplication::setOverrideCursor(Qt::WaitCursor);
  std::optional<scenes::MazeRunValueMap> result;
  QString problem;
  try {
    const core::RestoredRun run = core::restoreRun(appCatalog(), runOrCheckpoint.toStdString());
    result = scenes::computeRunValueMap(run, runOrCheckpoint.toStdString());
  } catch (const std::exception& e) {
    problem = QString::fromStdString(e.what());
  }
  QApplication::restoreOverrideCursor();
  if (!result) {
    message(tr("Value heatmap"), problem);
    return failWith(error, problem);
  }
  // The map belongs to the run's maze: show that maze when the editor holds another one.
  const QString runMaze = QString::fromStdString(result->maze.toText());
  if (QString::fromStdString(m_grid.text()) != runMaze) setText(runMaze);
  m_heatSource = QFileInfo(runOrCheckpoint).fileName();
  setHeatmap(result->map);
  return true;
}

void MazeEditorWidget::setHeatmap(const scenes::MazeValueMap& map) {
  m_heat = map;
  if (m_heatSource.isEmpty()) m_heatSource = tr("the learner");
  rebuildScene(true);
  updateStatus();
}

void MazeEditorWidget::clearHeatmap() {
  m_heat.reset();
  rebuildScene(true);
  updateStatus();
}

void MazeEditorWidget::closeEvent(QCloseEvent* event) {
  if (m_quiet || !isModified()) return event->accept();
  const auto answer = QMessageBox::question(this, tr("Maze editor"), tr("Save the changes to %1?").arg(source()),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !save())) return event->ignore();
  event->accept();
}

bool MazeEditorWidget::exportHeatmapCsv(const QString& path, QString* error) const {
  if (!m_heat) return failWith(error, tr("No heatmap to export (Heatmap… computes one from a maze run)."));
  if (!isValid()) return failWith(error, tr("The maze is invalid: %1").arg(m_validation));
  const scenes::MazeLayout maze = scenes::parseMaze(m_grid.text(), source().toStdString());
  if (maze.height != m_heat->height || maze.width != m_heat->width)
    return failWith(error, tr("The heatmap does not fit the maze any more."));
  QSaveFile file(path);
  const QByteArray bytes = QByteArray::fromStdString(scenes::mazeValueMapCsv(maze, *m_heat));
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
    return failWith(error, path + ": cannot write (" + file.errorString() + ")");
  return true;
}

bool MazeEditorWidget::exportPng(const QString& path, QString* error) {
  // The viewport's frame, then the colour bar with its range painted into the bottom-left corner.
  QTemporaryDir scratch;
  const QString framePath = scratch.filePath("frame.png");
  if (!m_viewport->screenshot(framePath)) return failWith(error, tr("The 3D view could not be rendered."));
  QImage image(framePath);
  if (image.isNull()) return failWith(error, tr("The 3D view could not be rendered."));
  if (!m_legend->isHidden() && m_legend->pixmap().width() > 0) {
    QPainter painter(&image);
    const QPixmap bar = m_legend->pixmap().scaled(220, 16);
    const QRect box(10, image.height() - 56, bar.width() + 20, 48);
    painter.fillRect(box, QColor(255, 255, 255, 220));
    painter.drawPixmap(box.left() + 10, box.top() + 6, bar);
    painter.setPen(Qt::black);
    painter.drawText(QRect(box.left() + 10, box.top() + 24, bar.width(), 20), Qt::AlignLeft,
                     QString::number(m_scene.heatMin, 'g', 3));
    painter.drawText(QRect(box.left() + 10, box.top() + 24, bar.width(), 20), Qt::AlignHCenter, tr("value"));
    painter.drawText(QRect(box.left() + 10, box.top() + 24, bar.width(), 20), Qt::AlignRight,
                     QString::number(m_scene.heatMax, 'g', 3));
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit())
    return failWith(error, path + ": cannot write");
  return true;
}

}  // namespace dojo::app
