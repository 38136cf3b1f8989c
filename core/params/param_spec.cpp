#include "core/params/param_spec.h"

#include <cstdio>

namespace dojo::core {
namespace {

// Shortest text that reads back to the same double.
std::string formatDouble(double x) {
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
    if (std::strtod(buffer, nullptr) == x) break;
  }
  std::string text = buffer;
  // Keep floats recognisable as floats in YAML ("1" would read back as an int).
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

}  // namespace

const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Float:
      return "float";
    case ParamType::Enum:
      return "enum";
    case ParamType::Vec3:
      return "vec3";
    case ParamType::String:
      return "string";
    case ParamType::IntList:
      return "int list";
    case ParamType::FloatList:
      return "float list";
  }
  return "?";
}

const char* applyWhenName(ApplyWhen when) {
  switch (when) {
    case ApplyWhen::Live:
      return "live";
    case ApplyWhen::NextEpisode:
      return "next_episode";
    case ApplyWhen::Restart:
      return "restart";
  }
  return "?";
}

std::string formatParamValue(const ParamValue& value) {
  struct Formatter {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const { return formatDouble(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::array<double, 3>& v) const {
      return "[" + formatDouble(v[0]) + ", " + formatDouble(v[1]) + ", " + formatDouble(v[2]) + "]";
    }
    std::string operator()(const std::vector<long long>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<double>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + formatDouble(v[i]);
      return out + "]";
    }
  };
  return std::visit(Formatter{}, value);
}

}  // namespace dojo::core
