#pragma once
// Runs the real robodojo binary in a scratch folder for the CLI's end-to-end tests.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace dojo::cli_test {

/// How a finished process ended and what it printed.
struct ProcessResult {
  /// Exit code, or -1 when it was killed by a signal.
  int exitCode = -1;
  /// The signal that killed it, or 0.
  int signal = 0;
  std::string out;
  std::string err;
};

/// A started robodojo process writing its stdout/stderr to files in `cwd`.
class RobodojoProcess {
 public:
  /// Starts DOJO_ROBODOJO_BIN with `args` in `cwd`; `stdinFile` (optional) becomes its stdin.
  RobodojoProcess(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                  const std::filesystem::path& stdinFile = {});
  ~RobodojoProcess();
  /// Sends a signal.
  void kill(int signal) const;
  /// Waits for the end (at most `seconds`, then kills it) and collects its output.
  ProcessResult wait(int seconds = 60);
  /// The process id.
  pid_t pid() const { return m_pid; }

 private:
  pid_t m_pid = -1;
  std::filesystem::path m_out, m_err;
  bool m_done = false;
};

/// Runs robodojo to completion.
ProcessResult runRobodojo(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                          const std::filesystem::path& stdinFile = {});

/// A fresh scratch folder removed at scope exit.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

 private:
  std::filesystem::path m_path;
};

/// Whole file as text ("" when missing).
std::string readText(const std::filesystem::path& path);
/// Writes text to a file.
void writeText(const std::filesystem::path& path, const std::string& text);
/// The lines of a text file.
std::vector<std::string> readLines(const std::filesystem::path& path);
/// Whether this robodojo has the studio and with it the `plots` subcommand (a build without the
/// GUI answers `plots --help` with its general help, which names no `robodojo plots` usage).
bool robodojoHasPlotsCommand();

}  // namespace dojo::cli_test
