#pragma once
// The one error type for bad user input: config, scene, maze, checkpoint and replay files, flags, fields.

#include <stdexcept>
#include <string>

namespace dojo::core {

/// Where a bad value came from; every part is optional and printed only when known.
struct InputLocation {
  /// File path as the user gave it, or empty for flags and GUI fields.
  std::string file;
  /// 1-based line in the file, or 0 when unknown.
  int line = 0;
  /// 1-based column in the line, or 0 when unknown.
  int column = 0;
  /// Dotted key path such as "algorithm.learning_rate", or a flag such as "--steps".
  std::string key;
};

/// Thrown for bad input; the CLI turns it into exit code 2 and one line "file:line: key: message".
class InputError : public std::runtime_error {
 public:
  /// Creates an error with a location and a one-sentence message (no trailing newline).
  InputError(InputLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), m_where(std::move(where)), m_message(message) {}

  /// The location of the bad value.
  const InputLocation& where() const { return m_where; }
  /// The message without the location prefix.
  const std::string& message() const { return m_message; }

  /// Formats "file:line:column: key: message", leaving out the parts that are unknown.
  static std::string format(const InputLocation& where, const std::string& message) {
    std::string out;
    if (!where.file.empty()) {
      out += where.file;
      if (where.line > 0) out += ":" + std::to_string(where.line);
      if (where.line > 0 && where.column > 0) out += ":" + std::to_string(where.column);
      out += ": ";
    }
    if (!where.key.empty()) out += where.key + ": ";
    return out + message;
  }

 private:
  InputLocation m_where;
  std::string m_message;
};

}  // namespace dojo::core
