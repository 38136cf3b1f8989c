#pragma once
// CSV text as the run folder and study files use it: one record per line, fields separated by
// commas, quoted (RFC 4180, "" for a quote) only when they hold a comma or a quote.

#include <string>
#include <string_view>
#include <vector>

namespace dojo::core {

/// One field ready for a CSV line: `text` as it is, or in double quotes with inner quotes doubled
/// when it holds a comma or a quote. Line breaks become spaces, so every record stays one line
/// (the logs are counted and rolled back by lines).
std::string csvField(std::string_view text);

/// The fields joined by commas, each passed through csvField().
std::string csvLine(const std::vector<std::string>& fields);

/// Splits one CSV line (without its line break) into `fields`, unquoting quoted fields; a trailing
/// '\r' is ignored. Returns false when a quoted field is not closed.
bool splitCsvLine(std::string_view line, std::vector<std::string>& fields);

}  // namespace dojo::core
