#pragma once
// SceneEditorWidget: the studio's scene editor — tree, 3D view in edit mode, inspector, warnings.

#include <map>
#include <vector>

#include <QWidget>

#include "core/sim/scene_checks.h"
#include "widgets/editor/scene_edits.h"
#include "widgets/editor/scene_render.h"

class QAction;
class QComboBox;
class QLabel;
class QListWidget;
class QToolBar;
class QWidget;

namespace dojo::widgets {

class SceneDocument;
class SceneInspectorWidget;
class SceneSimulateController;
class SceneTreeWidget;
class ViewportWidget;

/// A self-contained editor for scene files. Toolbar: New, Open, Save, Save as, Revert, Undo, Redo,
/// the palette (box, sphere, cylinder, capsule, marker, spawn area, one entry per robot builder),
/// Duplicate, Delete, the snap step and Simulate. Left the scene tree, centre the viewport in edit
/// mode (click selects, drag moves on the ground plane with grid snapping, handles move along an
/// axis or turn about z), right the inspector, below the warnings of checkScene (click one to
/// select its items). Every edit is undoable; unsaved edits are autosaved.
class SceneEditorWidget : public QWidget {
  Q_OBJECT

 public:
  /// An editor on an empty untitled scene.
  explicit SceneEditorWidget(QWidget* parent = nullptr);
  ~SceneEditorWidget() override;

  /// The document (scene, undo stack, file).
  SceneDocument* document() const { return m_document; }
  /// The saved file the scene comes from (empty when untitled); train with `--scene-file` on it.
  QString currentFile() const;
  /// "bimanual_reach.yaml*" now (titleChanged reports changes).
  QString title() const;
  /// Opens a scene file; false with the parser's message (naming the line) in `error`.
  bool openFile(const QString& path, QString* error = nullptr);

  /// Locks every edit (while training runs; the view stays usable).
  void setReadOnly(bool readOnly);
  /// True while edits are locked.
  bool isReadOnly() const { return m_readOnly; }

  /// Adds a palette item in front of the camera, on the surface below it, snapped; returns false when refused.
  bool addItem(PaletteKind kind, const std::string& builder = {});
  /// The palette's action for a kind (robots: by builder id), or nullptr.
  QAction* paletteAction(PaletteKind kind, const std::string& builder = {}) const;
  /// The toolbar action named by its objectName ("save", "undo", "simulate", ...), or nullptr.
  QAction* action(const QString& name) const;

  /// Asks to save unsaved edits (Save / Discard / Cancel); false when the user cancels.
  bool confirmClose();
  /// On start: offers an autosave copy left by a crash (Restore / Discard); true when restored.
  bool offerAutosaveRecovery();

  /// The view, tree, inspector and warnings list (for tests and the lead's layout).
  ViewportWidget* viewport() const { return m_viewport; }
  SceneTreeWidget* tree() const { return m_tree; }
  SceneInspectorWidget* inspector() const { return m_inspector; }
  QListWidget* warningsList() const { return m_warnings; }
  /// The simulate run (tests drive it without waiting).
  SceneSimulateController* simulation() const { return m_simulate; }
  /// The current warnings.
  const std::vector<sim::SceneWarning>& warnings() const { return m_warningData; }
  /// The drawing of the current scene.
  const SceneRender& render() const { return m_render; }

 signals:
  /// "bimanual_reach.yaml*" (star while unsaved), for the window title or tab.
  void titleChanged(const QString& title);
  /// The scene was saved to `path`.
  void saved(const QString& path);
  /// One line for a status bar (refused edits, errors).
  void statusMessage(const QString& message);

 private:
  void buildToolBar();
  void buildPalette();
  void onSceneChanged();
  void onSelectionChanged();
  void onDragFinished(int target, const core::Pose& after);
  void updateWarnings();
  void updateActions();
  void showStatus(const QString& message);
  void newFile();
  void openDialog();
  bool saveFile();
  bool saveFileAs();
  void revertFile();
  void duplicateSelection();
  void deleteSelection();
  void startSimulation();
  void showScenePoses();

  SceneDocument* m_document;
  SceneSimulateController* m_simulate;
  QToolBar* m_toolBar = nullptr;
  SceneTreeWidget* m_tree;
  ViewportWidget* m_viewport;
  SceneInspectorWidget* m_inspector;
  QListWidget* m_warnings;
  QLabel* m_status;
  QWidget* m_simulateBar = nullptr;
  QLabel* m_simulateLabel = nullptr;
  QComboBox* m_snap = nullptr;
  std::map<QString, QAction*> m_actions;
  std::vector<std::pair<std::pair<PaletteKind, std::string>, QAction*>> m_palette;
  SceneRender m_render;
  std::vector<sim::SceneWarning> m_warningData;
  bool m_readOnly = false;
  bool m_resetView = true;
};

}  // namespace dojo::widgets
