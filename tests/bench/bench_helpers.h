#pragma once
// Small helpers shared by the benchmark programs: timing, table printing, temp run folders.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace dojo::bench {

/// Seconds on a monotonic clock.
inline double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A fresh empty folder under the system temp dir, removed again by the caller if wanted.
inline std::filesystem::path freshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dojo_bench_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

/// A Markdown table printed to stdout, row by row as results come in.
class Table {
 public:
  explicit Table(std::vector<std::string> columns) : m_columns(std::move(columns)) {
    std::string header = "|", rule = "|";
    for (const auto& c : m_columns) {
      header += " " + c + " |";
      rule += " --- |";
    }
    std::printf("%s\n%s\n", header.c_str(), rule.c_str());
    std::fflush(stdout);
  }
  void row(const std::vector<std::string>& cells) {
    std::string line = "|";
    for (const auto& c : cells) line += " " + c + " |";
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }

 private:
  std::vector<std::string> m_columns;
};

/// printf into a std::string.
template <class... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

}  // namespace dojo::bench
