// test_fuzz_regressions KIND PATH...: runs fuzz target KIND's entry point on every file given (a
// folder: every file in it, sorted; a missing path is skipped), as libFuzzer does when given files.
// A finding aborts the process, so the CTest test fails; otherwise it prints the count and exits 0.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

// The entry points, renamed per target by tests/fuzz/CMakeLists.txt.
#define DOJO_FUZZ_TARGET(kind) extern "C" int dojoFuzz_##kind(const std::uint8_t* data, std::size_t size);
#include "fuzz_target_table.inc"
#undef DOJO_FUZZ_TARGET

namespace {

using Entry = int (*)(const std::uint8_t*, std::size_t);

const std::map<std::string, Entry>& targets() {
#define DOJO_FUZZ_TARGET(kind) {#kind, dojoFuzz_##kind},
  static const std::map<std::string, Entry> table = {
#include "fuzz_target_table.inc"
  };
#undef DOJO_FUZZ_TARGET
  return table;
}

// The files a path stands for: itself, or a folder's regular files in name order.
std::vector<std::filesystem::path> filesOf(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) files.push_back(path);
  if (std::filesystem::is_directory(path, error))
    for (const auto& entry : std::filesystem::directory_iterator(path))
      if (entry.is_regular_file() && entry.path().filename().string().rfind('.', 0) != 0) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || targets().count(argv[1]) == 0) {
    std::fprintf(stderr, "usage: test_fuzz_regressions KIND PATH...; kinds:");
    for (const auto& [kind, entry] : targets()) std::fprintf(stderr, " %s", kind.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const Entry entry = targets().at(argv[1]);
  // Paths are taken absolute before the first input: a target's scratch folder becomes the cwd.
  std::vector<std::filesystem::path> files;
  for (int i = 2; i < argc; ++i)
    for (const auto& file : filesOf(std::filesystem::absolute(argv[i]))) files.push_back(file);
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("%s\n", file.c_str());
    std::fflush(stdout);
    entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%s: %zu inputs replayed without a finding\n", argv[1], files.size());
  return 0;
}
