// robodojo sweep SWEEP.yaml [--storage URL] [--workers N] [--trials N] [--timeout S] [--out DIR]
//                [--status] [--dry-run]
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "app/cli/optuna_worker.h"
#include "core/base/atomic_file.h"
#include "core/train/json_text.h"
#include "core/train/sweep_file.h"

namespace dojo::app {
namespace {

class SweepCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand(
        "sweep", "Hyperparameter search on Optuna: trials of robodojo train over a search space of ParamSpec keys.");
    sub->add_option("sweep", m_sweepFile, "Sweep YAML (base config, space, objective, sampler, pruner, budget).")
        ->required();
    sub->add_option("--storage", m_storage,
                    "Optuna storage URL (default sqlite:///<sweep folder>/optuna.db; postgresql://user@host/db "
                    "for workers on several machines).");
    sub->add_option("--workers", m_workers, "Worker processes on this machine (default 1).");
    sub->add_option("--trials", m_trials, "Trial budget (COMPLETE + PRUNED trials), overriding the file's trials.");
    sub->add_option("--timeout", m_timeout, "Time budget in seconds for this invocation (0: none).");
    sub->add_option("--out", m_out, "Sweep folder (default sweeps/<name>); running again continues the sweep.");
    sub->add_flag("--status", m_status, "Print the trials, their states and the best so far, and exit.");
    sub->add_flag("--dry-run", m_dryRun, "Validate the sweep file and print the space without running anything.");
    return sub;
  }

  int run() override {
    // Flags, then the file, validated against the ParamSpecs before any process starts.
    const int workers = m_workers.empty() ? 1 : static_cast<int>(parseIntegerFlag(m_workers, "--workers", 1, 64));
    core::SweepFile file = core::readSweepFile(m_sweepFile, resourceDir());
    if (!m_trials.empty()) file.trials = static_cast<int>(parseIntegerFlag(m_trials, "--trials", 1, 100000));
    if (!m_timeout.empty()) file.timeout = static_cast<double>(parseIntegerFlag(m_timeout, "--timeout", 0, 31536000));
    const core::SweepPlan plan = core::planSweep(appCatalog(), file, presetDir());
    const std::filesystem::path sweepDir = std::filesystem::absolute(
        m_out.empty() ? std::filesystem::path("sweeps") / file.base.name : folderArgument(m_out));
    const std::string storage = m_storage.empty() ? defaultSqliteStorage(sweepDir) : m_storage;
    checkStorageUrl(storage);
    const std::string spec = specJson(plan, sweepDir, storage);

    if (m_dryRun) {
      printSpace(plan, sweepDir, storage, workers);
      return kExitOk;
    }
    if (m_status) {
      std::error_code error;
      if (storage.rfind("sqlite:///", 0) == 0 && !std::filesystem::exists(storage.substr(10), error))
        throw core::InputError({m_sweepFile, 0, 0, "--status"},
                               "no sweep database at " + storage.substr(10) + "; run the sweep first");
      return runOptunaWorkerOnce("status", spec);
    }

    requireOwnFolder(sweepDir, {"sweep.json", "optuna.db", "trials"}, "--out", "a sweep folder");
    // Schema and study once, before any worker (serialized across machines by the worker program).
    if (storage.rfind("sqlite:///", 0) == 0) std::filesystem::create_directories(sweepDir);
    if (const int code = runOptunaWorkerOnce("create", spec); code != kExitOk) return code;
    std::filesystem::create_directories(sweepDir / "trials");
    core::writeFileAtomically(sweepDir / "base_config.yaml", plan.baseConfig.toYaml());
    core::writeFileAtomically(sweepDir / "sweep.json", spec);
    core::writeFileAtomically(sweepDir / "sweep.yaml", core::readWholeFile(m_sweepFile));

    std::cout << "sweep " << file.base.name << ": " << plan.baseConfig.sceneId << " with "
              << plan.baseConfig.algorithmId << ", " << file.space.size() << " parameter(s), budget " << file.trials
              << " trial(s)" << (file.timeout > 0 ? ", " + core::formatNumber(file.timeout) + " s" : "") << ", "
              << workers << " worker(s), folder " << sweepDir.string() << std::endl;
    const int code = runOptunaWorkers(sweepDir / "sweep.json", workers);
    runOptunaWorkerOnce("status", spec);
    if (code >= 128) std::cout << "stopped: run the same command again to continue the sweep" << std::endl;
    return code;
  }

 private:
  // The worker's spec: the sweep plus the folder, storage, executable and base config.
  static std::string specJson(const core::SweepPlan& plan, const std::filesystem::path& sweepDir,
                              const std::string& storage) {
    const std::string baseText = plan.baseConfig.toYaml();
    const std::string extra = core::JsonObject()
                                  .string("kind", "sweep")
                                  .string("storage", storage)
                                  .string("sweep_dir", sweepDir.string())
                                  .string("base_config", (sweepDir / "base_config.yaml").string())
                                  .string("base_config_text", baseText)
                                  .string("robodojo", robodojoExecutable())
                                  .str();
    return core::sweepSpecJson(plan, extra.substr(1, extra.size() - 2));
  }

  static void printSpace(const core::SweepPlan& plan, const std::filesystem::path& sweepDir, const std::string& storage,
                         int workers) {
    const core::SweepFile& f = plan.file;
    std::cout << "sweep " << f.base.name << ": " << plan.baseConfig.sceneId << " with " << plan.baseConfig.algorithmId
              << ", " << plan.baseConfig.trainerConfig().steps << " steps per trial; "
              << (f.maximize ? "maximize " : "minimize ") << core::metricSourceName(f.objective.source) << " "
              << f.objective.column << "; sampler " << core::sweepSamplerName(f.sampler) << ", pruner "
              << core::sweepPrunerName(f.pruner) << "; budget " << f.trials << " trial(s); " << workers
              << " worker(s)\n  storage " << storage << "\n  folder " << sweepDir.string() << "\n";
    for (const auto& p : f.space) {
      std::cout << "  " << p.key << ": " << core::sweepParamTypeName(p.type);
      if (p.type == core::SweepParamType::Categorical) {
        for (std::size_t i = 0; i < p.choices.size(); ++i) std::cout << (i ? ", " : " {") << p.choices[i];
        std::cout << "}";
      } else {
        std::cout << " [" << core::sweepValueText(p, p.low) << ", " << core::sweepValueText(p, p.high) << "]"
                  << (p.log ? " log" : "");
        if (p.step > 0) std::cout << " step " << core::sweepValueText(p, p.step);
      }
      if (!p.whenKey.empty()) {
        std::cout << " when " << p.whenKey << " in {";
        for (std::size_t i = 0; i < p.whenValues.size(); ++i) std::cout << (i ? ", " : "") << p.whenValues[i];
        std::cout << "}";
      }
      std::cout << "\n";
    }
    std::cout << std::flush;
  }

  std::string m_sweepFile, m_storage, m_workers, m_trials, m_timeout, m_out;
  bool m_status = false;
  bool m_dryRun = false;
};

}  // namespace

std::unique_ptr<Command> makeSweepCommand() { return std::make_unique<SweepCommand>(); }

}  // namespace dojo::app
