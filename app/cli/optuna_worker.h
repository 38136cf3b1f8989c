#pragma once
// The Optuna side of `robodojo sweep` and `robodojo study --storage`: where the worker program
// (scripts/sweep_worker.py) and Debian's Python live, and running it as child processes.

#include <filesystem>
#include <string>
#include <vector>

namespace dojo::app {

/// The worker program: $ROBODOJO_SWEEP_WORKER, else <project>/scripts/sweep_worker.py next to resources/.
std::filesystem::path optunaWorkerScript();
/// The Python that has python3-optuna: $ROBODOJO_PYTHON, else /usr/bin/python3 (not a pyenv shim).
std::string optunaPython();
/// This robodojo executable's absolute path, for the workers to run `robodojo train`.
std::string robodojoExecutable();
/// The default storage of a sweep folder: sqlite:///<absolute folder>/optuna.db.
std::string defaultSqliteStorage(const std::filesystem::path& folder);
/// Checks the storage URL's form (sqlite:///FILE or postgresql://...); throws InputError naming --storage.
void checkStorageUrl(const std::string& url);

/// Writes `specJson` to a temporary file, runs `worker COMMAND SPEC extra...` and waits; returns its
/// exit code (128 + signal when a signal ended it). The temporary file is removed afterwards.
int runOptunaWorkerOnce(const std::string& command, const std::string& specJson,
                        const std::vector<std::string>& extra = {});

/// Starts `count` workers (`work SPEC --worker k`) and waits for all, passing SIGINT and SIGTERM on
/// to them (each stops its trial, which checkpoints and is queued again). Returns the worst exit
/// code: 0 when every worker ended well.
int runOptunaWorkers(const std::filesystem::path& specFile, int count);

}  // namespace dojo::app
