#include "app/studio/study_window.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>

#include "app/studio/study_steps_to_goal_panel.h"
#include "widgets/study/study_browser_widget.h"

namespace dojo::app {

StudyWindow::StudyWindow(QWidget* parent)
    : QMainWindow(parent), m_browser(new widgets::StudyBrowserWidget(this)), m_stepsToGoal(new StepsToGoalPanel) {
  setCentralWidget(m_browser);
  m_browser->addPlotTab(m_stepsToGoal, tr("Steps to goal"));
  connect(m_browser, &widgets::StudyBrowserWidget::selectionChanged, this, [this] { updateStepsToGoal(); });
  connect(m_browser, &widgets::StudyBrowserWidget::studyReloaded, this, [this] { updateStepsToGoal(); });

  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open study…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open study folder"), m_browser->studyDir());
    if (!dir.isEmpty()) openStudy(dir);
  });
  file->addAction(tr("Close"), this, &QWidget::close);
  resize(1200, 860);
}

bool StudyWindow::openStudy(const QString& dir) {
  setWindowTitle(tr("Study — %1").arg(QFileInfo(dir).fileName()));
  return m_browser->openStudy(dir);
}

void StudyWindow::updateStepsToGoal() {
  // Only maze cells have goal reaches; the others are left out of this tab.
  std::vector<StepsToGoalGroup> groups;
  for (const QString& cell : m_browser->selectedCells()) {
    const widgets::StudyCellInfo* info = m_browser->cellInfo(cell);
    if (info && (info->scene.isEmpty() || info->scene == "maze")) groups.push_back({cell, info->runFolders});
  }
  m_stepsToGoal->setGroups(groups);
}

StudyWindow* showStudyWindow(QWidget* parent, const QString& dir) {
  QString folder = dir;
  if (folder.isEmpty()) folder = QFileDialog::getExistingDirectory(parent, QObject::tr("Open study folder"));
  if (folder.isEmpty()) return nullptr;
  auto* window = new StudyWindow(parent);
  window->setWindowFlag(Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->openStudy(folder);
  window->show();
  return window;
}

QWidget* showRunStepsToGoal(QWidget* parent, const QString& runDir) {
  auto* panel = new StepsToGoalPanel(parent);
  panel->setWindowFlag(Qt::Window);
  panel->setAttribute(Qt::WA_DeleteOnClose);
  panel->setWindowTitle(QObject::tr("Steps to goal — %1").arg(QFileInfo(runDir).fileName()));
  panel->setGroups({{QFileInfo(runDir).fileName(), {QFileInfo(runDir).absoluteFilePath()}}});
  panel->resize(900, 560);
  panel->show();
  return panel;
}

}  // namespace dojo::app
