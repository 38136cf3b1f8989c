#include "process_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace dojo::cli_test {
namespace {
int g_counter = 0;
}

RobodojoProcess::RobodojoProcess(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                                 const std::filesystem::path& stdinFile) {
  // Output files are unique per process so several may run in one folder.
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(++g_counter);
  m_out = cwd / (".stdout_" + tag);
  m_err = cwd / (".stderr_" + tag);
  std::vector<std::string> argv = {DOJO_ROBODOJO_BIN};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> pointers;
  for (auto& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);

  m_pid = ::fork();
  if (m_pid < 0) throw std::runtime_error("fork failed");
  if (m_pid == 0) {
    // Child: folder, redirections, then the binary.
    if (::chdir(cwd.c_str()) != 0) ::_exit(120);
    const int in = ::open(stdinFile.empty() ? "/dev/null" : stdinFile.c_str(), O_RDONLY);
    const int out = ::open(m_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(m_err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(121);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execv(pointers[0], pointers.data());
    ::_exit(122);
  }
}

RobodojoProcess::~RobodojoProcess() {
  if (!m_done && m_pid > 0) {
    ::kill(m_pid, SIGKILL);
    ::waitpid(m_pid, nullptr, 0);
  }
}

void RobodojoProcess::kill(int signal) const { ::kill(m_pid, signal); }

ProcessResult RobodojoProcess::wait(int seconds) {
  // Poll so a hung process cannot hang the test run.
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (::waitpid(m_pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(m_pid, SIGKILL);
      ::waitpid(m_pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  m_done = true;
  ProcessResult result;
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.out = readText(m_out);
  result.err = readText(m_err);
  std::filesystem::remove(m_out);
  std::filesystem::remove(m_err);
  return result;
}

ProcessResult runRobodojo(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                          const std::filesystem::path& stdinFile) {
  RobodojoProcess process(args, cwd, stdinFile);
  return process.wait();
}

ScratchDir::ScratchDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "dojo_cli_test_XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  m_path = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code error;
  std::filesystem::remove_all(m_path, error);
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::vector<std::string> readLines(const std::filesystem::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool robodojoHasPlotsCommand() {
  const ProcessResult help = runRobodojo({"plots", "--help"}, std::filesystem::temp_directory_path());
  return help.exitCode == 0 && help.out.find("robodojo plots") != std::string::npos;
}

}  // namespace dojo::cli_test
