#include "core/train/run_lock.h"

#include <fstream>
#include <string>
#include <system_error>

#include <signal.h>
#include <unistd.h>
#include <cerrno>

#include "core/base/atomic_file.h"

namespace dojo::core {
namespace {

// This machine's host name ("" when unknown).
std::string hostName() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return {};
  return buffer;
}

}  // namespace

RunLock::RunLock(const std::filesystem::path& runDir) : m_path(runDir / kRunLockFileName) {
  writeFileAtomically(m_path, std::to_string(static_cast<long long>(getpid())) + "\n" + hostName() + "\n");
}

RunLock::~RunLock() {
  std::error_code error;
  std::filesystem::remove(m_path, error);
}

bool isRunLockHeld(const std::filesystem::path& runDir) {
  // No file or an unparsable one: nobody holds the run.
  std::ifstream in(runDir / kRunLockFileName);
  long long pid = 0;
  std::string host;
  if (!(in >> pid) || pid <= 0) return false;
  in >> host;
  // A lock from another machine cannot be checked; assume its owner is alive.
  if (!host.empty() && host != hostName()) return true;
  // Signal 0 only checks that the process exists (EPERM: it exists but belongs to someone else).
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace dojo::core
