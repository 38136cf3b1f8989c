// robodojo heatmap RUN_DIR|CHECKPOINT [--visits N] [--seed N] --out FILE.csv
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/train/restored_run.h"
#include "scenes/maze/maze_run_value_map.h"

namespace dojo::app {
namespace {

class HeatmapCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand(
        "heatmap", "Write a maze learner's mean value estimate per cell (over random visits) as CSV.");
    sub->add_option("target", m_target, "A run folder (its newest valid checkpoint) or a .ckpt file.")->required();
    sub->add_option("--visits", m_visits, "Random visits (histories) per free cell.")
        ->default_val(32)
        ->check(CLI::Range(1, 100000));
    sub->add_option("--seed", m_seed, "Seed of the random visits.")->default_val(1);
    sub->add_option("--out", m_out, "CSV file to write (written atomically).")->required();
    return sub;
  }

  int run() override {
    // The run, then its value map (shared with the studio's maze editor), then one atomic write.
    const std::filesystem::path target = folderArgument(m_target);
    const core::RestoredRun run = core::restoreRun(appCatalog(), target);
    const scenes::MazeRunValueMap result =
        scenes::computeRunValueMap(run, target.string(), {.visits = m_visits, .seed = m_seed});
    try {
      core::writeFileAtomically(m_out, scenes::mazeValueMapCsv(result.maze, result.map));
    } catch (const std::runtime_error&) {
      throw core::InputError({m_out, 0, 0, "--out"}, "cannot write the heatmap file");
    }
    std::cout << "wrote the " << run.config.algorithmId << " value map (step " << run.checkpoint.steps << ", "
              << m_visits << " visits per cell) to " << m_out << std::endl;
    return kExitOk;
  }

 private:
  std::string m_target, m_out;
  int m_visits = 32;
  std::uint64_t m_seed = 1;
};

}  // namespace

std::unique_ptr<Command> makeHeatmapCommand() { return std::make_unique<HeatmapCommand>(); }

}  // namespace dojo::app
