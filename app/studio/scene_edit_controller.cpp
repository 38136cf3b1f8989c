#include "app/studio/scene_edit_controller.h"

#include <filesystem>

#include <QAction>
#include <QDir>
#include <QFileInfo>

#include "app/studio/training_controller.h"
#include "core/base/resource_dir.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"

namespace dojo::app {

SceneEditController::SceneEditController(TrainingController* controller, widgets::SceneEditorWidget* editor,
                                         QAction* trainAction, QObject* parent)
    : QObject(parent), m_controller(controller), m_editor(editor) {
  // Autosave copies live in the workspace, so each workspace recovers its own edits.
  editor->document()->setAutosaveDir(QDir(controller->workspace()).filePath("autosave"));
  connect(editor, &widgets::SceneEditorWidget::saved, this, &SceneEditController::useSavedScene);

  // Edits are locked while a run trains; a new config brings its scene file.
  connect(controller, &TrainingController::phaseChanged, this,
          [this] { m_editor->setReadOnly(m_controller->isSessionActive()); });
  connect(controller, &TrainingController::configChanged, this, &SceneEditController::followSessionScene);
  connect(trainAction, &QAction::triggered, this, [this] {
    if (m_editor->document()->isDirty() && QFileInfo(m_editor->currentFile()) == QFileInfo(sessionSceneFile()))
      emit logMessage(tr("The scene editor has unsaved edits; this run uses the file as last saved"), true);
  });
}

QString SceneEditController::sessionSceneFile() const {
  // Only scenes with a scene_file parameter are built from a scene file.
  const core::ParamSet& scene = m_controller->config().section("scene");
  if (!scene.has("scene_file")) return {};
  const auto* file = std::get_if<std::string>(&scene.value("scene_file"));
  if (file && !file->empty()) return QString::fromStdString(core::resolveDataPath(*file).string());
  const std::filesystem::path fallback = core::resourceDir() / "scenes" / (m_controller->config().sceneId + ".yaml");
  return std::filesystem::exists(fallback) ? QString::fromStdString(fallback.string()) : QString();
}

void SceneEditController::followSessionScene() {
  // Unsaved edits stay; otherwise the editor shows the file the session would train on.
  const QString file = sessionSceneFile();
  if (file.isEmpty() || m_editor->document()->isDirty()) return;
  if (QFileInfo(file) == QFileInfo(m_editor->currentFile())) return;
  QString error;
  if (!m_editor->openFile(file, &error)) emit logMessage(tr("Scene editor: %1").arg(error), true);
}

void SceneEditController::useSavedScene(const QString& path) {
  // A saved scene becomes the session's scene file when its scene reads one.
  if (!m_controller->config().section("scene").has("scene_file")) {
    emit logMessage(tr("Scene saved to %1 (the %2 scene is not built from a scene file)")
                        .arg(path, QString::fromStdString(m_controller->config().sceneId)),
                    false);
    return;
  }
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (m_controller->editParam("scene", "scene_file", core::ParamValue(absolute.toStdString())))
    emit logMessage(tr("Scene saved to %1; the next run trains on it (scene.scene_file)").arg(absolute), false);
}

bool SceneEditController::offerAutosaveRecovery() {
  // Only when a copy exists, so a clean start asks nothing.
  return widgets::SceneDocument::findAutosave(m_editor->document()->autosaveDir()) && m_editor->offerAutosaveRecovery();
}

}  // namespace dojo::app
