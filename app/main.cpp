// robodojo: the studio when no subcommand is given (or `robodojo studio`), else the headless
// command line (train, eval, rollout, list, export, replay, study); `plots` uses the studio's export.
#include <string_view>

#include "app/cli/cli_app.h"
#include "app/cli/replay_command.h"
#ifdef DOJO_HAS_STUDIO
#include "app/studio/plot_export_main.h"
#include "app/studio/replay_window.h"
#include "app/studio/studio_main.h"
#endif

int main(int argc, char** argv) {
#ifdef DOJO_HAS_STUDIO
  // No subcommand, or only studio options: open the window.
  if (argc == 1 || std::string_view(argv[1]).starts_with("--workspace")) return dojo::app::runStudio(argc, argv);
  if (std::string_view(argv[1]) == "studio") return dojo::app::runStudio(argc - 1, argv + 1);
  // `robodojo plots RUN_DIR... --out DIR` exports the studio's plots of finished runs.
  if (std::string_view(argv[1]) == "plots") return dojo::app::runPlotExport(argc, argv);
  // `robodojo replay FILE` opens the player window.
  dojo::app::setReplayWindowOpener(
      [argc, argv](const std::string& path) { return dojo::app::runReplayWindow(path, argc, argv); });
#endif
  return dojo::app::runCli(argc, argv);
}
