// Child processes for the Optuna worker program: fork + exec, signals passed on, exit codes kept.
#include "app/cli/optuna_worker.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "app/cli/cli_support.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"

namespace dojo::app {
namespace {

// The stop signal received while workers run (0: none); set by the handler.
std::atomic<int> g_workerStopSignal{0};

void onWorkerStopSignal(int signal) { g_workerStopSignal.store(signal); }

// Starts `args` as a child process; returns its pid (throws when the system refuses).
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a worker: ") + std::strerror(errno));
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "robodojo: cannot run %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  return pid;
}

// The exit code of a waited-for child: its code, or 128 + the signal that ended it.
int exitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

// The worker program and interpreter must exist; a missing one is a setup mistake worth naming.
std::vector<std::string> workerCommand(const std::string& command, const std::string& spec) {
  const std::string python = optunaPython();
  const std::filesystem::path script = optunaWorkerScript();
  std::error_code error;
  if (!std::filesystem::exists(python, error))
    throw core::InputError({"", 0, 0, "ROBODOJO_PYTHON"},
                           "no Python at " + python + "; install python3-optuna (scripts/install-deps.sh)");
  if (!std::filesystem::exists(script, error))
    throw core::InputError({"", 0, 0, "ROBODOJO_SWEEP_WORKER"}, "no worker program at " + script.string());
  return {python, script.string(), command, spec};
}

}  // namespace

std::filesystem::path optunaWorkerScript() {
  if (const char* path = std::getenv("ROBODOJO_SWEEP_WORKER"); path && *path) return path;
  return resourceDir().parent_path() / "scripts" / "sweep_worker.py";
}

std::string optunaPython() {
  if (const char* path = std::getenv("ROBODOJO_PYTHON"); path && *path) return path;
  return "/usr/bin/python3";
}

std::string robodojoExecutable() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the robodojo executable: " + error.message());
  return self.string();
}

std::string defaultSqliteStorage(const std::filesystem::path& folder) {
  return "sqlite:///" + std::filesystem::absolute(folder / "optuna.db").lexically_normal().string();
}

void checkStorageUrl(const std::string& url) {
  const bool ok = url.rfind("sqlite:///", 0) == 0 || url.rfind("postgresql://", 0) == 0 ||
                  url.rfind("postgresql+psycopg2://", 0) == 0;
  if (!ok)
    throw core::InputError(
        {"", 0, 0, "--storage"},
        "unsupported URL '" + url + "'; expected sqlite:///FILE or postgresql://user@host[:port]/database");
}

int runOptunaWorkerOnce(const std::string& command, const std::string& specJson,
                        const std::vector<std::string>& extra) {
  // The spec in a private temporary file, removed whatever happens.
  char name[] = "/tmp/robodojo-spec-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) throw std::runtime_error(std::string("cannot create a temporary file: ") + std::strerror(errno));
  ::close(fd);
  struct Remove {
    const char* path;
    ~Remove() { ::unlink(path); }
  } remove{name};
  core::writeFileAtomically(name, specJson);
  std::vector<std::string> args = workerCommand(command, name);
  args.insert(args.end(), extra.begin(), extra.end());
  int status = 0;
  const pid_t pid = spawn(args);
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return exitCodeOf(status);
}

int runOptunaWorkers(const std::filesystem::path& specFile, int count) {
  // Start them all, then wait; a stop signal is passed on once to every worker still running.
  std::vector<pid_t> pids;
  for (int k = 0; k < count; ++k) {
    std::vector<std::string> args = workerCommand("work", specFile.string());
    args.insert(args.end(), {"--worker", std::to_string(k)});
    pids.push_back(spawn(args));
  }
  g_workerStopSignal.store(0);
  struct sigaction action {
  }, oldInt{}, oldTerm{};
  action.sa_handler = onWorkerStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &oldInt);
  sigaction(SIGTERM, &action, &oldTerm);

  int worst = 0;
  bool forwarded = false;
  std::size_t running = pids.size();
  std::vector<bool> done(pids.size(), false);
  while (running > 0) {
    if (const int signal = g_workerStopSignal.load(); signal != 0 && !forwarded) {
      for (std::size_t i = 0; i < pids.size(); ++i)
        if (!done[i]) ::kill(pids[i], signal);
      forwarded = true;
    }
    for (std::size_t i = 0; i < pids.size(); ++i) {
      int status = 0;
      if (done[i] || ::waitpid(pids[i], &status, WNOHANG) != pids[i]) continue;
      done[i] = true;
      --running;
      worst = std::max(worst, exitCodeOf(status));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  sigaction(SIGINT, &oldInt, nullptr);
  sigaction(SIGTERM, &oldTerm, nullptr);
  if (const int signal = g_workerStopSignal.load(); signal != 0) return 128 + signal;
  return worst;
}

}  // namespace dojo::app
