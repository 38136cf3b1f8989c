#pragma once
// CsvTable: one CSV file of a run folder or a study read back, header and complete rows.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dojo::core {

/// A CSV file as written by csvLine(): the first non-empty line is the header, every later
/// non-empty line a row with as many fields as the header. A last line without its line break
/// is a torn write (a crash mid-append; resume truncates it) and is left out. Rows keep their
/// 1-based line numbers, so every error names the file and the line.
class CsvTable {
 public:
  /// An empty table of no file.
  CsvTable() = default;

  /// Reads `path`; a missing file is an empty table (exists() false). Throws InputError naming
  /// the file and line for a row with an unclosed quote or another field count than the header,
  /// and naming the file for one that cannot be read.
  static CsvTable read(const std::filesystem::path& path);

  /// Whether the file existed.
  bool exists() const { return m_exists; }
  /// The file read.
  const std::filesystem::path& path() const { return m_path; }
  /// The header's column names (empty for a missing or empty file).
  const std::vector<std::string>& header() const { return m_header; }
  /// The index of a column, or -1 when the header has none of that name.
  int column(std::string_view name) const;
  /// The index of a column; throws InputError naming the file's line 1 when it is missing.
  int requireColumn(std::string_view name) const;

  /// Number of complete rows.
  std::size_t rowCount() const { return m_rows.size(); }
  /// The 1-based line of row `row` in the file.
  int line(std::size_t row) const { return m_rows[row].line; }
  /// The text of one field (unquoted).
  const std::string& field(std::size_t row, int column) const {
    return m_rows[row].fields[static_cast<std::size_t>(column)];
  }
  /// One field as a number ("nan", "inf" and "-inf" included); nothing when it is empty. Throws
  /// InputError naming the file, line, column and column name when it is no number.
  std::optional<double> number(std::size_t row, int column) const;
  /// The non-empty values of a column as numbers, in row order; nothing when there is no such
  /// column. Throws InputError as number() does.
  std::optional<std::vector<double>> numbers(std::string_view column) const;

 private:
  struct Row {
    int line = 0;
    std::vector<std::string> fields;
  };
  std::filesystem::path m_path;
  bool m_exists = false;
  std::vector<std::string> m_header;
  std::vector<Row> m_rows;
};

}  // namespace dojo::core
