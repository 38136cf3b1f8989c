#pragma once
// Crash-safe file writes: whole files atomically, logs line by line.

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace dojo::core {

/// Writes `bytes` to `path` atomically: temp file in the same folder, fsync, rename, fsync folder.
/// After a crash the path holds either the old or the new content, never a mix. Throws
/// std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// Reads a whole file; throws std::runtime_error naming the path when it cannot be read.
std::string readWholeFile(const std::filesystem::path& path);

/// An append-only text log (CSV, JSONL) written a whole line at a time and flushed after each line,
/// so a crash leaves at most one torn final line; `truncateTornTail` removes that line on resume.
class LineAppender {
 public:
  LineAppender() = default;
  /// Opens (creating if needed) `path` for appending.
  explicit LineAppender(const std::filesystem::path& path);
  ~LineAppender();
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  LineAppender(LineAppender&& other) noexcept;
  LineAppender& operator=(LineAppender&& other) noexcept;

  /// Appends one line (a '\n' is added) and flushes it to the OS.
  void appendLine(std::string_view line);
  /// Forces the file's data to disk (fsync); called at checkpoints.
  void sync();
  /// True when a file is open.
  bool isOpen() const { return m_file != nullptr; }
  /// The file's path.
  const std::filesystem::path& path() const { return m_path; }

 private:
  std::FILE* m_file = nullptr;
  std::filesystem::path m_path;
};

/// Removes a last line without its '\n' (a torn write) from a text file, if any; returns true if it did.
bool truncateTornTail(const std::filesystem::path& path);

/// Keeps the first `lines` complete lines of a text file (used to roll logs back to a checkpoint).
void truncateToLines(const std::filesystem::path& path, std::size_t lines);

}  // namespace dojo::core
