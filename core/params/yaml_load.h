#pragma once
// Loading YAML text strictly: yaml-cpp keeps both pairs of a key given twice, we refuse them.

#include <string>

#include <yaml-cpp/yaml.h>

namespace dojo::core {

/// Parses `text` as YAML::Load does, then walks every mapping (nested in mappings and sequences,
/// at any depth) and throws InputError at `file`, the 1-based line and column of the second
/// occurrence, when a mapping holds the same scalar key twice; the error's key is the dotted path
/// of the duplicate behind `keyPrefix` (e.g. "trainer.seed", "axes[1].name") and its message names
/// the first occurrence. A key that is a list or a mapping (`? [a, b]: 1`) is an InputError at its
/// line too, since no file of ours has one (loaders may then read every key as a string). Syntax errors are left to the
/// caller as YAML::Exception, so each loader keeps its own wording for them.
YAML::Node loadYamlText(const std::string& text, const std::string& file, const std::string& keyPrefix = "");

/// The duplicate-key check of loadYamlText on an already parsed node (which must carry its marks).
void rejectDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& keyPrefix = "");

}  // namespace dojo::core
