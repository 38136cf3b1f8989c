#include "core/params/yaml_load.h"

#include <map>
#include <utility>

#include <yaml-cpp/depthguard.h>

#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// A node's 1-based line and column, or 0 when yaml-cpp has no mark for it.
std::pair<int, int> positionOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {0, 0};
  return {mark.line + 1, mark.column >= 0 ? mark.column + 1 : 0};
}

// `prefix` joined with one more path element.
std::string joined(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// Values visited by one walk. Aliases share nodes, so a small file can stand for a huge tree (the
// "billion laughs"); the walk and every reader after it would expand it, so past this many it stops.
constexpr long long kMaxYamlValues = 5'000'000;

struct Walk {
  std::string file;
  long long visited = 0;
};

void walk(const YAML::Node& node, Walk& w, const std::string& path) {
  if (++w.visited > kMaxYamlValues) {
    const auto [line, column] = positionOf(node);
    throw InputError({w.file, line, column, path}, "the document expands to more than " +
                                                       std::to_string(kMaxYamlValues) +
                                                       " values (aliases of aliases?); refusing to read it");
  }
  if (node.IsSequence()) {
    // Sequence items are named by their index.
    for (std::size_t i = 0; i < node.size(); ++i) walk(node[i], w, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;

  // Each scalar key once per mapping: the second occurrence is the error, the first is named in it.
  // A list or mapping as a key (YAML's `? [a, b]: 1`) names nothing in any of our files.
  std::map<std::string, std::pair<int, int>> seen;
  for (const auto& item : node) {
    if (item.first.IsSequence() || item.first.IsMap()) {
      const std::pair<int, int> at = positionOf(item.first);
      throw InputError({w.file, at.first, at.second, path},
                       std::string("a key must be a name, not a ") + (item.first.IsMap() ? "mapping" : "list"));
    }
    if (!item.first.IsScalar()) {
      const auto [line, column] = positionOf(item.first);
      throw InputError({w.file, line, column, path}, "a key must be a name");
    }
    const std::string& key = item.first.Scalar();
    const std::pair<int, int> at = positionOf(item.first);
    const auto [first, inserted] = seen.emplace(key, at);
    if (!inserted) {
      const auto [line, column] = first->second;
      const std::string firstAt =
          line > 0 ? " (first at line " + std::to_string(line) + ", column " + std::to_string(column) + ")" : "";
      throw InputError({w.file, at.first, at.second, joined(path, key)}, "duplicate key '" + key + "'" + firstAt);
    }
    walk(item.second, w, joined(path, key));
  }
}

}  // namespace

void rejectDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& keyPrefix) {
  Walk w{file};
  walk(node, w, keyPrefix);
}

YAML::Node loadYamlText(const std::string& text, const std::string& file, const std::string& keyPrefix) {
  // yaml-cpp stops nesting deeper than its guard with the message "bad file"; say what it means.
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw YAML::ParserException(e.mark, "nested deeper than " + std::to_string(e.depth()) + " levels");
  }
  rejectDuplicateKeys(root, file, keyPrefix);
  return root;
}

}  // namespace dojo::core
