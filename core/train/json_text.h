#pragma once
// Small text helpers for the run directory's CSV and JSON files: exact number text and JSON escaping.

#include <string>
#include <string_view>
#include <vector>

#include "core/params/param_spec.h"

namespace dojo::core {

/// Shortest decimal text that reads back to the same double ("nan", "inf", "-inf" for non-finite values).
std::string formatNumber(double value);
/// Shortest decimal text that reads back to the same float32.
std::string formatFloat(float value);
/// A JSON number, or null when the value is not finite (JSON has no NaN or infinity).
std::string jsonNumber(double value);
/// A JSON string literal with quotes and escapes.
std::string jsonString(std::string_view text);
/// A parameter value as JSON: numbers, booleans, strings, arrays.
std::string jsonParamValue(const ParamValue& value);

/// Builds one JSON object a field at a time, keeping insertion order: {"a":1,"b":"x"}.
class JsonObject {
 public:
  /// Adds a field whose value is already JSON text.
  JsonObject& raw(std::string_view key, std::string_view json);
  /// Adds a number field (null when not finite).
  JsonObject& number(std::string_view key, double value);
  /// Adds an integer field.
  JsonObject& integer(std::string_view key, long long value);
  /// Adds a string field.
  JsonObject& string(std::string_view key, std::string_view value);
  /// Adds a boolean field.
  JsonObject& boolean(std::string_view key, bool value);
  /// The object's text.
  std::string str() const { return m_text + "}"; }

 private:
  std::string m_text = "{";
};

}  // namespace dojo::core
