#pragma once
// `robodojo plots --steps-to-goal FOLDER... --out DIR`: the steps-to-goal figure without a window.

#include <QStringList>

namespace dojo::app {

/// Writes steps_to_goal.png/.pdf/.svg/.csv into `out` for `folders`: each study folder gives one
/// curve per cell (only `cells` when given), each run folder one curve. `window` is the running
/// median's reach count. Needs a QApplication. Exit 0 on success, 2 with one stderr line naming
/// the file otherwise.
int exportStepsToGoal(const QStringList& folders, const QStringList& cells, int window, const QString& out);

}  // namespace dojo::app
