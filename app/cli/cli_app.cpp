#include "app/cli/cli_app.h"

#include <iostream>
#include <vector>

#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/base/input_error.h"

namespace dojo::app {
namespace {

// Runs a subcommand, turning every failure into its exit code and one line on stderr.
int runGuarded(Command& command) {
  try {
    return command.run();
  } catch (const core::InputError& e) {
    // Formatted again from its parts: what() ends at the first NUL a quoted value may hold.
    std::cerr << oneLine(core::InputError::format(e.where(), e.message())) << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "robodojo: internal error: " << oneLine(e.what()) << std::endl;
    return kExitInternal;
  } catch (...) {
    std::cerr << "robodojo: internal error" << std::endl;
    return kExitInternal;
  }
}

}  // namespace

int runCli(int argc, char** argv) {
  CLI::App app{"RoboDojo: reinforcement learning for robotics scenes (headless command line).", "robodojo"};
  app.require_subcommand(0, 1);
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(makeTrainCommand());
  commands.push_back(makeEvalCommand());
  commands.push_back(makeRolloutCommand());
  commands.push_back(makeExportCommand());
  commands.push_back(makeListCommand());
  commands.push_back(makeReplayCommand());
  commands.push_back(makeStudyCommand());
  commands.push_back(makeHeatmapCommand());
  commands.push_back(makeSweepCommand());
  commands.push_back(makeAutoencoderCommand());
  commands.push_back(makeUrdfCommand());
  std::vector<CLI::App*> subcommands;
  try {
    for (auto& command : commands) subcommands.push_back(command->declare(app));
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and friends exit 0 with their text; every other parse error is bad input.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "robodojo: " << oneLine(e.what()) << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "robodojo: internal error: " << oneLine(e.what()) << std::endl;
    return kExitInternal;
  }

  for (std::size_t i = 0; i < commands.size(); ++i)
    if (subcommands[i]->parsed()) return runGuarded(*commands[i]);
  // No subcommand: the studio will open here; for now, the help.
  std::cout << app.help();
  return kExitOk;
}

}  // namespace dojo::app
