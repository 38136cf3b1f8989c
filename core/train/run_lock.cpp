// RunLock: run.lock as an flock(2)-held file naming its holder.
//
// 1. Taking: open (creating) run.lock, flock(LOCK_EX | LOCK_NB). Refused (EWOULDBLOCK) five times
//    20 ms apart: another open file holds it, so the run is live; the InputError names the pid and
//    host the file says.
// 2. Granted: the file may have been unlinked by an owner releasing it between our open and our
//    flock; when the path no longer names the inode we locked, start over on the new file.
// 3. A granted lock whose file already names a process is a stale lock (its owner died: the
//    kernel dropped its flock) and is taken over: the old holder is remembered for the message.
// 4. The file's text is rewritten in place ("<pid>\n<host>\n", fsync); on release the file is
//    unlinked before the descriptor (and with it the flock) is closed.
#include "core/train/run_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// This machine's host name ("" when unknown).
std::string hostName() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return {};
  return buffer;
}

// The holder in a lock file's text, or nothing.
std::optional<RunLockHolder> parseHolder(const std::string& text) {
  RunLockHolder holder;
  std::size_t end = 0;
  try {
    holder.pid = std::stoll(text, &end);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (holder.pid <= 0) return std::nullopt;
  const std::size_t start = text.find_first_not_of(" \t\r\n", end);
  if (start != std::string::npos) holder.host = text.substr(start, text.find_first_of(" \t\r\n", start) - start);
  return holder;
}

// The whole text behind an open descriptor, read from its start.
std::string readDescriptor(int fd) {
  std::string text;
  char buffer[512];
  off_t offset = 0;
  for (;;) {
    const ssize_t got = pread(fd, buffer, sizeof buffer, offset);
    if (got <= 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    offset += got;
  }
  return text;
}

std::runtime_error lockError(const std::filesystem::path& path, const char* what) {
  return std::runtime_error(path.string() + ": cannot " + what + " the run lock: " + std::strerror(errno));
}

}  // namespace

std::string RunLockHolder::describe() const {
  return "process " + std::to_string(pid) + " on host " + (host.empty() ? std::string("(unknown)") : host);
}

std::optional<RunLockHolder> readRunLock(const std::filesystem::path& runDir) {
  std::ifstream in(runDir / kRunLockFileName);
  if (!in) return std::nullopt;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseHolder(text);
}

RunLock::RunLock(const std::filesystem::path& runDir) : m_path(runDir / kRunLockFileName) {
  // Open and lock until the locked file is the one the path names (a few rounds at most); a lock
  // refused a few times in a row, 20 ms apart, is held (isRunLockHeld's probe holds it only briefly).
  int refusals = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(m_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw lockError(m_path, "create");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::optional<RunLockHolder> holder = parseHolder(readDescriptor(fd));
      ::close(fd);
      if (error == EWOULDBLOCK && ++refusals < 5) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      if (error != EWOULDBLOCK) {
        errno = error;
        throw lockError(m_path, "take");
      }
      throw InputError(
          {m_path.string(), 0, 0, "run.lock"},
          "the run is in use by " +
              (holder ? holder->describe() : std::string("another process (it has not named itself yet)")) +
              "; stop it first, or fork the run to train a copy");
    }
    struct stat locked {};
    struct stat named {};
    if (::fstat(fd, &locked) != 0 || ::stat(m_path.c_str(), &named) != 0 || locked.st_ino != named.st_ino ||
        locked.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }

    // Ours: a holder the file still names is a dead owner's stale lock, taken over.
    m_takenOver = parseHolder(readDescriptor(fd));
    const std::string text = std::to_string(static_cast<long long>(getpid())) + "\n" + hostName() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()) ||
        ::fsync(fd) != 0) {
      const int error = errno;
      ::unlink(m_path.c_str());
      ::close(fd);
      errno = error;
      throw lockError(m_path, "write");
    }
    m_fd = fd;
    return;
  }
  throw std::runtime_error(m_path.string() + ": the run lock keeps being replaced; is another process looping on it?");
}

RunLock::~RunLock() {
  // Unlink first, so a process that opened the file meanwhile sees it is gone once it gets the lock.
  ::unlink(m_path.c_str());
  if (m_fd >= 0) ::close(m_fd);
}

bool isRunLockHeld(const std::filesystem::path& runDir) {
  // The flock, when the file exists: held means a live process has it.
  const std::filesystem::path path = runDir / kRunLockFileName;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  const std::optional<RunLockHolder> holder = parseHolder(readDescriptor(fd));
  ::close(fd);
  if (locked) return true;
  // No flock (a dead owner's file, or a writer that did not flock): judge by the named process.
  if (!holder) return false;
  if (!holder->host.empty() && holder->host != hostName()) return true;
  return kill(static_cast<pid_t>(holder->pid), 0) == 0 || errno == EPERM;
}

}  // namespace dojo::core
