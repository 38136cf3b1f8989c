#include "app/studio/studio_main.h"

#include <QAction>
#include <QApplication>
#include <QTimer>

#include "app/studio/main_window.h"
#include "app/studio/model_play_controller.h"
#include "app/studio/studio_workspace.h"

namespace dojo::app {

namespace {

// The value of "--name VALUE" or "--name=VALUE" on the command line (empty when absent).
QString optionValue(const QStringList& arguments, const QString& name) {
  for (int i = 0; i < arguments.size(); ++i) {
    if (arguments[i] == name && i + 1 < arguments.size()) return arguments[i + 1];
    if (arguments[i].startsWith(name + "=")) return arguments[i].mid(name.size() + 1);
  }
  return {};
}

}  // namespace

int runStudio(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName("RoboDojo Studio");
  QApplication::setOrganizationName("RoboDojo");
  const QStringList arguments = QApplication::arguments();
  MainWindow window(resolveWorkspace(arguments));
  window.resize(1280, 800);
  window.show();
  // `robodojo studio --model FILE [--scene S]`: the model plays once the window is up (a problem shows its message
  // box).
  const QString model = optionValue(arguments, "--model");
  if (!model.isEmpty())
    QTimer::singleShot(0, &window, [&window, model, scene = optionValue(arguments, "--scene")] {
      if (window.modelPlay()->openModel(model, scene)) window.trainAction()->trigger();
    });
  return QApplication::exec();
}

}  // namespace dojo::app
