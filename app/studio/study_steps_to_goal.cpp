#include "app/studio/study_steps_to_goal.h"
#include "widgets/common/fail_with.h"

#include <QDir>
#include <QFileInfo>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/base/input_error.h"
#include "core/train/run_log_reader.h"

namespace dojo::app {

using widgets::failWith;

bool readGoalReaches(const QString& runDir, GoalReachSeries& out, QString* error) {
  out = GoalReachSeries{};
  const std::string column = std::string(core::kRewardColumnPrefix) + "steps_to_goal";
  try {
    // metrics.csv through core's one reader (quoting, torn last line, file:line errors).
    const core::CsvTable metrics = core::readRunLog(std::filesystem::path(runDir.toStdString()), core::RunLog::Metrics);
    if (!metrics.exists()) return failWith(error, QString::fromStdString(metrics.path().string()) + ": cannot read");
    const int stepColumn = metrics.column(core::kColumnStep), reachColumn = metrics.column(column);
    if (stepColumn < 0 || reachColumn < 0)
      return failWith(error, QString::fromStdString(metrics.path().string()) +
                                 ":1: no 'step' or 'reward/steps_to_goal' column (not a maze run?)");

    // A reach wherever steps_to_goal > 0, in step order.
    for (std::size_t r = 0; r < metrics.rowCount(); ++r) {
      const auto step = metrics.number(r, stepColumn);
      const double taken = metrics.number(r, reachColumn).value_or(0.0);
      if (!step) throw core::InputError({metrics.path().string(), metrics.line(r), stepColumn + 1, "step"}, "no step");
      if (taken > 0.0 && (out.steps.empty() || *step >= out.steps.back())) {
        out.steps.push_back(*step);
        out.stepsTaken.push_back(taken);
      }
    }
  } catch (const core::InputError& e) {
    return failWith(error, QString::fromStdString(e.what()));
  }
  return true;
}

MazeTaskLayout readMazeTaskLayout(const QString& runDir) {
  MazeTaskLayout layout;
  try {
    const YAML::Node root = YAML::LoadFile(QDir(runDir).filePath("config.yaml").toStdString());
    const YAML::Node params = root["scene"]["params"];
    if (params && params["steps_per_task"]) layout.stepsPerTask = params["steps_per_task"].as<long long>();
    if (params && params["task"]) layout.battery = params["task"].as<std::string>() == "battery";
    if (root["trainer"] && root["trainer"]["steps"]) layout.totalSteps = root["trainer"]["steps"].as<long long>();
  } catch (const std::exception&) {
    // No or unreadable config: the defaults.
  }
  return layout;
}

bool computeStepsToGoal(const std::vector<StepsToGoalGroup>& groups, const StepsToGoalOptions& options,
                        StepsToGoalFigure& out, QString* error) {
  out = StepsToGoalFigure{};
  struct SeedCurve {
    std::vector<double> x, y;
  };
  std::vector<std::vector<SeedCurve>> seeds(groups.size());
  double maxX = 0.0;
  long long stepsPerTask = 0;
  bool battery = false;

  // Per run: its reaches, their trailing running median, and the run's length and task layout.
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const QString& runDir : groups[g].runDirs) {
      if (!QFileInfo(QDir(runDir).filePath(core::runLogFileName(core::RunLog::Metrics))).isFile()) {
        out.notes << runDir + ": no metrics.csv yet";
        continue;
      }
      GoalReachSeries reaches;
      if (!readGoalReaches(runDir, reaches, error)) return false;
      const MazeTaskLayout layout = readMazeTaskLayout(runDir);
      if (stepsPerTask == 0) stepsPerTask = layout.stepsPerTask, battery = layout.battery;
      maxX = std::max(maxX, static_cast<double>(layout.totalSteps));
      if (reaches.steps.empty()) {
        out.notes << runDir + ": no goal reach";
        continue;
      }
      maxX = std::max(maxX, reaches.steps.back());
      seeds[g].push_back({reaches.steps, widgets::runningMedian(reaches.stepsTaken, options.window)});
    }
  }

  // Every group on one grid over the longest run, reduced over its seeds.
  const std::vector<double> grid = widgets::evenGrid(maxX, std::max(options.gridPoints, 2));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (seeds[g].empty()) continue;
    std::vector<std::vector<double>> sampled;
    for (const SeedCurve& seed : seeds[g]) sampled.push_back(widgets::sampleStepFunction(seed.x, seed.y, grid));
    const widgets::ReducedCurve reduced = widgets::reduceOverSeeds(sampled, options.reduction);
    widgets::CurveData curve;
    const QString how = options.reduction == widgets::SeedReduction::Median ? "median" : "mean";
    curve.name = seeds[g].size() == 1 ? groups[g].name
                                      : QString("%1 (%2 of %3 seeds)").arg(groups[g].name, how).arg(seeds[g].size());
    curve.x = grid;
    curve.y = reduced.centre;
    if (seeds[g].size() > 1) curve.lo = reduced.lo, curve.hi = reduced.hi;
    out.curves.push_back(std::move(curve));
  }

  // Task 2 and task 3 begin after one and two task lengths.
  if (battery && stepsPerTask > 0)
    for (int k = 1; k <= 2; ++k)
      if (static_cast<double>(k * stepsPerTask) < maxX)
        out.taskBoundaries.push_back(static_cast<double>(k * stepsPerTask));
  return true;
}

void showStepsToGoal(widgets::CurvePlotWidget& plot, const StepsToGoalFigure& figure, int window) {
  plot.setAxisLabels(QObject::tr("env steps (task boundaries dashed)"),
                     QObject::tr("steps to goal (running median of %1 reaches)").arg(window));
  plot.setVerticalLines(figure.taskBoundaries);
  plot.setCurves(figure.curves);
}

}  // namespace dojo::app
