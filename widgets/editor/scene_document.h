#pragma once
// SceneDocument: the scene being edited, its file, its undo stack, its selection and its autosave.

#include <optional>

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QUndoStack>

#include "core/sim/scene_file.h"
#include "widgets/editor/scene_edits.h"

namespace dojo::widgets {

/// An autosave copy left behind by a session that did not save (found on the next start).
struct SceneAutosave {
  /// The autosaved scene text.
  QString autosaveFile;
  /// The file that was being edited, or empty for a scene never saved.
  QString originalFile;
  /// When the copy was written.
  QDateTime written;
};

/// The model of the scene editor. Every edit is a QUndoCommand pushed on undoStack(); the commands
/// call setScene(). Dirty means the stack is not at its clean index. A few seconds after each edit
/// an autosave copy is written to autosaveDir(); saving or reverting removes it.
class SceneDocument : public QObject {
  Q_OBJECT

 public:
  /// An empty, untitled scene; the autosave directory defaults to AppDataLocation/autosave.
  explicit SceneDocument(QObject* parent = nullptr);
  ~SceneDocument() override;

  /// The scene as edited.
  const sim::SceneDescription& scene() const { return m_scene; }
  /// The file the scene is saved to, or empty for an untitled scene.
  QString filePath() const { return m_path; }
  /// "bimanual_reach.yaml" (or "untitled.yaml").
  QString displayName() const;
  /// True when there are unsaved edits.
  bool isDirty() const { return !m_stack.isClean(); }
  /// The undo stack (its createUndoAction/createRedoAction give the toolbar's actions).
  QUndoStack* undoStack() { return &m_stack; }

  /// Starts a new empty scene (default physics, no items) with no file; clears the undo history.
  void newScene();
  /// Opens a scene file; on a bad file returns false with the parser's message ("file:line: key: ...")
  /// in `error` and keeps the current scene.
  bool load(const QString& path, QString* error = nullptr);
  /// Saves to filePath() (false with a message when untitled or on I/O failure).
  bool save(QString* error = nullptr);
  /// Saves to `path` and makes it the document's file.
  bool saveAs(const QString& path, QString* error = nullptr);
  /// Reloads filePath() from disk, dropping unsaved edits and the undo history.
  bool revert(QString* error = nullptr);

  /// The selected item (invalid for none).
  SceneItem selection() const { return m_selection; }
  /// Selects an item (an item that does not exist clears); emits selectionChanged when it changes.
  void setSelection(const SceneItem& item);
  /// Pushes an edit (the stack runs its redo at once).
  void push(QUndoCommand* command);
  /// Replaces the scene and selects `selection`; for undo commands only (does not touch the stack).
  void setScene(const sim::SceneDescription& scene, const SceneItem& selection);

  /// Where autosave copies go.
  QString autosaveDir() const { return m_autosaveDir; }
  /// Changes the autosave directory (tests use a temporary one).
  void setAutosaveDir(const QString& dir);
  /// Delay between an edit and its autosave, ms (default 3000).
  void setAutosaveDelay(int ms) { m_autosaveTimer.setInterval(ms); }
  /// The autosave copy of this document (written or not).
  QString autosavePath() const;
  /// Writes the autosave copy now (when dirty); false on I/O failure.
  bool writeAutosave();
  /// Removes this document's autosave copy and its sidecar.
  void discardAutosave();
  /// Deletes an autosave copy and its sidecar (the user declined to recover it).
  static void removeAutosave(const SceneAutosave& autosave);
  /// The newest autosave copy in `dir`, or nothing.
  static std::optional<SceneAutosave> findAutosave(const QString& dir);
  /// Opens the original file (if any) and replaces the scene by the autosaved one as one undoable,
  /// unsaved edit; false with a message when the copy cannot be read.
  bool recoverAutosave(const SceneAutosave& autosave, QString* error = nullptr);

 signals:
  /// The scene changed (any edit, undo, redo, load).
  void changed();
  /// The selection changed.
  void selectionChanged(const dojo::widgets::SceneItem& item);
  /// The file path, the dirty state or the name changed: "name.yaml" with a trailing "*" when dirty.
  void titleChanged(const QString& title);

 private:
  void resetTo(const sim::SceneDescription& scene, const QString& path);
  void emitTitle();

  sim::SceneDescription m_scene;
  QString m_path;
  QUndoStack m_stack;
  SceneItem m_selection;
  QString m_autosaveDir;
  QTimer m_autosaveTimer;
  QString m_writtenAutosave;
};

}  // namespace dojo::widgets

Q_DECLARE_METATYPE(dojo::widgets::SceneItem)
