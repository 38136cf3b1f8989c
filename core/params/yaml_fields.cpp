#include "core/params/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/base/text_match.h"

namespace dojo::core {

std::string joinedNames(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

InputLocation YamlFieldReader::at(const YAML::Node& node, const std::string& key) const {
  InputLocation where{file, 0, 0, key};
  if (node.IsDefined() && node.Mark().line >= 0) {
    where.line = node.Mark().line + 1;
    where.column = node.Mark().column + 1;
  }
  return where;
}

void YamlFieldReader::checkKeys(const YAML::Node& node, const std::string& path,
                                const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) throw InputError(at(node, path), "expected a mapping with keys: " + joinedNames(allowed));
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    const std::string qualified = path.empty() ? key : path + "." + key;
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw InputError(at(item.first, qualified),
                       "unknown key" + didYouMean(key, allowed) + "; expected one of: " + joinedNames(allowed));
    if (!seen.insert(key).second) throw InputError(at(item.first, qualified), "key given twice");
  }
}

namespace {

// What a wrong value was, for the message.
std::string shown(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : std::string("a collection"); }

}  // namespace

double YamlFieldReader::number(const YAML::Node& node, const std::string& key) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
    throw InputError(at(node, key), "expected a finite number, got '" + shown(node) + "'");
  return value;
}

long long YamlFieldReader::integer(const YAML::Node& node, const std::string& key, long long min, long long max) const {
  long long value = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value))
    throw InputError(at(node, key), "expected an integer, got '" + shown(node) + "'");
  if (value < min || value > max)
    throw InputError(at(node, key), std::to_string(value) + " is out of range [" + std::to_string(min) + ", " +
                                        std::to_string(max) + "]");
  return value;
}

bool YamlFieldReader::boolean(const YAML::Node& node, const std::string& key) const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    throw InputError(at(node, key), "expected true or false");
  return value;
}

std::size_t YamlFieldReader::choice(const YAML::Node& node, const std::string& key,
                                    const std::vector<std::string>& names) const {
  if (!node.IsScalar() || node.Scalar().empty()) throw InputError(at(node, key), "expected a single value");
  const std::string& text = node.Scalar();
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end())
    throw InputError(at(node, key), "unknown value '" + text + "'" + didYouMean(text, names) +
                                        "; expected one of: " + joinedNames(names));
  return static_cast<std::size_t>(found - names.begin());
}

}  // namespace dojo::core
