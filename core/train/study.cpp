// StudyRunner: the study's runs on a pool of worker threads.
//
// 1. Each worker takes the next run in plan order and drives one Session for it, waiting on the
//    session's own worker; a Session steps its env and learners on one thread, so every run's
//    logs depend only on its config and seed, whatever the number of jobs.
// 2. A run folder whose summary.json says "finished" is skipped; one with checkpoints is resumed
//    from the newest one that loads (Session::resumeRun); anything else (a run killed before its
//    first checkpoint) is removed and started again.
// 3. stop() passes a clean stop to every running session (each writes a final checkpoint) and no
//    new run starts; study.json is rewritten atomically whenever a run starts or ends.
#include "core/train/study.h"

#include <algorithm>

#include "core/base/atomic_file.h"
#include "core/train/json_text.h"
#include "core/train/session.h"
#include "core/train/study_aggregate.h"

namespace dojo::core {

const char* studyRunOutcomeName(StudyRunOutcome outcome) {
  switch (outcome) {
    case StudyRunOutcome::Finished:
      return "finished";
    case StudyRunOutcome::Skipped:
      return "skipped";
    case StudyRunOutcome::Interrupted:
      return "interrupted";
    case StudyRunOutcome::Failed:
      return "failed";
  }
  return "?";
}

StudyRunner::StudyRunner(const Catalog& catalog, StudyPlan plan, std::filesystem::path studyDir, int jobs)
    : m_catalog(catalog), m_plan(std::move(plan)), m_studyDir(std::move(studyDir)) {
  // Worker count: as asked, else the hardware's, never more than there are runs.
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  m_jobs = std::clamp(jobs > 0 ? jobs : hardware, 1, std::max(1, static_cast<int>(m_plan.runs.size())));

  // Existing run folders must belong to this plan: the same config once resolved again, so a key
  // added to the program since (at its default) or a new key order does not orphan finished runs.
  m_progress.total = static_cast<int>(m_plan.runs.size());
  for (const auto& run : m_plan.runs) {
    const auto dir = m_studyDir / run.folder;
    const auto configPath = dir / "config.yaml";
    std::error_code error;
    if (std::filesystem::exists(configPath, error)) {
      std::string existing;
      try {
        existing = resolveRunConfig(m_catalog, {.file = configPath}).toYaml();
      } catch (const std::exception&) {
      }
      if (existing != m_plan.runConfig(run).toYaml())
        throw InputError({configPath.string()},
                         "this run was made with a different config than the study file now gives; "
                         "delete its folder or write the study to another --out folder");
    }
    const bool finished = runFinished(dir);
    m_status.push_back(finished ? "finished" : std::filesystem::exists(dir, error) ? "interrupted" : "pending");
    m_wallTimes.push_back(0.0);
    if (finished) ++m_progress.finished;
  }
}

StudyRunner::~StudyRunner() {
  stop();
  for (auto& worker : m_workers)
    if (worker.joinable()) worker.join();
}

void StudyRunner::start() {
  // The study folder with a copy of the study file and the first progress file.
  std::filesystem::create_directories(m_studyDir / "runs");
  std::error_code error;
  if (std::filesystem::is_regular_file(m_plan.file.path, error))
    writeFileAtomically(m_studyDir / "study.yaml", readWholeFile(m_plan.file.path));
  std::lock_guard lock(m_mutex);
  if (m_started) return;
  m_started = true;
  m_progress.finished = 0;
  writeStudyJson();
  m_activeWorkers = m_jobs;
  for (int j = 0; j < m_jobs; ++j) m_workers.emplace_back([this] { workerMain(); });
}

void StudyRunner::stop() { m_stop.store(true); }

bool StudyRunner::waitFor(std::chrono::milliseconds timeout) {
  std::unique_lock lock(m_mutex);
  return m_doneSignal.wait_for(lock, timeout, [this] { return m_started && m_activeWorkers == 0; });
}

void StudyRunner::wait() {
  std::unique_lock lock(m_mutex);
  m_doneSignal.wait(lock, [this] { return !m_started || m_activeWorkers == 0; });
}

StudyProgress StudyRunner::progress() const {
  std::lock_guard lock(m_mutex);
  return m_progress;
}

void StudyRunner::workerMain() {
  for (;;) {
    // Take the next run, unless stopping or done.
    int index = -1;
    {
      std::lock_guard lock(m_mutex);
      if (m_next < m_plan.runs.size()) index = static_cast<int>(m_next++);
      if (index >= 0 && m_stop.load() && m_status[static_cast<std::size_t>(index)] != "finished") {
        // Runs not started because of a stop count as interrupted; finished ones are still reported below.
        ++m_progress.interrupted;
        continue;
      }
      if (index >= 0 && m_status[static_cast<std::size_t>(index)] != "finished") {
        m_status[static_cast<std::size_t>(index)] = "running";
        writeStudyJson();
      }
    }
    if (index < 0) break;

    // Run it (outside the lock), then record and report the outcome.
    StudyRunReport report = runOne(index);
    std::lock_guard lock(m_mutex);
    auto& status = m_status[static_cast<std::size_t>(index)];
    switch (report.outcome) {
      case StudyRunOutcome::Finished:
      case StudyRunOutcome::Skipped:
        status = "finished";
        ++m_progress.finished;
        break;
      case StudyRunOutcome::Interrupted:
        status = "interrupted";
        ++m_progress.interrupted;
        break;
      case StudyRunOutcome::Failed:
        status = "failed";
        ++m_progress.failed;
        break;
    }
    m_wallTimes[static_cast<std::size_t>(index)] = report.wallTime;
    report.done = m_progress.finished;
    report.total = m_progress.total;
    try {
      writeStudyJson();
    } catch (const std::exception& e) {
      if (report.error.empty()) report.error = e.what();
    }
    if (m_callback) m_callback(report);
  }
  std::lock_guard lock(m_mutex);
  --m_activeWorkers;
  m_doneSignal.notify_all();
}

StudyRunReport StudyRunner::runOne(int index) {
  const StudyRun& run = m_plan.runs[static_cast<std::size_t>(index)];
  StudyRunReport report;
  report.run = index;
  report.cell = m_plan.cells[static_cast<std::size_t>(run.cell)].name;
  report.seed = run.seed;
  report.folder = m_studyDir / run.folder;
  const auto& dir = report.folder;

  // Finished earlier: nothing to do.
  if (runFinished(dir)) {
    report.outcome = StudyRunOutcome::Skipped;
    if (const auto wall = readRunMetric(dir, {"wall_time", MetricSource::Summary, "wall_time"}))
      report.wallTime = *wall;
    return report;
  }

  try {
    // Continue from a checkpoint when there is one that loads, else start (again) from scratch.
    std::unique_ptr<Session> session;
    std::error_code error;
    if (std::filesystem::is_directory(dir / "checkpoints", error) && !RunDirectory(dir).stepCheckpoints().empty()) {
      try {
        session = Session::resumeRun(m_catalog, dir);
        report.resumed = true;
      } catch (const InputError&) {
        session.reset();
      }
    }
    if (!session) {
      std::filesystem::remove_all(dir, error);
      std::filesystem::create_directories(dir.parent_path());
      session = std::make_unique<Session>(m_catalog, m_plan.runConfig(run), dir);
    }

    // Train, passing a stop on to the session.
    session->start();
    bool stopSent = false;
    while (!session->waitFor(std::chrono::milliseconds(50))) {
      if (m_stop.load() && !stopSent) {
        session->stop();
        stopSent = true;
      }
    }
    const SessionState state = session->state();
    report.wallTime = state.wallTime;
    report.outcome = state.status == RunStatus::Finished      ? StudyRunOutcome::Finished
                     : state.status == RunStatus::Interrupted ? StudyRunOutcome::Interrupted
                                                              : StudyRunOutcome::Failed;
    report.error = state.error;
  } catch (const std::exception& e) {
    report.outcome = StudyRunOutcome::Failed;
    report.error = e.what();
  }
  return report;
}

void StudyRunner::writeStudyJson() {
  // Called with m_mutex held.
  std::string runs = "[";
  for (std::size_t i = 0; i < m_plan.runs.size(); ++i) {
    const StudyRun& run = m_plan.runs[i];
    JsonObject o;
    o.string("cell", m_plan.cells[static_cast<std::size_t>(run.cell)].name).integer("seed", run.seed);
    o.string("folder", run.folder.generic_string()).string("status", m_status[i]).number("wall_time", m_wallTimes[i]);
    runs += (i == 0 ? "" : ",") + o.str();
  }
  runs += "]";
  std::string cells = "[";
  for (std::size_t c = 0; c < m_plan.cells.size(); ++c) {
    JsonObject levels;
    for (std::size_t a = 0; a < m_plan.file.axes.size(); ++a)
      levels.string(m_plan.file.axes[a].name, m_plan.cells[c].levels[a]);
    JsonObject o;
    o.string("name", m_plan.cells[c].name).string("scene", m_plan.cells[c].config.sceneId);
    o.string("algorithm", m_plan.cells[c].config.algorithmId).raw("levels", levels.str());
    cells += (c == 0 ? "" : ",") + o.str();
  }
  cells += "]";
  int finished = 0, failed = 0;
  for (const auto& s : m_status) {
    finished += s == "finished";
    failed += s == "failed";
  }
  std::error_code error;
  JsonObject root;
  root.string("name", m_plan.file.name)
      .string("study_file", std::filesystem::absolute(m_plan.file.path, error).string())
      .integer("jobs", m_jobs);
  root.integer("total", static_cast<long long>(m_plan.runs.size()))
      .integer("finished", finished)
      .integer("failed", failed);
  root.raw("cells", cells).raw("runs", runs);
  writeFileAtomically(m_studyDir / "study.json", root.str() + "\n");
}

}  // namespace dojo::core
