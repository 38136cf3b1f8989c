#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dojo::core {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

// fsync a folder so that a rename inside it survives power loss.
void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  // Write everything to a unique temp file next to the target.
  const std::filesystem::path folder = path.parent_path();
  std::string pattern = (folder / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) fail(path, "cannot create temporary file");
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      ::unlink(pattern.c_str());
      fail(path, "write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  // Make the data durable, then swap it in by rename and make the rename durable.
  ::fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(pattern.c_str());
    fail(path, "fsync failed");
  }
  if (::rename(pattern.c_str(), path.c_str()) != 0) {
    ::unlink(pattern.c_str());
    fail(path, "rename failed");
  }
  syncFolder(folder);
}

std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

LineAppender::LineAppender(const std::filesystem::path& path) : m_path(path) {
  m_file = std::fopen(path.c_str(), "ab");
  if (!m_file) fail(path, "cannot open for appending");
}

LineAppender::~LineAppender() {
  if (m_file) std::fclose(m_file);
}

LineAppender::LineAppender(LineAppender&& other) noexcept : m_file(other.m_file), m_path(std::move(other.m_path)) {
  other.m_file = nullptr;
}

LineAppender& LineAppender::operator=(LineAppender&& other) noexcept {
  if (this != &other) {
    if (m_file) std::fclose(m_file);
    m_file = other.m_file;
    m_path = std::move(other.m_path);
    other.m_file = nullptr;
  }
  return *this;
}

void LineAppender::appendLine(std::string_view line) {
  // One fwrite of line + '\n' then a flush: the OS sees whole lines only, barring a crash mid-call.
  std::string buffer;
  buffer.reserve(line.size() + 1);
  buffer.append(line);
  buffer.push_back('\n');
  if (std::fwrite(buffer.data(), 1, buffer.size(), m_file) != buffer.size()) fail(m_path, "append failed");
  std::fflush(m_file);
}

void LineAppender::sync() {
  if (!m_file) return;
  std::fflush(m_file);
  ::fsync(::fileno(m_file));
}

bool truncateTornTail(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return false;
  const std::string content = readWholeFile(path);
  if (content.empty() || content.back() == '\n') return false;
  const std::size_t lastNewline = content.rfind('\n');
  const std::size_t keep = lastNewline == std::string::npos ? 0 : lastNewline + 1;
  std::filesystem::resize_file(path, keep);
  return true;
}

void truncateToLines(const std::filesystem::path& path, std::size_t lines) {
  if (!std::filesystem::exists(path)) return;
  const std::string content = readWholeFile(path);
  std::size_t position = 0;
  for (std::size_t i = 0; i < lines; ++i) {
    const std::size_t newline = content.find('\n', position);
    if (newline == std::string::npos) return;  // fewer lines than asked: keep all
    position = newline + 1;
  }
  std::filesystem::resize_file(path, position);
}

}  // namespace dojo::core
