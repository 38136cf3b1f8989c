#pragma once
// StepsToGoalPanel: the steps-to-goal plot of a few run groups with its window and seed controls.

#include <QWidget>

#include "app/studio/study_steps_to_goal.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;

namespace dojo::app {

/// A CurvePlotWidget of computeStepsToGoal over the groups given, with a window spin box
/// (reaches per running median), median/mean over seeds, log y and an Export button.
class StepsToGoalPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StepsToGoalPanel(QWidget* parent = nullptr);

  /// Replaces the groups and recomputes.
  void setGroups(const std::vector<StepsToGoalGroup>& groups);
  /// Sets the running-median window (reaches, ≥ 1) and recomputes.
  void setWindow(int window);
  /// The options in use.
  StepsToGoalOptions options() const;
  /// The plot.
  widgets::CurvePlotWidget* plot() const { return m_plot; }
  /// The last problem or note shown, empty when none.
  QString messageText() const;

 private:
  void recompute();

  std::vector<StepsToGoalGroup> m_groups;
  widgets::CurvePlotWidget* m_plot = nullptr;
  QSpinBox* m_window = nullptr;
  QComboBox* m_reduction = nullptr;
  QCheckBox* m_logY = nullptr;
  QLabel* m_message = nullptr;
};

}  // namespace dojo::app
