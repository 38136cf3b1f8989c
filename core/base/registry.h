#pragma once
// One registry template for everything users pick by id: scenes and algorithms.

#include <algorithm>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/base/text_match.h"

namespace dojo::core {

/// An ordered list of entries with unique stable ids; Entry must have a `std::string id` member.
/// Registration is explicit (one `registerX(registry)` call per scene or algorithm folder).
template <class Entry>
class Registry {
 public:
  /// Adds an entry; a duplicate id is a programming error and throws std::logic_error.
  void add(Entry entry) {
    if (contains(entry.id)) throw std::logic_error("duplicate registry id '" + entry.id + "'");
    m_entries.push_back(std::move(entry));
  }

  /// True when an entry with this id exists.
  bool contains(const std::string& id) const { return findOrNull(id) != nullptr; }

  /// The entry with this id, or nullptr.
  const Entry* findOrNull(const std::string& id) const {
    auto it = std::find_if(m_entries.begin(), m_entries.end(), [&](const Entry& e) { return e.id == id; });
    return it == m_entries.end() ? nullptr : &*it;
  }

  /// The entry with this id; throws InputError naming `where` with a "did you mean" otherwise.
  const Entry& find(const std::string& id, const InputLocation& where, const std::string& what) const {
    if (const Entry* entry = findOrNull(id)) return *entry;
    throw InputError(where, "unknown " + what + " '" + id + "'" + didYouMean(id, ids()) + "; known: " + joinedIds());
  }

  /// All entries in registration order.
  const std::vector<Entry>& entries() const { return m_entries; }

  /// All ids in registration order.
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const auto& e : m_entries) out.push_back(e.id);
    return out;
  }

 private:
  std::string joinedIds() const {
    std::string out;
    for (const auto& e : m_entries) out += (out.empty() ? "" : ", ") + e.id;
    return out;
  }

  std::vector<Entry> m_entries;
};

}  // namespace dojo::core
