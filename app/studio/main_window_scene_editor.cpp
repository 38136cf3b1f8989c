// MainWindow, part 2: the Edit scene tab — the scene editor beside the training view, following
// the session's scene file, locked while a run trains, and feeding saved files back to the session.
#include <filesystem>

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QTabWidget>
#include <QTimer>

#include "app/studio/main_window.h"
#include "core/base/resource_dir.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::app {

namespace {

// Tab indices of the central widget.
constexpr int kTrainTab = 0;
constexpr int kEditTab = 1;

}  // namespace

void MainWindow::buildCentralTabs() {
  // Train shows the session's 3D view; Edit scene holds the scene editor.
  m_centralTabs = new QTabWidget(this);
  m_centralTabs->setObjectName("centralTabs");
  m_centralTabs->setDocumentMode(true);
  m_centralTabs->addTab(m_viewport, tr("Train"));
  m_sceneEditor = new widgets::SceneEditorWidget(this);
  m_centralTabs->addTab(m_sceneEditor, tr("Edit scene"));
  setCentralWidget(m_centralTabs);

  // The editor gets the whole window: the training docks step aside while it is shown and come
  // back as they were on the Train tab.
  connect(m_centralTabs, &QTabWidget::currentChanged, this, [this](int index) {
    const std::vector<QDockWidget*> docks = {m_paramDock, m_plotDock, m_logDock, m_runsDock};
    if (index == kEditTab) {
      m_docksBeforeEditing.clear();
      for (QDockWidget* dock : docks)
        if (dock && dock->isVisible()) {
          m_docksBeforeEditing.push_back(dock);
          dock->hide();
        }
    } else {
      for (QDockWidget* dock : m_docksBeforeEditing) dock->show();
      m_docksBeforeEditing.clear();
    }
  });
}

QString MainWindow::sessionSceneFile() const {
  // Only scenes with a scene_file parameter are built from a scene file.
  const core::ParamSet& scene = m_controller->config().section("scene");
  if (!scene.has("scene_file")) return {};
  const auto* file = std::get_if<std::string>(&scene.value("scene_file"));
  if (file && !file->empty()) return QString::fromStdString(core::resolveDataPath(*file).string());
  const std::filesystem::path fallback = core::resourceDir() / "scenes" / (m_controller->config().sceneId + ".yaml");
  return std::filesystem::exists(fallback) ? QString::fromStdString(fallback.string()) : QString();
}

void MainWindow::connectSceneEditor() {
  // Autosave copies live in the workspace, so each workspace recovers its own edits.
  m_sceneEditor->document()->setAutosaveDir(QDir(m_controller->workspace()).filePath("autosave"));
  auto updateTabTitle = [this] {
    m_centralTabs->setTabText(kEditTab, tr("Edit scene — %1").arg(m_sceneEditor->title()));
  };
  connect(m_sceneEditor, &widgets::SceneEditorWidget::titleChanged, this, updateTabTitle);
  connect(m_sceneEditor, &widgets::SceneEditorWidget::saved, this, &MainWindow::useSavedScene);

  // Edits are locked while a run trains; a new config brings its scene file.
  connect(m_controller, &TrainingController::phaseChanged, this,
          [this] { m_sceneEditor->setReadOnly(m_controller->isSessionActive()); });
  connect(m_controller, &TrainingController::configChanged, this, &MainWindow::followSessionScene);
  connect(trainAction(), &QAction::triggered, this, [this] {
    if (m_sceneEditor->document()->isDirty() &&
        QFileInfo(m_sceneEditor->currentFile()) == QFileInfo(sessionSceneFile()))
      appendLog(tr("The scene editor has unsaved edits; this run uses the file as last saved"), true);
  });
  followSessionScene();
  updateTabTitle();

  // Once the window is up, a crash's unsaved scene edits are offered (only when a copy exists).
  QTimer::singleShot(0, this, [this] {
    if (widgets::SceneDocument::findAutosave(m_sceneEditor->document()->autosaveDir()) &&
        m_sceneEditor->offerAutosaveRecovery())
      m_centralTabs->setCurrentIndex(kEditTab);
  });
}

void MainWindow::followSessionScene() {
  // Unsaved edits stay; otherwise the editor shows the file the session would train on.
  const QString file = sessionSceneFile();
  if (file.isEmpty() || m_sceneEditor->document()->isDirty()) return;
  if (QFileInfo(file) == QFileInfo(m_sceneEditor->currentFile())) return;
  QString error;
  if (!m_sceneEditor->openFile(file, &error)) appendLog(tr("Scene editor: %1").arg(error), true);
}

void MainWindow::useSavedScene(const QString& path) {
  // A saved scene becomes the session's scene file when its scene reads one.
  if (!m_controller->config().section("scene").has("scene_file")) {
    appendLog(tr("Scene saved to %1 (the %2 scene is not built from a scene file)")
                  .arg(path, QString::fromStdString(m_controller->config().sceneId)),
              false);
    return;
  }
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (m_controller->editParam("scene", "scene_file", core::ParamValue(absolute.toStdString())))
    appendLog(tr("Scene saved to %1; the next run trains on it (scene.scene_file)").arg(absolute), false);
}

}  // namespace dojo::app
