#include "tests/fuzz/fuzz_support/fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/base/binary_io.h"

namespace dojo::fuzz {
namespace {

// Removes the scratch folder when the fuzzer exits normally (a crash leaves it for inspection).
void removeScratch() {
  std::error_code ignored;
  std::filesystem::remove_all(scratchDir(), ignored);
}

}  // namespace

std::string inputBytes(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

const std::filesystem::path& scratchDir() {
  // One folder per process, so parallel fuzzers never share files.
  static const std::filesystem::path dir = [] {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("dojo-fuzz-" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    std::atexit(removeScratch);
    return path;
  }();
  return dir;
}

std::filesystem::path writeScratchFile(const std::string& name, std::string_view bytes) {
  std::filesystem::path path = scratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

void linkIntoScratch(const std::string& link, const std::filesystem::path& target) {
  const std::filesystem::path path = scratchDir() / link;
  std::error_code error;
  if (std::filesystem::is_symlink(path, error)) return;
  std::filesystem::create_directory_symlink(target, path, error);
  if (error) {
    std::fprintf(stderr, "fuzz: cannot link %s: %s\n", path.c_str(), error.message().c_str());
    std::abort();
  }
}

void requireNothingWritten(const std::vector<std::string>& allowed) {
  // Any other entry was made by the loader: report it by name and abort.
  for (const auto& entry : std::filesystem::directory_iterator(scratchDir())) {
    const std::string name = entry.path().filename().string();
    bool known = false;
    for (const std::string& a : allowed) known = known || a == name;
    if (!known) {
      std::fprintf(stderr, "fuzz: loading the input wrote '%s' into the working folder\n", name.c_str());
      std::abort();
    }
  }
}

std::string sealContainer(std::string_view magic8, std::string_view versionAndPayload) {
  // The version as the input's first four bytes (little-endian), the rest as the payload.
  std::uint32_t version = 0;
  if (versionAndPayload.size() >= 4) std::memcpy(&version, versionAndPayload.data(), 4);
  const std::string_view payload = versionAndPayload.size() >= 4 ? versionAndPayload.substr(4) : std::string_view();
  // The header as core::BinaryWriter::container() lays it out, with the payload's true size and checksum.
  std::string out(magic8.substr(0, 8));
  out.resize(8, '\0');
  const std::uint64_t size = payload.size();
  const std::uint64_t checksum = core::checksum64(payload);
  out.append(reinterpret_cast<const char*>(&version), sizeof version);
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  out.append(payload);
  return out;
}

std::pair<std::string, std::vector<std::string>> splitAtMarker(const std::string& input, const std::string& marker) {
  // The document ends at the marker line; each later line is one value.
  const std::string line = marker + "\n";
  std::size_t at = input.rfind(line, 0) == 0 ? 0 : input.find("\n" + line);
  if (at == std::string::npos) return {input, {}};
  if (at > 0) ++at;  // the document keeps its last newline
  std::vector<std::string> lines;
  std::istringstream rest(input.substr(at + line.size()));
  for (std::string value; std::getline(rest, value);) lines.push_back(value);
  return {input.substr(0, at), lines};
}

}  // namespace dojo::fuzz
