#include "app/studio/studio_main.h"

#include <QApplication>

#include "app/studio/main_window.h"
#include "app/studio/studio_workspace.h"

namespace dojo::app {

int runStudio(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName("RoboDojo Studio");
  QApplication::setOrganizationName("RoboDojo");
  MainWindow window(resolveWorkspace(QApplication::arguments()));
  window.resize(1280, 800);
  window.show();
  return QApplication::exec();
}

}  // namespace dojo::app
