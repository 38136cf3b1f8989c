#include "core/base/binary_io.h"

#include "core/base/atomic_file.h"

namespace dojo::core {
namespace {
constexpr std::size_t kHeaderSize = 8 + 4 + 8 + 8;  // magic, version, payload size, checksum
}

std::uint64_t checksum64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

void BinaryWriter::writeString(std::string_view text) {
  write<std::uint64_t>(text.size());
  m_bytes.append(text.data(), text.size());
}

std::string BinaryWriter::container(std::string_view magic8, std::uint32_t version) const {
  // Header fields in a fixed order, then the payload itself.
  BinaryWriter header;
  std::string magic(magic8);
  magic.resize(8, '\0');
  header.m_bytes.append(magic);
  header.write<std::uint32_t>(version);
  header.write<std::uint64_t>(m_bytes.size());
  header.write<std::uint64_t>(checksum64(m_bytes));
  return header.m_bytes + m_bytes;
}

BinaryReader::BinaryReader(std::string payload, std::string source)
    : m_payload(std::move(payload)), m_source(std::move(source)) {}

BinaryReader BinaryReader::openContainer(const std::filesystem::path& path, std::string_view magic8,
                                         std::uint32_t minVersion, std::uint32_t maxVersion,
                                         std::uint32_t* versionOut) {
  std::string bytes;
  try {
    bytes = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError({path.string()}, "cannot read file");
  }
  return fromContainer(std::move(bytes), path.string(), magic8, minVersion, maxVersion, versionOut);
}

BinaryReader BinaryReader::fromContainer(std::string bytes, std::string source, std::string_view magic8,
                                         std::uint32_t minVersion, std::uint32_t maxVersion,
                                         std::uint32_t* versionOut) {
  // Validate the header before looking at any payload byte.
  std::string magic(magic8);
  magic.resize(8, '\0');
  if (bytes.size() < kHeaderSize || bytes.compare(0, 8, magic) != 0)
    throw InputError({source}, "not a " + std::string(magic8) + " file (wrong magic bytes)");
  BinaryReader header(bytes.substr(8, kHeaderSize - 8), source);
  const auto version = header.read<std::uint32_t>();
  const auto size = header.read<std::uint64_t>();
  const auto sum = header.read<std::uint64_t>();
  if (version < minVersion || version > maxVersion)
    throw InputError({source}, "unsupported format version " + std::to_string(version) + " (this build reads " +
                                   std::to_string(minVersion) + ".." + std::to_string(maxVersion) + ")");
  if (size != bytes.size() - kHeaderSize)
    throw InputError({source}, "truncated file (header says " + std::to_string(size) + " payload bytes, found " +
                                   std::to_string(bytes.size() - kHeaderSize) + ")");
  bytes.erase(0, kHeaderSize);  // the payload, in place: no copy of a large checkpoint
  if (checksum64(bytes) != sum) throw InputError({source}, "checksum mismatch: the file is corrupt");
  if (versionOut) *versionOut = version;
  return BinaryReader(std::move(bytes), std::move(source));
}

std::string BinaryReader::readString() {
  const auto size = read<std::uint64_t>();
  need(size);
  std::string text = m_payload.substr(m_position, size);
  m_position += size;
  return text;
}

BinaryReader BinaryReader::readBlob() { return BinaryReader(readString(), m_source); }

void BinaryReader::corrupt(const std::string& what) const {
  throw InputError({m_source}, "corrupt or truncated file (" + what + ")");
}

}  // namespace dojo::core
