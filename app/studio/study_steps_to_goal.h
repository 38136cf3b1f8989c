#pragma once
// The steps-to-goal figure of the maze battery: per goal reach the steps it took, as a running
// median over reaches, combined over seeds on a common step grid, with the task boundaries.

#include <QString>
#include <QStringList>

#include <vector>

#include "widgets/study/curve_plot_widget.h"
#include "widgets/study/running_median.h"

namespace dojo::app {

/// The goal reaches of one run: where they happened and how long they took.
struct GoalReachSeries {
  std::vector<double> steps;       ///< Cumulative env step of each reach, ascending.
  std::vector<double> stepsTaken;  ///< Steps since the previous reach (metrics.csv reward/steps_to_goal).
};

/// Reads the reaches from `runDir`/metrics.csv: rows whose reward/steps_to_goal column is > 0.
/// A torn last line is skipped. False with *error naming the file (and line) when the file or
/// the column is missing or a value is not a number.
bool readGoalReaches(const QString& runDir, GoalReachSeries& out, QString* error = nullptr);

/// The task layout of a maze run from its config.yaml.
struct MazeTaskLayout {
  long long stepsPerTask = 100000;  ///< scene.params.steps_per_task (default 100,000).
  long long totalSteps = 0;         ///< trainer.steps (0 when unknown).
  bool battery = true;              ///< scene.params.task is "battery" (or unset).
};

/// Reads config.yaml of a run folder; missing files or keys keep the defaults.
MazeTaskLayout readMazeTaskLayout(const QString& runDir);

/// A named group of runs drawn as one curve (a study cell, or a single run).
struct StepsToGoalGroup {
  QString name;         ///< Legend entry.
  QStringList runDirs;  ///< Run folders (seeds).
};

/// How the figure is computed.
struct StepsToGoalOptions {
  int window = 100;                                                   ///< Reaches per running median, ≥ 1.
  int gridPoints = 300;                                               ///< Common x grid size, ≥ 2.
  widgets::SeedReduction reduction = widgets::SeedReduction::Median;  ///< Over seeds.
};

/// The figure's data.
struct StepsToGoalFigure {
  std::vector<widgets::CurveData> curves;  ///< One per group with reaches; band = min..max over seeds.
  std::vector<double> taskBoundaries;      ///< Steps where task 2 and task 3 begin (battery runs).
  QStringList notes;                       ///< Groups or runs left out (no reaches, not started).
};

/// Computes the figure; false with *error when a run folder's metrics.csv is unreadable.
bool computeStepsToGoal(const std::vector<StepsToGoalGroup>& groups, const StepsToGoalOptions& options,
                        StepsToGoalFigure& out, QString* error = nullptr);

/// Shows `figure` in `plot` with the figure's axis titles and task lines.
void showStepsToGoal(widgets::CurvePlotWidget& plot, const StepsToGoalFigure& figure, int window);

}  // namespace dojo::app
