#pragma once
// ParamSet: values for a list of ParamSpecs, validated on every write.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/params/param_spec.h"

namespace YAML {
class Node;
}

namespace dojo::core {

/// A set of named values, each checked against its spec (type, range, choices) when set.
/// Keys not in the specs are refused with a "did you mean".
class ParamSet {
 public:
  ParamSet() = default;
  /// Creates a set holding every spec's default value.
  explicit ParamSet(std::vector<ParamSpec> specs);

  /// The specs, in declaration order.
  const std::vector<ParamSpec>& specs() const { return m_specs; }
  /// The spec for a key, or nullptr.
  const ParamSpec* spec(const std::string& key) const;
  /// True when the key is declared.
  bool has(const std::string& key) const { return spec(key) != nullptr; }
  /// All keys in declaration order.
  std::vector<std::string> keys() const;

  /// The current value of a declared key (throws std::out_of_range for an undeclared key).
  const ParamValue& value(const std::string& key) const;
  /// The value as a double (Int and Float keys), for plots and reward weights.
  double number(const std::string& key) const;

  /// Sets a value after validating it; `where` locates it in errors (its key is filled in if empty).
  void set(const std::string& key, const ParamValue& value, InputLocation where = {});
  /// Parses text as YAML (e.g. "3e-4", "[64, 64]", "true") and sets it; used by `--set key=value`.
  void setFromText(const std::string& key, const std::string& text, InputLocation where = {});
  /// Sets every key present in a YAML mapping; unknown keys and bad values throw InputError with the
  /// file, line and dotted key (`prefix` + key).
  void setFromYaml(const YAML::Node& mapping, const std::string& file, const std::string& prefix);
  /// Writes all values into a YAML mapping node.
  void writeYaml(YAML::Node& mapping) const;

  /// Converts a YAML node to a value of the spec's type, throwing InputError when it does not fit.
  static ParamValue valueFromYaml(const ParamSpec& spec, const YAML::Node& node, const InputLocation& where);
  /// Checks a value against its spec; throws InputError with the reason.
  static void validate(const ParamSpec& spec, const ParamValue& value, const InputLocation& where);

 private:
  std::vector<ParamSpec> m_specs;
  std::map<std::string, ParamValue> m_values;
};

}  // namespace dojo::core
