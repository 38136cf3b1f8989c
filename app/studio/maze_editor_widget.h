#pragma once
// MazeEditorWidget: the maze in 3D, edited by clicking walls and dragging starts and goals, with a
// learner's value heatmap over the floor.

#include <QString>
#include <QWidget>

#include <optional>

#include "app/studio/maze_edit_grid.h"

class QLabel;
class QUndoStack;

namespace dojo::widgets {
class ViewportWidget;
}

namespace dojo::app {

/// A maze file editor. The maze is drawn in a ViewportWidget (floor tiles, wall boxes, green starts,
/// gold goals); a left click on a cell toggles wall/free, pressing on a start or goal and releasing
/// on a free cell moves it (other drags move the camera). Toolbar: New, Open, Save, Save as, Undo,
/// Redo, Heatmap (a maze run folder or checkpoint: its learner's mean value per cell colours the
/// floor, with a colour bar), Export heatmap CSV / PNG. A line under the view shows the maze
/// parser's verdict (with line and column); Save is refused while the maze is invalid.
class MazeEditorWidget : public QWidget {
  Q_OBJECT

 public:
  explicit MazeEditorWidget(QWidget* parent = nullptr);
  ~MazeEditorWidget() override;

  /// The maze text being edited.
  QString text() const { return QString::fromStdString(m_grid.text()); }
  /// Replaces the maze with `text` as a new document (undo history cleared, not modified).
  void setText(const QString& text, const QString& filePath = {});
  /// The file the maze is saved to, empty for a new maze.
  QString filePath() const { return m_filePath; }
  /// True when edits were made since the last open or save.
  bool isModified() const;
  /// The parser's message, empty while the maze is valid.
  QString validationMessage() const { return m_validation; }
  /// True while the maze is valid.
  bool isValid() const { return m_validation.isEmpty(); }
  /// The edit history.
  QUndoStack* undoStack() const { return m_undo; }
  /// The 3D view.
  widgets::ViewportWidget* viewport() const { return m_viewport; }
  /// The scene drawn (body roles, heat range).
  const MazeEditScene& scene() const { return m_scene; }
  /// The heatmap shown, if any.
  const std::optional<scenes::MazeValueMap>& heatmap() const { return m_heat; }

 public slots:
  /// Starts a new walled-in height × width maze.
  void newMaze(int height, int width);
  /// Opens a maze file; false (with a message box unless quiet) when it cannot be read. A file
  /// that reads but does not parse opens, with the parser's line and column in the validation line.
  bool openFile(const QString& path);
  /// Saves to filePath() (asks for one when empty); false when invalid or the write failed.
  bool save();
  /// Saves to `path` atomically (QSaveFile); false when invalid or the write failed.
  bool saveAs(const QString& path);
  /// The edit a click on a cell makes: wall ↔ free (ignored on starts, goals and outside).
  void cellClicked(int row, int col);
  /// The edit a drag makes: the start/goal at (row, col) moves onto the free cell (toRow, toCol).
  void moveMarker(int row, int col, int toRow, int toCol);
  /// Computes the value heatmap of a maze run folder or checkpoint (as `robodojo heatmap` does) and
  /// shows it over the run's maze; false with *error (and the message shown) when it fails.
  bool loadHeatmap(const QString& runOrCheckpoint, QString* error = nullptr);
  /// Shows a value map over the current maze (must have the maze's size).
  void setHeatmap(const scenes::MazeValueMap& map);
  /// Removes the heatmap.
  void clearHeatmap();
  /// Writes the heatmap as CSV (row,col,cell,value); false without a heatmap or on a write error.
  bool exportHeatmapCsv(const QString& path, QString* error = nullptr) const;
  /// Writes the viewport with the colour bar as PNG; false when it could not be rendered or written.
  bool exportPng(const QString& path, QString* error = nullptr);
  /// Makes the editor's own message boxes silent (tests); messages still go to the status line.
  void setQuiet(bool quiet) { m_quiet = quiet; }

 signals:
  /// The maze text changed (edit, undo, open).
  void textChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  /// Asks to save, discard or cancel when there are unsaved edits (not when quiet).
  void closeEvent(QCloseEvent* event) override;

 private:
  friend class MazeTextCommand;
  void applyGrid(const MazeEditGrid& grid);
  void pushEdit(const MazeEditGrid& next, const QString& label);
  void rebuildScene(bool keepCamera);
  void updateStatus();
  void message(const QString& title, const QString& text);
  QString source() const;
  void buildToolbar();
  std::optional<MazeBodyRole> roleAt(const QPoint& position) const;

  MazeEditGrid m_grid;
  MazeEditScene m_scene;
  std::optional<scenes::MazeValueMap> m_heat;
  QString m_filePath;
  QString m_validation;
  QString m_heatSource;
  QUndoStack* m_undo = nullptr;
  widgets::ViewportWidget* m_viewport = nullptr;
  QLabel* m_status = nullptr;
  QLabel* m_legend = nullptr;
  bool m_quiet = false;
  bool m_sceneShown = false;
  // A press on a start/goal marker waiting for its release.
  std::optional<MazeBodyRole> m_dragFrom;
  std::optional<MazeBodyRole> m_clickOn;
  QPoint m_pressPosition;
};

/// Opens a MazeEditorWidget window (deleted on close) on `mazeFile`, or on a new 10 × 10 maze
/// when it is empty; returns the editor.
MazeEditorWidget* showMazeEditor(QWidget* parent, const QString& mazeFile = {});

}  // namespace dojo::app
