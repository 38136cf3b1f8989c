#pragma once
// RunLock: the lock a live process holds on a run folder while it owns the run, so a second
// trainer or studio is refused and a browser can tell a running run from one whose process died.

#include <filesystem>
#include <optional>
#include <string>

namespace dojo::core {

/// The lock file's name inside a run folder. Its text is "<pid>\n<host name>\n".
inline constexpr const char* kRunLockFileName = "run.lock";

/// Who a lock file names.
struct RunLockHolder {
  /// Process id (> 0).
  long long pid = 0;
  /// Host name ("" when the writer did not know it).
  std::string host;
  /// "process <pid> on host <host>".
  std::string describe() const;
};

/// The holder <runDir>/run.lock names, or nothing when the file is missing or unreadable.
std::optional<RunLockHolder> readRunLock(const std::filesystem::path& runDir);

/// Owns a run folder: holds an exclusive flock(2) on <runDir>/run.lock for its lifetime and keeps
/// this process's pid and host in it. The kernel drops the flock when the process dies (also on
/// kill -9), so a lock file left behind is recognized as stale and taken over.
class RunLock {
 public:
  /// Takes the run. Throws InputError (file run.lock, key "run.lock") naming the holder's pid and
  /// host when a live process holds it; std::runtime_error naming the file when it cannot be written.
  explicit RunLock(const std::filesystem::path& runDir);
  /// Removes the lock file and releases the lock (errors are ignored).
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  /// The lock file's path.
  const std::filesystem::path& path() const { return m_path; }
  /// The holder a stale lock file named when this lock took it over (its process was gone).
  const std::optional<RunLockHolder>& takenOver() const { return m_takenOver; }

 private:
  std::filesystem::path m_path;
  int m_fd = -1;
  std::optional<RunLockHolder> m_takenOver;
};

/// True when a live process holds <runDir>/run.lock: its flock is held, or (a lock without one) it
/// names a live process of this host or a process of another host, which cannot be checked.
bool isRunLockHeld(const std::filesystem::path& runDir);

}  // namespace dojo::core
