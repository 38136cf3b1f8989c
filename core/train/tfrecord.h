#pragma once
// TFRecord framing, as TensorBoard's event files use it: per record a little-endian u64 length,
// the masked CRC32C of those 8 bytes, the data, and the masked CRC32C of the data.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dojo::core {

/// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78) of `data`.
std::uint32_t crc32c(std::string_view data);
/// TFRecord's masked CRC: ((crc >> 15) | (crc << 17)) + 0xa282ead8.
std::uint32_t maskedCrc32c(std::string_view data);

/// One framed record: length, masked CRC of the length, data, masked CRC of the data.
std::string tfRecord(std::string_view data);

/// The records of a TFRecord byte stream, checking both CRCs of each; throws InputError naming
/// `where` and the record's offset when a record is torn or a checksum differs.
std::vector<std::string> readTfRecords(std::string_view bytes, const std::string& where);

}  // namespace dojo::core
