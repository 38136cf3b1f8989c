#pragma once
// Versioned, checksummed binary containers (checkpoints, replays) and typed field streams.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "core/base/input_error.h"

namespace dojo::core {

/// 64-bit FNV-1a checksum of a byte range.
std::uint64_t checksum64(std::string_view bytes);

/// Builds a payload of little-endian fields; `container()` wraps it with magic, version and checksum.
class BinaryWriter {
 public:
  /// Appends a trivially copyable value (ints, doubles, bools, enums, std::array of those).
  template <class T>
  void write(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    m_bytes.append(p, sizeof(T));
  }
  /// Appends a length-prefixed string.
  void writeString(std::string_view text);
  /// Appends a length-prefixed vector of trivially copyable values.
  template <class T>
  void writeVector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    write<std::uint64_t>(values.size());
    m_bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  /// Appends an Eigen matrix or vector of float/double (rows, cols, then column-major data).
  template <class Derived>
  void writeMatrix(const Eigen::PlainObjectBase<Derived>& m) {
    using Scalar = typename Derived::Scalar;
    write<std::int64_t>(m.rows());
    write<std::int64_t>(m.cols());
    m_bytes.append(reinterpret_cast<const char*>(m.data()), static_cast<std::size_t>(m.size()) * sizeof(Scalar));
  }
  /// Appends raw bytes with a length prefix (a nested payload).
  void writeBlob(std::string_view bytes) { writeString(bytes); }

  /// The payload written so far.
  const std::string& bytes() const { return m_bytes; }
  /// The payload wrapped as a container: magic (8 bytes), version, payload size, checksum, payload.
  std::string container(std::string_view magic8, std::uint32_t version) const;

 private:
  std::string m_bytes;
};

/// Reads fields written by BinaryWriter; every read is bounds-checked and a short or malformed
/// payload throws InputError naming the file, so a corrupt file can never crash the program.
class BinaryReader {
 public:
  /// Reads from a payload; `source` names the file in error messages.
  BinaryReader(std::string payload, std::string source);

  /// Opens a container file: checks magic, version range, size and checksum, then reads its payload.
  static BinaryReader openContainer(const std::filesystem::path& path, std::string_view magic8,
                                    std::uint32_t minVersion, std::uint32_t maxVersion,
                                    std::uint32_t* versionOut = nullptr);
  /// Same as openContainer, but from bytes already in memory.
  static BinaryReader fromContainer(std::string bytes, std::string source, std::string_view magic8,
                                    std::uint32_t minVersion, std::uint32_t maxVersion,
                                    std::uint32_t* versionOut = nullptr);

  template <class T>
  T read() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, m_payload.data() + m_position, sizeof(T));
    m_position += sizeof(T);
    return value;
  }
  /// The next value without consuming it (to tell a layout by its first field).
  template <class T>
  T peek() const {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, m_payload.data() + m_position, sizeof(T));
    return value;
  }
  /// Reads a length-prefixed string.
  std::string readString();
  /// Reads a length-prefixed vector; at most `maxCount` elements are accepted.
  template <class T>
  std::vector<T> readVector(std::uint64_t maxCount = UINT64_MAX) {
    const auto count = read<std::uint64_t>();
    if (count > maxCount || count > remaining() / std::max<std::size_t>(1, sizeof(T))) corrupt("vector length");
    std::vector<T> values(count);
    if (count > 0) std::memcpy(values.data(), m_payload.data() + m_position, count * sizeof(T));
    m_position += count * sizeof(T);
    return values;
  }
  /// Reads a matrix written by writeMatrix; `expectRows`/`expectCols` ≥ 0 enforce a shape.
  template <class MatrixType>
  MatrixType readMatrix(Eigen::Index expectRows = -1, Eigen::Index expectCols = -1) {
    using Scalar = typename MatrixType::Scalar;
    const auto rows = read<std::int64_t>();
    const auto cols = read<std::int64_t>();
    if (rows < 0 || cols < 0 || (expectRows >= 0 && rows != expectRows) || (expectCols >= 0 && cols != expectCols))
      corrupt("matrix shape " + std::to_string(rows) + "x" + std::to_string(cols));
    const auto bytes = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) * sizeof(Scalar);
    if (cols != 0 && bytes / static_cast<std::size_t>(cols) / sizeof(Scalar) != static_cast<std::size_t>(rows))
      corrupt("matrix size");
    need(bytes);
    MatrixType m(rows, cols);
    if (bytes > 0) std::memcpy(m.data(), m_payload.data() + m_position, bytes);
    m_position += bytes;
    return m;
  }
  /// Reads a nested payload as its own reader.
  BinaryReader readBlob();

  /// Bytes left to read.
  std::size_t remaining() const { return m_payload.size() - m_position; }
  /// True when everything was read.
  bool atEnd() const { return remaining() == 0; }
  /// The file name used in error messages.
  const std::string& source() const { return m_source; }
  /// Throws InputError "<source>: corrupt or truncated file (<what>)".
  [[noreturn]] void corrupt(const std::string& what) const;

 private:
  void need(std::size_t bytes) const {
    if (bytes > remaining()) corrupt("unexpected end of data");
  }

  std::string m_payload;
  std::string m_source;
  std::size_t m_position = 0;
};

}  // namespace dojo::core
