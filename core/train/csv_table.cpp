#include "core/train/csv_table.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/train/csv_text.h"

namespace dojo::core {

CsvTable CsvTable::read(const std::filesystem::path& path) {
  CsvTable table;
  table.m_path = path;
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return table;
  table.m_exists = true;
  std::string text;
  try {
    text = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError({path.string()}, "cannot read the file");
  }

  // Complete lines only: whatever follows the last line break is a torn write.
  text.erase(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);

  // The header, then one row per non-empty line, each with the header's field count.
  std::vector<std::string> fields;
  int lineNumber = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    const std::string_view line(text.data() + begin, end - begin);
    begin = end + 1;
    ++lineNumber;
    if (line.empty() || line == "\r") continue;
    if (!splitCsvLine(line, fields)) throw InputError({path.string(), lineNumber}, "a quoted field is not closed");
    if (table.m_header.empty()) {
      table.m_header = fields;
      continue;
    }
    if (fields.size() != table.m_header.size())
      throw InputError({path.string(), lineNumber}, "expected " + std::to_string(table.m_header.size()) +
                                                        " fields as in the header, got " +
                                                        std::to_string(fields.size()));
    table.m_rows.push_back({lineNumber, fields});
  }
  return table;
}

int CsvTable::column(std::string_view name) const {
  const auto it = std::find(m_header.begin(), m_header.end(), name);
  return it == m_header.end() ? -1 : static_cast<int>(it - m_header.begin());
}

int CsvTable::requireColumn(std::string_view name) const {
  const int c = column(name);
  if (c < 0) throw InputError({m_path.string(), 1}, "the header has no '" + std::string(name) + "' column");
  return c;
}

std::optional<double> CsvTable::number(std::size_t row, int column) const {
  // Decimal text as written by formatNumber, including its nan, inf and -inf.
  const std::string& text = field(row, column);
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text.front())))
    throw InputError({m_path.string(), line(row), column + 1, m_header[static_cast<std::size_t>(column)]},
                     "'" + text + "' is not a number");
  return value;
}

std::optional<std::vector<double>> CsvTable::numbers(std::string_view name) const {
  const int c = column(name);
  if (c < 0) return std::nullopt;
  std::vector<double> values;
  for (std::size_t r = 0; r < m_rows.size(); ++r)
    if (const auto v = number(r, c)) values.push_back(*v);
  return values;
}

}  // namespace dojo::core
