#include "core/train/json_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace dojo::core {

namespace {

// The shortest text that reads back to the same value (std::to_chars' round-trip form:
// "500", "0.0005", "1e-07"), so integral values print as integers.
template <class T>
std::string shortestText(T value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  // Moderate magnitudes read better in fixed notation ("0.0005", not "5e-04").
  const double magnitude = std::fabs(static_cast<double>(value));
  if (std::string_view(buffer, result.ptr).find('e') != std::string_view::npos && magnitude >= 1e-5 && magnitude < 1e15)
    result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

}  // namespace

std::string formatNumber(double value) { return shortestText(value); }

std::string formatFloat(float value) { return shortestText(value); }

std::string jsonNumber(double value) { return std::isfinite(value) ? formatNumber(value) : "null"; }

std::string jsonString(std::string_view text) {
  // Quote, backslash and control characters are escaped; everything else (UTF-8 included) is kept.
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string jsonParamValue(const ParamValue& value) {
  struct Formatter {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const { return jsonNumber(d); }
    std::string operator()(const std::string& s) const { return jsonString(s); }
    std::string operator()(const std::array<double, 3>& v) const {
      return "[" + jsonNumber(v[0]) + "," + jsonNumber(v[1]) + "," + jsonNumber(v[2]) + "]";
    }
    std::string operator()(const std::vector<long long>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + std::to_string(v[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<double>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + jsonNumber(v[i]);
      return out + "]";
    }
  };
  return std::visit(Formatter{}, value);
}

JsonObject& JsonObject::raw(std::string_view key, std::string_view json) {
  if (m_text.size() > 1) m_text += ",";
  m_text += jsonString(key);
  m_text += ":";
  m_text += json;
  return *this;
}

JsonObject& JsonObject::number(std::string_view key, double value) { return raw(key, jsonNumber(value)); }
JsonObject& JsonObject::integer(std::string_view key, long long value) { return raw(key, std::to_string(value)); }
JsonObject& JsonObject::string(std::string_view key, std::string_view value) { return raw(key, jsonString(value)); }
JsonObject& JsonObject::boolean(std::string_view key, bool value) { return raw(key, value ? "true" : "false"); }

}  // namespace dojo::core
