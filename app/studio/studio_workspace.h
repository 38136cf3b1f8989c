#pragma once
// Where the studio keeps its runs: the workspace folder and fresh run folder names inside it.

#include <QString>
#include <QStringList>

namespace dojo::app {

/// The workspace folder: the value of `--workspace DIR` (or `--workspace=DIR`) in `arguments`,
/// else the environment variable ROBODOJO_WORKSPACE, else ~/RoboDojo.
QString resolveWorkspace(const QStringList& arguments);

/// The folder holding the workspace's runs: <workspace>/runs (not created here).
QString workspaceRunsFolder(const QString& workspace);

/// A run folder path that does not exist yet: <workspace>/runs/<scene>-<algorithm>-<yyyyMMdd-hhmmss>,
/// with a numeric suffix when that name is taken. The folder itself is not created.
QString freshRunDirectory(const QString& workspace, const QString& sceneId, const QString& algorithmId);

}  // namespace dojo::app
