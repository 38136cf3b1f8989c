#include "app/studio/studio_workspace.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>

namespace dojo::app {

QString resolveWorkspace(const QStringList& arguments) {
  // The command line wins, in either "--workspace DIR" or "--workspace=DIR" form.
  for (int i = 0; i < arguments.size(); ++i) {
    const QString& argument = arguments[i];
    if (argument == "--workspace" && i + 1 < arguments.size()) return arguments[i + 1];
    if (argument.startsWith("--workspace=")) return argument.mid(QString("--workspace=").size());
  }
  // Then the environment, then the home folder.
  const QString fromEnv = qEnvironmentVariable("ROBODOJO_WORKSPACE");
  if (!fromEnv.isEmpty()) return fromEnv;
  return QDir::home().filePath("RoboDojo");
}

QString workspaceRunsFolder(const QString& workspace) { return QDir(workspace).filePath("runs"); }

QString freshRunDirectory(const QString& workspace, const QString& sceneId, const QString& algorithmId) {
  // Name by scene, algorithm and local time; count up while the name is taken.
  const QString stem = sceneId + "-" + algorithmId + "-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss");
  const QDir runs(workspaceRunsFolder(workspace));
  QString candidate = runs.filePath(stem);
  for (int n = 2; QFileInfo::exists(candidate); ++n) candidate = runs.filePath(stem + "-" + QString::number(n));
  return candidate;
}

}  // namespace dojo::app
