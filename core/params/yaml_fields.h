#pragma once
// Reading the fields of a strict YAML file (study, sweep): every error names the file, the 1-based
// line and column, and the dotted key, as core::InputError.

#include <cstddef>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/base/input_error.h"

namespace dojo::core {

/// "a, b, c".
std::string joinedNames(const std::vector<std::string>& words);

/// The typed field readers of one file; a file format's reader derives from it and adds its own.
struct YamlFieldReader {
  /// The file's name, as errors show it.
  std::string file;

  /// Where `node` is in the file, under `key`.
  InputLocation at(const YAML::Node& node, const std::string& key) const;
  /// Rejects a non-mapping, keys outside `allowed` (with a "did you mean") and repeated keys.
  void checkKeys(const YAML::Node& node, const std::string& path, const std::vector<std::string>& allowed) const;
  /// A finite number.
  double number(const YAML::Node& node, const std::string& key) const;
  /// An integer in [min, max].
  long long integer(const YAML::Node& node, const std::string& key, long long min, long long max) const;
  /// true or false.
  bool boolean(const YAML::Node& node, const std::string& key) const;
  /// The index of the scalar among `names` (a non-empty scalar, "did you mean" otherwise).
  std::size_t choice(const YAML::Node& node, const std::string& key, const std::vector<std::string>& names) const;
};

}  // namespace dojo::core
