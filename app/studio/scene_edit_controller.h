#pragma once
// SceneEditController: ties the Edit scene tab's editor to the session — it shows the session's
// scene file, locks while a run trains, and makes a saved file the session's scene_file.

#include <QObject>
#include <QString>

class QAction;

namespace dojo::widgets {
class SceneEditorWidget;
}

namespace dojo::app {

class TrainingController;

/// Keeps a SceneEditorWidget in step with the TrainingController's config: autosave copies in
/// `<workspace>/autosave`, the editor on the file the session would train on (unless it holds
/// unsaved edits), read-only while a session is active, a saved file applied as
/// `scene.scene_file`, and a warning in the log when training starts over unsaved edits of that
/// file. The window keeps the tab itself (title, switching).
class SceneEditController : public QObject {
  Q_OBJECT

 public:
  /// Connects `editor` to `controller`; `trainAction` is the session's Train action. None are
  /// owned; all must outlive this controller. Call followSessionScene() once logMessage is wired.
  SceneEditController(TrainingController* controller, widgets::SceneEditorWidget* editor, QAction* trainAction,
                      QObject* parent = nullptr);

  /// The scene file the session's scene reads (its `scene_file` parameter, or the scene's default
  /// file in resources/scenes/), or empty for scenes not built from a scene file.
  QString sessionSceneFile() const;
  /// Opens the session's scene file in the editor unless it holds unsaved edits or shows it already.
  void followSessionScene();
  /// Makes a file the editor saved the session's scene file (when its scene reads one).
  void useSavedScene(const QString& path);
  /// Offers a crash's unsaved scene edits when an autosave copy exists; true when they were restored.
  bool offerAutosaveRecovery();

 signals:
  /// A line for the log; `error` for warnings.
  void logMessage(const QString& text, bool error);

 private:
  TrainingController* m_controller;
  widgets::SceneEditorWidget* m_editor;
};

}  // namespace dojo::app
