#include "app/studio/study_steps_to_goal_export.h"

#include <QDir>
#include <QFileInfo>

#include <cstdio>

#include "app/studio/study_steps_to_goal.h"
#include "widgets/study/curve_plot_widget.h"
#include "widgets/study/study_folder.h"

namespace dojo::app {

namespace {
int fail(const QString& message) {
  std::fprintf(stderr, "%s\n", message.toLocal8Bit().constData());
  return 2;
}
}  // namespace

int exportStepsToGoal(const QStringList& folders, const QStringList& cells, int window, const QString& out) {
  // The groups: a study's (selected) maze cells, or a run folder on its own.
  std::vector<StepsToGoalGroup> groups;
  for (const QString& folder : folders) {
    if (!widgets::isStudyFolder(folder)) {
      groups.push_back({QFileInfo(folder).fileName(), {QFileInfo(folder).absoluteFilePath()}});
      continue;
    }
    widgets::StudyFolderData study;
    QString error;
    if (!widgets::loadStudyFolder(folder, study, &error)) return fail(error);
    for (const widgets::StudyCellInfo& cell : study.cells)
      if ((cells.isEmpty() || cells.contains(cell.name)) && (cell.scene.isEmpty() || cell.scene == "maze"))
        groups.push_back({cell.name, cell.runFolders});
  }
  if (groups.empty()) return fail("plots --steps-to-goal: no maze cell or run to plot (check --cells)");

  // The figure, drawn offscreen at a paper-friendly size.
  StepsToGoalOptions options;
  options.window = window;
  StepsToGoalFigure figure;
  QString error;
  if (!computeStepsToGoal(groups, options, figure, &error)) return fail(error);
  if (figure.curves.empty()) return fail("plots --steps-to-goal: none of the runs has a goal reach yet");
  for (const QString& note : figure.notes) std::fprintf(stderr, "note: %s\n", note.toLocal8Bit().constData());
  widgets::CurvePlotWidget plot;
  plot.resize(1000, 600);
  showStepsToGoal(plot, figure, window);
  plot.setLogY(true);

  // PNG, PDF, SVG and the data.
  if (!QDir().mkpath(out)) return fail(out + ": cannot create the folder");
  const QDir dir(out);
  for (const auto& [suffix, format] :
       {std::pair{"png", widgets::ImageFormat::Png}, std::pair{"pdf", widgets::ImageFormat::Pdf},
        std::pair{"svg", widgets::ImageFormat::Svg}})
    if (!plot.saveImage(dir.filePath(QString("steps_to_goal.") + suffix), format, 1000, 600, &error))
      return fail(error);
  if (!plot.saveCsv(dir.filePath("steps_to_goal.csv"), &error)) return fail(error);
  std::printf("wrote steps_to_goal.png/.pdf/.svg/.csv (%zu curve(s), window %d) to %s\n", figure.curves.size(), window,
              QDir(out).absolutePath().toLocal8Bit().constData());
  return 0;
}

}  // namespace dojo::app
