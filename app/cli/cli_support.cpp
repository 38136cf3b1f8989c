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

std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace dojo::app
