#pragma once
// RunLock: the marker a live process keeps in a run folder while it owns the run, so a browser can
// tell a running run from one whose process died (crash, kill) and that can be resumed.

#include <filesystem>

namespace dojo::core {

/// The lock file's name inside a run folder. Its text is "<pid>\n<host name>\n".
inline constexpr const char* kRunLockFileName = "run.lock";

/// Writes <runDir>/run.lock naming this process on construction and removes it on destruction.
/// A crash leaves the file behind; isRunLockHeld() then sees that its process is gone.
class RunLock {
 public:
  /// Writes the lock file (atomically); throws std::runtime_error naming it when it cannot.
  explicit RunLock(const std::filesystem::path& runDir);
  /// Removes the lock file (errors are ignored).
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  /// The lock file's path.
  const std::filesystem::path& path() const { return m_path; }

 private:
  std::filesystem::path m_path;
};

/// True when <runDir>/run.lock exists and names a process of this host that is still alive
/// (a lock from another host counts as held, since it cannot be checked).
bool isRunLockHeld(const std::filesystem::path& runDir);

}  // namespace dojo::core
