#include "core/train/run_directory.h"

#include <algorithm>
#include <system_error>

#include "core/base/folder_path.h"
#include "core/base/input_error.h"

namespace dojo::core {
namespace {

std::size_t index(RunLog log) { return static_cast<std::size_t>(log); }

// Counts the '\n'-terminated lines of a file (0 when it does not exist).
std::uint64_t countLines(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::string content = readWholeFile(path);
  return static_cast<std::uint64_t>(std::count(content.begin(), content.end(), '\n'));
}

}  // namespace

RunDirectory::RunDirectory(const std::filesystem::path& root) : m_root(folderPath(root)) {}

void RunDirectory::requireFreshFolder(const std::filesystem::path& root, const std::string& flag) {
  std::error_code error;
  if (!std::filesystem::exists(root, error)) {
    // A new folder is made with its parents: the nearest one that exists must be a folder.
    for (auto up = root.parent_path(); !up.empty() && up != up.parent_path(); up = up.parent_path())
      if (std::filesystem::exists(up, error)) {
        if (!std::filesystem::is_directory(up, error))
          throw InputError({root.string(), 0, 0, flag}, "cannot be made: " + up.string() + " is a file, not a folder");
        break;
      }
    return;
  }
  if (!std::filesystem::is_directory(root, error))
    throw InputError({root.string(), 0, 0, flag}, "exists and is not a folder");
  if (!std::filesystem::is_empty(root, error))
    throw InputError({root.string(), 0, 0, flag},
                     "folder is not empty; choose another --out or continue it with --resume");
}

void RunDirectory::create(const std::array<std::string, kRunLogCount>& headers) {
  // Folders first, then each log with its header as line 1.
  std::filesystem::create_directories(checkpointsDir());
  for (std::size_t i = 0; i < m_logs.size(); ++i) {
    m_logs[i] = LineAppender(logPath(static_cast<RunLog>(i)));
    m_lines[i] = 0;
    if (!headers[i].empty()) {
      m_logs[i].appendLine(headers[i]);
      m_lines[i] = 1;
    }
  }
}

void RunDirectory::reopen(const LogLineCounts& counts) {
  // Roll back to the recorded lines, drop a torn tail if the file was shorter, then count what is left.
  std::filesystem::create_directories(checkpointsDir());
  for (std::size_t i = 0; i < m_logs.size(); ++i) {
    const auto path = logPath(static_cast<RunLog>(i));
    truncateToLines(path, static_cast<std::size_t>(counts[i]));
    truncateTornTail(path);
    m_lines[i] = countLines(path);
    m_logs[i] = LineAppender(path);
  }
}

void RunDirectory::append(RunLog log, std::string_view line) {
  m_logs[index(log)].appendLine(line);
  ++m_lines[index(log)];
}

void RunDirectory::sync() {
  for (auto& log : m_logs) log.sync();
}

std::filesystem::path RunDirectory::stepCheckpointPath(long long step) const {
  return checkpointsDir() / ("step_" + std::to_string(step) + ".ckpt");
}

std::filesystem::path RunDirectory::logPath(RunLog log) const { return m_root / runLogFileName(log); }

std::vector<std::pair<long long, std::filesystem::path>> RunDirectory::stepCheckpoints() const {
  // Every file named step_<digits>.ckpt, sorted by step, newest first.
  std::vector<std::pair<long long, std::filesystem::path>> found;
  std::error_code error;
  if (!std::filesystem::is_directory(checkpointsDir(), error)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(checkpointsDir(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= 10 || name.rfind("step_", 0) != 0 || name.substr(name.size() - 5) != ".ckpt") continue;
    const std::string digits = name.substr(5, name.size() - 10);
    if (digits.empty() || digits.size() > 18 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    found.emplace_back(std::stoll(digits), entry.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return found;
}

void RunDirectory::pruneCheckpoints(int keep) const {
  const auto checkpoints = stepCheckpoints();
  std::error_code error;
  for (std::size_t i = static_cast<std::size_t>(std::max(keep, 0)); i < checkpoints.size(); ++i)
    std::filesystem::remove(checkpoints[i].second, error);
}

void RunDirectory::removeStaleTemporaries() const {
  // writeFileAtomically names its temporaries ".<name>.tmp.XXXXXX".
  std::error_code error;
  for (const auto& folder : {m_root, checkpointsDir()}) {
    if (!std::filesystem::is_directory(folder, error)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos)
        std::filesystem::remove(entry.path(), error);
    }
  }
}

}  // namespace dojo::core
