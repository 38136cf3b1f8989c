#include "app/studio/plot_export_main.h"

#include <cstdio>
#include <string>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <QTemporaryDir>

#include "app/studio/main_window.h"
#include "app/studio/study_steps_to_goal_export.h"
#include "core/base/folder_path.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_settings.h"

namespace dojo::app {
namespace {

constexpr const char* kUsage =
    "usage: robodojo plots RUN_DIR... --out DIR [--smoothing W]\n"
    "       robodojo plots --steps-to-goal STUDY_DIR|RUN_DIR... --out DIR [--window N] [--cells A,B]\n"
    "  W: the EMA weight of the smoothed traces, 0 (raw) to 0.999 (default: the studio's 0.6)\n"
    "  --steps-to-goal: the maze figure (steps per goal reach, running median over N reaches,\n"
    "    default 100, median over seeds, task boundaries dashed) as steps_to_goal.png/.pdf/.svg/.csv;\n"
    "    a study folder gives one curve per maze cell (--cells picks some), a run folder one curve\n";

// One stderr line and the bad-input exit code.
int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 2;
}

}  // namespace

int runPlotExport(int argc, char** argv) {
  // Arguments after "plots": run folders and --out DIR.
  QStringList runs;
  QString out;
  double smoothing = -1.0;
  bool stepsToGoal = false;
  int reachWindow = 100;
  QStringList cells;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg == "--out") {
      if (i + 1 >= argc) return fail("--out: expected a folder");
      out = QString::fromLocal8Bit(argv[++i]);
    } else if (arg == "--smoothing") {
      if (i + 1 >= argc) return fail("--smoothing: expected a weight in [0, 0.999]");
      bool ok = false;
      smoothing = QString::fromLocal8Bit(argv[++i]).toDouble(&ok);
      if (!ok || !(smoothing >= 0.0 && smoothing <= widgets::kMaxSmoothing))
        return fail(std::string("--smoothing: '") + argv[i] + "' is not a weight in [0, 0.999]");
    } else if (arg == "--steps-to-goal") {
      stepsToGoal = true;
    } else if (arg == "--window") {
      bool ok = false;
      reachWindow = i + 1 < argc ? QString::fromLocal8Bit(argv[++i]).toInt(&ok) : 0;
      if (!ok || reachWindow < 1 || reachWindow > 100000)
        return fail("--window: expected a reach count in [1, 100000]");
    } else if (arg == "--cells") {
      if (i + 1 >= argc) return fail("--cells: expected cell names separated by commas");
      cells = QString::fromLocal8Bit(argv[++i]).split(',', Qt::SkipEmptyParts);
    } else if (arg.starts_with("--")) {
      return fail(arg + ": unknown option (robodojo plots RUN_DIR... --out DIR)");
    } else {
      // "RUN/" names the same run as "RUN" (QFileInfo would keep the slash and give no folder name).
      runs << QFileInfo(QString::fromLocal8Bit(core::folderPath(argv[i]).c_str())).absoluteFilePath();
    }
  }
  if (runs.isEmpty()) return fail("plots: expected at least one run folder");
  if (out.isEmpty()) return fail("--out: required (the folder the plots go to)");
  for (const QString& run : runs)
    if (!QFileInfo(run).isDir()) return fail(run.toStdString() + ": no such run folder");

  // Without a display the plots are drawn offscreen; nothing is shown either way.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  int qtArgc = 1;
  QApplication application(qtArgc, argv);
  if (stepsToGoal) return exportStepsToGoal(runs, cells, reachWindow, out);
  QTemporaryDir workspace;  // the window's own session never trains here
  MainWindow window(workspace.path());
  std::string problem;
  window.setMessageHook([&problem](const QString& title, const QString& text) {
    if (problem.empty()) problem = (title + ": " + text).simplified().toStdString();
  });
  window.resize(1280, 800);
  if (smoothing >= 0.0) {
    widgets::PlotSettings settings = window.plotPanel()->settings();
    settings.smoothing = smoothing;
    window.plotPanel()->setSettings(settings);
  }
  if (!window.openRunPlots(runs)) return fail(problem.empty() ? "plots: a run could not be loaded" : problem);
  if (!window.exportAllPlots(out)) return fail(problem.empty() ? out.toStdString() + ": export failed" : problem);
  std::printf("wrote the plots of %lld run(s) to %s\n", static_cast<long long>(runs.size()),
              QDir(out).absolutePath().toStdString().c_str());
  return 0;
}

}  // namespace dojo::app
