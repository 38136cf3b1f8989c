// robodojo study STUDY.yaml [--jobs N] [--out DIR] [--dry-run] [--aggregate-only] [--storage URL [--workers N]]
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "app/cli/optuna_worker.h"
#include "core/base/atomic_file.h"
#include "core/train/json_text.h"
#include "core/train/study.h"
#include "core/train/study_aggregate.h"

namespace dojo::app {
namespace {

// The signal that asked the study to stop (0: none); set by the handler, read by the main thread.
std::atomic<int> g_studyStopSignal{0};

void onStudyStopSignal(int signal) { g_studyStopSignal.store(signal); }

// SIGINT and SIGTERM: the first one asks for a clean stop, a second one kills as usual.
void installStudyStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStudyStopSignal;
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// Blocks (or unblocks) the stop signals in the calling thread; threads started meanwhile inherit it.
void blockStudyStopSignals(bool block) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(block ? SIG_BLOCK : SIG_UNBLOCK, &set, nullptr);
}

std::string seconds1(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f s", seconds);
  return buffer;
}

class StudyCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand(
        "study", "Run a study: a grid of cells (scene, algorithm, parameter variants) x seeds, then aggregate.");
    sub->add_option("study", m_studyFile, "Study YAML (base config, axes of named variants, seeds, metrics).")
        ->required();
    sub->add_option("--jobs", m_jobs,
                    "Runs in parallel (default: the study's jobs, else the machine's hardware threads).");
    sub->add_option("--out", m_out, "Study folder (default studies/<name>); re-running with the same folder resumes.");
    sub->add_flag("--dry-run", m_dryRun, "Validate the study and print its grid without running anything.");
    sub->add_flag("--aggregate-only", m_aggregateOnly,
                  "Only rewrite aggregate.csv/md and curves/ from the finished runs.");
    sub->add_option("--storage", m_storage,
                    "Distribute the runs over workers on several machines through this Optuna storage "
                    "(postgresql://user@host/db; the study folder must be shared).");
    sub->add_option("--workers", m_workers, "With --storage: worker processes on this machine (default 1).");
    return sub;
  }

  int run() override {
    // Read and validate everything before anything runs.
    const int jobsFlag = m_jobs.empty() ? 0 : static_cast<int>(parseIntegerFlag(m_jobs, "--jobs", 1, 1024));
    const core::StudyFile file = core::readStudyFile(m_studyFile, resourceDir());
    core::StudyPlanOptions options;
    options.presetDir = presetDir();
    options.buildCheck = !m_aggregateOnly;
    const core::StudyPlan plan = core::planStudy(appCatalog(), file, options);
    const std::filesystem::path studyDir =
        m_out.empty() ? std::filesystem::path("studies") / file.name : folderArgument(m_out);
    const int jobs = jobsFlag > 0 ? jobsFlag : file.jobs;

    if (m_dryRun) {
      printGrid(plan, studyDir, jobs);
      return kExitOk;
    }
    if (m_aggregateOnly) {
      std::error_code error;
      if (!std::filesystem::is_directory(studyDir / "runs", error))
        throw core::InputError({studyDir.string(), 0, 0, "--aggregate-only"},
                               "no study folder with runs/ here; run the study first");
      return printResults(plan, studyDir);
    }
    requireOwnFolder(studyDir, {"runs", "configs"}, "--out", "a study folder");
    if (!m_storage.empty()) {
      const int workers = m_workers.empty() ? 1 : static_cast<int>(parseIntegerFlag(m_workers, "--workers", 1, 64));
      return runDistributed(plan, std::filesystem::absolute(studyDir), m_storage, workers);
    }
    if (!m_workers.empty())
      throw core::InputError({"", 0, 0, "--workers"}, "needs --storage URL (use --jobs for a study on this machine)");
    return runStudy(plan, studyDir, jobs);
  }

 private:
  static void printGrid(const core::StudyPlan& plan, const std::filesystem::path& studyDir, int jobs) {
    const core::StudyFile& f = plan.file;
    std::cout << "study " << f.name << ": " << plan.cells.size() << " cell(s) x " << f.seeds.size()
              << " seed(s) = " << plan.runs.size() << " runs in " << studyDir.string() << " ("
              << (jobs > 0 ? std::to_string(jobs) + " jobs" : "jobs: hardware threads") << ")\n";
    for (const auto& cell : plan.cells) {
      const core::TrainerConfig trainer = cell.config.trainerConfig();
      std::cout << "  " << cell.name << ": scene " << cell.config.sceneId << ", algorithm " << cell.config.algorithmId
                << ", " << trainer.steps << " steps, " << trainer.nEnvs << " env(s)";
      for (std::size_t a = 0; a < f.axes.size(); ++a)
        std::cout << (a == 0 ? " [" : ", ") << f.axes[a].name << "=" << cell.levels[a];
      std::cout << (f.axes.empty() ? "" : "]") << "\n";
    }
    std::cout << "  seeds:";
    for (long long s : f.seeds) std::cout << " " << s;
    std::cout << "\n  metrics:";
    for (const auto& m : f.metrics)
      std::cout << " " << m.name << " (" << core::metricSourceName(m.source) << " " << m.column << ")";
    std::cout << std::endl;
  }

  static int printResults(const core::StudyPlan& plan, const std::filesystem::path& studyDir) {
    const core::StudyAggregate aggregate = core::writeStudyResults(plan, studyDir);
    std::cout << core::aggregateMarkdown(aggregate, "Study " + plan.file.name, "") << "wrote "
              << (studyDir / "aggregate.csv").string() << ", " << (studyDir / "aggregate.md").string() << " and "
              << (studyDir / "curves").string() << "/" << std::endl;
    return kExitOk;
  }

  static int runStudy(const core::StudyPlan& plan, const std::filesystem::path& studyDir, int jobs) {
    core::StudyRunner runner(appCatalog(), plan, studyDir, jobs);
    const core::StudyProgress before = runner.progress();
    std::cout << "study " << plan.file.name << ": " << before.total << " runs (" << before.finished
              << " finished already) on " << runner.jobs() << " job(s) in " << studyDir.string() << std::endl;

    // One line per run as it ends (the callback runs on worker threads, one at a time).
    runner.setRunCallback([](const core::StudyRunReport& r) {
      std::string line = "[" + std::to_string(r.done) + "/" + std::to_string(r.total) + "] " + r.cell + " seed " +
                         std::to_string(r.seed) + ": " + core::studyRunOutcomeName(r.outcome);
      if (r.outcome != core::StudyRunOutcome::Skipped) line += " after " + seconds1(r.wallTime);
      if (r.resumed) line += " (resumed from checkpoint)";
      if (r.outcome == core::StudyRunOutcome::Failed) line += ": " + oneLine(r.error);
      std::cout << line << std::endl;
    });

    // Workers must not take the stop signals: block them while they start, then take them here.
    g_studyStopSignal.store(0);
    installStudyStopHandlers();
    blockStudyStopSignals(true);
    runner.start();
    blockStudyStopSignals(false);
    bool stopSent = false;
    while (!runner.waitFor(std::chrono::milliseconds(100))) {
      if (g_studyStopSignal.load() != 0 && !stopSent) {
        std::cout << "stopping: running sessions checkpoint and end; run the study again to continue" << std::endl;
        runner.stop();
        stopSent = true;
      }
    }

    // Aggregate what has finished, then the exit code: failures, then a stop, then success.
    const core::StudyProgress after = runner.progress();
    printResults(plan, studyDir);
    if (after.failed > 0) {
      std::cerr << "robodojo study: " << after.failed << " run(s) failed; see their summary.json" << std::endl;
      return kExitInternal;
    }
    if (const int signal = g_studyStopSignal.load(); signal != 0 && after.finished < after.total) return 128 + signal;
    return kExitOk;
  }

  // The runs as Optuna trials enqueued once in `storage`; every worker (here and on other machines)
  // takes the next one and runs `robodojo train` on its stored config; then the same aggregate.
  static int runDistributed(const core::StudyPlan& plan, const std::filesystem::path& studyDir,
                            const std::string& storage, int workers) {
    checkStorageUrl(storage);
    { core::StudyRunner check(appCatalog(), plan, studyDir, 1); }  // existing run folders must match the plan
    std::string runs = "[";
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
      const auto config = std::filesystem::path("configs") / ("run_" + std::to_string(i) + ".yaml");
      runs += (i ? "," : "") + core::JsonObject()
                                   .string("folder", plan.runs[i].folder.string())
                                   .string("config", (studyDir / config).string())
                                   .string("config_text", plan.runConfig(plan.runs[i]).toYaml())
                                   .str();
    }
    const std::string spec = core::JsonObject()
                                 .string("kind", "study")
                                 .string("name", plan.file.name)
                                 .string("sweep_file", std::filesystem::absolute(plan.file.path).string())
                                 .string("storage", storage)
                                 .string("study_dir", studyDir.string())
                                 .string("robodojo", robodojoExecutable())
                                 .string("direction", "maximize")
                                 .integer("max_retries", 3)
                                 .raw("runs", runs + "]")
                                 .str();
    if (storage.rfind("sqlite:///", 0) == 0) std::filesystem::create_directories(studyDir);
    if (const int code = runOptunaWorkerOnce("create", spec); code != kExitOk) return code;

    // The folder as the local study makes it, plus each run's config for `robodojo train`.
    std::filesystem::create_directories(studyDir / "configs");
    std::filesystem::create_directories(studyDir / "runs");
    for (std::size_t i = 0; i < plan.runs.size(); ++i)
      core::writeFileAtomically(studyDir / "configs" / ("run_" + std::to_string(i) + ".yaml"),
                                plan.runConfig(plan.runs[i]).toYaml());
    std::error_code error;
    if (std::filesystem::is_regular_file(plan.file.path, error))
      core::writeFileAtomically(studyDir / "study.yaml", core::readWholeFile(plan.file.path));
    core::writeFileAtomically(studyDir / "study_spec.json", spec);
    std::cout << "study " << plan.file.name << ": " << plan.runs.size() << " runs through " << storage << " with "
              << workers << " worker(s) here, folder " << studyDir.string() << std::endl;

    const int code = runOptunaWorkers(studyDir / "study_spec.json", workers);
    int unfinished = 0;
    for (const auto& run : plan.runs) unfinished += core::runFinished(studyDir / run.folder) ? 0 : 1;
    if (unfinished == 0) printResults(plan, studyDir);
    if (code != kExitOk) return code;
    if (unfinished > 0) {
      std::cerr << "robodojo study: " << unfinished << " run(s) did not finish; see " << (studyDir / "logs").string()
                << std::endl;
      return kExitInternal;
    }
    return kExitOk;
  }

  std::string m_studyFile, m_jobs, m_out, m_storage, m_workers;
  bool m_dryRun = false;
  bool m_aggregateOnly = false;
};

}  // namespace

std::unique_ptr<Command> makeStudyCommand() { return std::make_unique<StudyCommand>(); }

}  // namespace dojo::app
