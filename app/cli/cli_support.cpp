#include "app/cli/cli_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "core/base/folder_path.h"
#include "core/base/input_error.h"
#include "core/base/resource_dir.h"

namespace dojo::app {

std::filesystem::path resourceDir() { return core::resourceDir(); }

std::filesystem::path presetDir() { return resourceDir() / "configs"; }

std::filesystem::path folderArgument(const std::string& text) { return core::folderPath(text); }

void requireOwnFolder(const std::filesystem::path& folder, const std::vector<std::string>& markers,
                      const std::string& flag, const std::string& what) {
  std::error_code error;
  if (!std::filesystem::exists(folder, error)) return;
  if (!std::filesystem::is_directory(folder, error))
    throw core::InputError({folder.string(), 0, 0, flag}, "exists and is not a folder");
  if (std::filesystem::is_empty(folder, error)) return;
  for (const auto& marker : markers)
    if (std::filesystem::exists(folder / marker, error)) return;
  throw core::InputError({folder.string(), 0, 0, flag},
                         "folder is not empty and is not " + what + "; choose another " + flag);
}

long long parseIntegerFlag(const std::string& text, const std::string& flag, long long min, long long max) {
  // Whole-text decimal integers only, then the range.
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size())
    throw core::InputError({"", 0, 0, flag}, "expected an integer, got '" + text + "'");
  if (value < min || value > max)
    throw core::InputError({"", 0, 0, flag},
                           text + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return value;
}

bool stdoutIsTerminal() { return ::isatty(STDOUT_FILENO) == 1; }

std::string formatDuration(double seconds) {
  if (seconds < 0) return "?";
  const long long total = static_cast<long long>(seconds + 0.5);
  char buffer[48];
  if (total >= 3600)
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld:%02lld", total / 3600, (total / 60) % 60, total % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lld:%02lld", total / 60, total % 60);
  return buffer;
}

std::string oneLine(const std::string& text) {
  // Line breaks become spaces; other control bytes (a NUL or escape from a binary file) \xHH.
  constexpr std::size_t kMaxChars = 2000, kKeepHead = 1400, kKeepTail = 400;
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r') {
      out += ' ';
    } else if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
      const char* digits = "0123456789abcdef";
      out += std::string("\\x") + digits[byte >> 4] + digits[byte & 15];
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  // A message quoting megabytes of input keeps its start and end.
  if (out.size() <= kMaxChars) return out;
  return out.substr(0, kKeepHead) + " [... " + std::to_string(out.size() - kKeepHead - kKeepTail) +
         " characters left out ...] " + out.substr(out.size() - kKeepTail);
}

}  // namespace dojo::app
