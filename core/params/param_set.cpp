#include "core/params/param_set.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/base/text_match.h"
#include "core/params/yaml_load.h"

namespace dojo::core {
namespace {

InputLocation withKey(InputLocation where, const std::string& key) {
  if (where.key.empty()) where.key = key;
  return where;
}

InputLocation locate(const YAML::Node& node, const std::string& file, const std::string& key) {
  InputLocation where{file, 0, 0, key};
  if (node.Mark().line >= 0) {
    where.line = node.Mark().line + 1;
    where.column = node.Mark().column + 1;
  }
  return where;
}

// Scalar conversions that refuse what does not fit, instead of yaml-cpp's silent or throwing ones.
bool parseBool(const YAML::Node& node, bool& out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off") return out = false, true;
  return false;
}

bool parseInt(const YAML::Node& node, long long& out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    // Accept integral floats written like "1e5" or "100000.0" as ints.
    if (s.find_first_of(".eE") != std::string::npos) {
      const double d = std::stod(s, &used);
      if (used != s.size() || d != std::floor(d) || std::fabs(d) > 9.0e18) return false;
      out = static_cast<long long>(d);
      return true;
    }
    out = std::stoll(s, &used, 10);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

bool parseFloat(const YAML::Node& node, double& out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  if (s == ".inf" || s == "inf") return out = INFINITY, true;
  if (s == "-.inf" || s == "-inf") return out = -INFINITY, true;
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

std::string describeNode(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

// A bound or value as the user would write it for this spec: integers without a fraction.
std::string formatForSpec(const ParamSpec& spec, double x) {
  const bool integral = spec.type == ParamType::Int || spec.type == ParamType::IntList;
  if (integral && std::isfinite(x) && std::fabs(x) < 9.0e18) return std::to_string(static_cast<long long>(x));
  return formatParamValue(x);
}

void checkRange(const ParamSpec& spec, double x, const InputLocation& where) {
  if (std::isnan(x)) throw InputError(where, "NaN is not allowed");
  if (x < spec.min || x > spec.max)
    throw InputError(where, formatForSpec(spec, x) + " is out of range [" + formatForSpec(spec, spec.min) + ", " +
                                formatForSpec(spec, spec.max) + "]");
}

}  // namespace

ParamSet::ParamSet(std::vector<ParamSpec> specs) : m_specs(std::move(specs)) {
  for (const auto& spec : m_specs) m_values[spec.key] = spec.defaultValue;
}

const ParamSpec* ParamSet::spec(const std::string& key) const {
  for (const auto& s : m_specs)
    if (s.key == key) return &s;
  return nullptr;
}

std::vector<std::string> ParamSet::keys() const {
  std::vector<std::string> out;
  for (const auto& s : m_specs) out.push_back(s.key);
  return out;
}

const ParamValue& ParamSet::value(const std::string& key) const { return m_values.at(key); }

double ParamSet::number(const std::string& key) const {
  const ParamValue& v = value(key);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  throw std::logic_error("parameter '" + key + "' is not a number");
}

void ParamSet::set(const std::string& key, const ParamValue& value, InputLocation where) {
  where = withKey(std::move(where), key);
  const ParamSpec* s = spec(key);
  if (!s) throw InputError(where, "unknown parameter" + didYouMean(key, keys()));
  // An int given for a float field is promoted; everything else must match exactly.
  ParamValue converted = value;
  if (s->type == ParamType::Float)
    if (const auto* i = std::get_if<long long>(&value)) converted = static_cast<double>(*i);
  validate(*s, converted, where);
  m_values[key] = std::move(converted);
}

void ParamSet::setFromText(const std::string& key, const std::string& text, InputLocation where) {
  where = withKey(std::move(where), key);
  const ParamSpec* s = spec(key);
  if (!s) throw InputError(where, "unknown parameter" + didYouMean(key, keys()));
  YAML::Node node;
  try {
    node = loadYamlText(text, where.file, where.key);
  } catch (const YAML::Exception& e) {
    throw InputError(where, "cannot parse value '" + text + "': " + e.msg);
  }
  // An empty or unparsable scalar is still a string, for String parameters.
  if (!node.IsDefined() || node.IsNull()) node = YAML::Node(text);
  m_values[key] = valueFromYaml(*s, node, where);
}

void ParamSet::setFromYaml(const YAML::Node& mapping, const std::string& file, const std::string& prefix) {
  if (!mapping.IsDefined() || mapping.IsNull()) return;
  if (!mapping.IsMap()) throw InputError(locate(mapping, file, prefix), "expected a mapping of key: value");
  for (const auto& item : mapping) {
    const std::string key = item.first.as<std::string>();
    const InputLocation where = locate(item.second.IsNull() ? item.first : item.second, file, prefix + key);
    const ParamSpec* s = spec(key);
    if (!s) throw InputError(locate(item.first, file, prefix + key), "unknown parameter" + didYouMean(key, keys()));
    m_values[key] = valueFromYaml(*s, item.second, where);
  }
}

void ParamSet::writeYaml(YAML::Node& mapping) const {
  for (const auto& s : m_specs) {
    const ParamValue& v = m_values.at(s.key);
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, double>)
            mapping[s.key] = YAML::Load(formatParamValue(x));
          else if constexpr (std::is_same_v<T, std::array<double, 3>> || std::is_same_v<T, std::vector<double>>) {
            YAML::Node list = YAML::Load(formatParamValue(x));
            list.SetStyle(YAML::EmitterStyle::Flow);
            mapping[s.key] = list;
          } else if constexpr (std::is_same_v<T, std::vector<long long>>) {
            YAML::Node list(YAML::NodeType::Sequence);
            for (long long e : x) list.push_back(e);
            list.SetStyle(YAML::EmitterStyle::Flow);
            mapping[s.key] = list;
          } else
            mapping[s.key] = x;
        },
        v);
  }
}

ParamValue ParamSet::valueFromYaml(const ParamSpec& spec, const YAML::Node& node, const InputLocation& where) {
  const std::string expected = std::string("expected ") + paramTypeName(spec.type);
  ParamValue value;
  switch (spec.type) {
    case ParamType::Bool: {
      bool b;
      if (!parseBool(node, b)) throw InputError(where, expected + " (true/false), got " + describeNode(node));
      value = b;
      break;
    }
    case ParamType::Int: {
      long long i;
      if (!parseInt(node, i)) throw InputError(where, expected + ", got " + describeNode(node));
      value = i;
      break;
    }
    case ParamType::Float: {
      double d;
      if (!parseFloat(node, d)) throw InputError(where, expected + ", got " + describeNode(node));
      value = d;
      break;
    }
    case ParamType::Enum:
    case ParamType::String: {
      if (!node.IsScalar()) throw InputError(where, expected + ", got " + describeNode(node));
      value = node.Scalar();
      break;
    }
    case ParamType::Vec3: {
      std::array<double, 3> v{};
      if (!node.IsSequence() || node.size() != 3)
        throw InputError(where, "expected a list of 3 numbers, got " + describeNode(node));
      for (std::size_t k = 0; k < 3; ++k)
        if (!parseFloat(node[k], v[k])) throw InputError(where, "element " + std::to_string(k) + " is not a number");
      value = v;
      break;
    }
    case ParamType::IntList: {
      if (!node.IsSequence())
        throw InputError(where, "expected a list of ints such as [64, 64], got " + describeNode(node));
      std::vector<long long> v(node.size());
      for (std::size_t k = 0; k < node.size(); ++k)
        if (!parseInt(node[k], v[k])) throw InputError(where, "element " + std::to_string(k) + " is not an int");
      value = v;
      break;
    }
    case ParamType::FloatList: {
      if (!node.IsSequence()) throw InputError(where, "expected a list of numbers, got " + describeNode(node));
      std::vector<double> v(node.size());
      for (std::size_t k = 0; k < node.size(); ++k)
        if (!parseFloat(node[k], v[k])) throw InputError(where, "element " + std::to_string(k) + " is not a number");
      value = v;
      break;
    }
  }
  validate(spec, value, where);
  return value;
}

void ParamSet::validate(const ParamSpec& spec, const ParamValue& value, const InputLocation& where) {
  // The variant must hold the spec's representation.
  const bool typeMatches = std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        switch (spec.type) {
          case ParamType::Bool:
            return std::is_same_v<T, bool>;
          case ParamType::Int:
            return std::is_same_v<T, long long>;
          case ParamType::Float:
            return std::is_same_v<T, double>;
          case ParamType::Enum:
          case ParamType::String:
            return std::is_same_v<T, std::string>;
          case ParamType::Vec3:
            return std::is_same_v<T, std::array<double, 3>>;
          case ParamType::IntList:
            return std::is_same_v<T, std::vector<long long>>;
          case ParamType::FloatList:
            return std::is_same_v<T, std::vector<double>>;
        }
        return false;
      },
      value);
  if (!typeMatches) throw InputError(where, std::string("expected ") + paramTypeName(spec.type));

  // Then its range or choices.
  if (const auto* i = std::get_if<long long>(&value)) checkRange(spec, static_cast<double>(*i), where);
  if (const auto* d = std::get_if<double>(&value)) checkRange(spec, *d, where);
  if (const auto* v = std::get_if<std::array<double, 3>>(&value))
    for (double x : *v) checkRange(spec, x, where);
  if (const auto* v = std::get_if<std::vector<long long>>(&value))
    for (long long x : *v) checkRange(spec, static_cast<double>(x), where);
  if (const auto* v = std::get_if<std::vector<double>>(&value))
    for (double x : *v) checkRange(spec, x, where);
  if (const auto* s = std::get_if<std::string>(&value); s && !spec.choices.empty()) {
    bool known = false;
    for (const auto& c : spec.choices) known = known || c == *s;
    if (!known) {
      std::string list;
      for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
      throw InputError(where, "'" + *s + "' is not one of: " + list + didYouMean(*s, spec.choices));
    }
  }
}

}  // namespace dojo::core
