// MainWindow, part 2: the central tabs — Train (the 3D view) and Edit scene (the scene editor,
// kept on the session's scene file by a SceneEditController); the docks step aside while editing.
#include <QDockWidget>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "app/studio/main_window.h"
#include "app/studio/scene_edit_controller.h"
#include "widgets/common/divergence_banner.h"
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
  // Above the tabs, the banner a diverged run shows (hidden otherwise).
  auto* central = new QWidget(this);
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  m_divergenceBanner = new widgets::DivergenceBanner(central);
  column->addWidget(m_divergenceBanner);
  column->addWidget(m_centralTabs, 1);
  setCentralWidget(central);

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

QString MainWindow::sessionSceneFile() const { return m_sceneEdit->sessionSceneFile(); }

void MainWindow::connectSceneEditor() {
  // The controller keeps the editor on the session's scene file; the window keeps the tab's title.
  m_sceneEdit = new SceneEditController(m_controller, m_sceneEditor, trainAction(), this);
  connect(m_sceneEdit, &SceneEditController::logMessage, this, &MainWindow::appendLog);
  auto updateTabTitle = [this] {
    m_centralTabs->setTabText(kEditTab, tr("Edit scene — %1").arg(m_sceneEditor->title()));
  };
  connect(m_sceneEditor, &widgets::SceneEditorWidget::titleChanged, this, updateTabTitle);
  m_sceneEdit->followSessionScene();
  updateTabTitle();

  // Once the window is up, a crash's unsaved scene edits are offered (only when a copy exists).
  QTimer::singleShot(0, this, [this] {
    if (m_sceneEdit->offerAutosaveRecovery()) m_centralTabs->setCurrentIndex(kEditTab);
  });
}

}  // namespace dojo::app
