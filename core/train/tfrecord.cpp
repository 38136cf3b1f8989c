#include "core/train/tfrecord.h"

#include <array>

#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// The byte-wise CRC-32C table of the reflected polynomial.
constexpr std::array<std::uint32_t, 256> makeTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kTable = makeTable();

void appendLittleEndian(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFFu));
}

std::uint64_t readLittleEndian(std::string_view bytes, std::size_t at, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i)
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  return value;
}

}  // namespace

std::uint32_t crc32c(std::string_view data) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (char ch : data) crc = kTable[(crc ^ static_cast<unsigned char>(ch)) & 0xFFu] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

std::uint32_t maskedCrc32c(std::string_view data) {
  const std::uint32_t crc = crc32c(data);
  return ((crc >> 15) | (crc << 17)) + 0xa282ead8u;
}

std::string tfRecord(std::string_view data) {
  std::string length;
  appendLittleEndian(length, data.size(), 8);
  std::string out = length;
  appendLittleEndian(out, maskedCrc32c(length), 4);
  out.append(data);
  appendLittleEndian(out, maskedCrc32c(data), 4);
  return out;
}

std::vector<std::string> readTfRecords(std::string_view bytes, const std::string& where) {
  std::vector<std::string> records;
  std::size_t at = 0;
  while (at < bytes.size()) {
    // Header: length and its checksum, then the data and its checksum.
    const std::string offset = "record at byte " + std::to_string(at);
    if (bytes.size() - at < 12) throw InputError({where}, offset + " is torn (no complete header)");
    const std::uint64_t length = readLittleEndian(bytes, at, 8);
    if (readLittleEndian(bytes, at + 8, 4) != maskedCrc32c(bytes.substr(at, 8)))
      throw InputError({where}, offset + ": length checksum differs");
    if (bytes.size() - at - 12 < length + 4) throw InputError({where}, offset + " is torn (data cut short)");
    const std::string_view data = bytes.substr(at + 12, length);
    if (readLittleEndian(bytes, at + 12 + length, 4) != maskedCrc32c(data))
      throw InputError({where}, offset + ": data checksum differs");
    records.emplace_back(data);
    at += 16 + length;
  }
  return records;
}

}  // namespace dojo::core
