#pragma once
// Binds the fields of a plain config struct to ParamSpecs, once, in the struct's `describe` method.
//
//   struct PpoConfig {
//     double learningRate = 3e-4;
//     template <class Binder> void describe(Binder& b) {
//       b.field(learningRate, {.key = "learning_rate", .label = "Learning rate", .help = "Adam step size.",
//                              .min = 1e-7, .max = 1.0, .logScale = true, .when = ApplyWhen::Live});
//     }
//   };
//
// The field's C++ type sets the spec's type and its initial value sets the default.

#include <algorithm>
#include <array>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/params/param_set.h"

namespace dojo::core {

namespace detail {

// Maps a C++ field type to its ParamType and ParamValue representation.
template <class T>
constexpr ParamType paramTypeOf() {
  if constexpr (std::is_same_v<T, bool>)
    return ParamType::Bool;
  else if constexpr (std::is_integral_v<T>)
    return ParamType::Int;
  else if constexpr (std::is_floating_point_v<T>)
    return ParamType::Float;
  else if constexpr (std::is_same_v<T, std::string>)
    return ParamType::String;
  else if constexpr (std::is_same_v<T, std::array<double, 3>>)
    return ParamType::Vec3;
  else if constexpr (std::is_same_v<T, std::vector<int>>)
    return ParamType::IntList;
  else if constexpr (std::is_same_v<T, std::vector<double>>)
    return ParamType::FloatList;
  else
    static_assert(sizeof(T) == 0, "unsupported parameter field type");
}

// NOLINTBEGIN(bugprone-branch-clone): the `if constexpr` branches that return `field` do so for
// different T; clang-tidy 14 compares the branches of one instantiation as if they were clones.
template <class T>
ParamValue toParamValue(const T& field) {
  if constexpr (std::is_same_v<T, bool>)
    return field;
  else if constexpr (std::is_integral_v<T>)
    return static_cast<long long>(field);
  else if constexpr (std::is_floating_point_v<T>)
    return static_cast<double>(field);
  else if constexpr (std::is_same_v<T, std::vector<int>>)
    return std::vector<long long>(field.begin(), field.end());
  else
    return field;
}
// NOLINTEND(bugprone-branch-clone)

template <class T>
void fromParamValue(const ParamValue& value, T& field) {
  if constexpr (std::is_same_v<T, bool>)
    field = std::get<bool>(value);
  else if constexpr (std::is_integral_v<T>)
    field = static_cast<T>(std::get<long long>(value));
  else if constexpr (std::is_floating_point_v<T>)
    field = static_cast<T>(std::get<double>(value));
  else if constexpr (std::is_same_v<T, std::vector<int>>) {
    const auto& list = std::get<std::vector<long long>>(value);
    field.assign(list.begin(), list.end());
  } else
    field = std::get<T>(value);
}

}  // namespace detail

/// Collects the specs of a config struct, with defaults taken from the fields' current values.
class ParamSpecCollector {
 public:
  template <class T>
  void field(T& member, ParamSpec spec) {
    spec.type = detail::paramTypeOf<T>();
    if (spec.type == ParamType::String && !spec.choices.empty()) spec.type = ParamType::Enum;
    spec.defaultValue = detail::toParamValue(member);
    m_specs.push_back(std::move(spec));
  }
  template <class E>
  void enumField(E& member, ParamSpec spec, const std::vector<std::pair<std::string, E>>& names) {
    spec.type = ParamType::Enum;
    spec.choices.clear();
    for (const auto& [name, value] : names) {
      spec.choices.push_back(name);
      if (value == member) spec.defaultValue = name;
    }
    m_specs.push_back(std::move(spec));
  }
  std::vector<ParamSpec> take() { return std::move(m_specs); }

 private:
  std::vector<ParamSpec> m_specs;
};

/// Writes validated values from a ParamSet into a config struct's fields.
class ParamApplier {
 public:
  explicit ParamApplier(const ParamSet& set) : m_set(set) {}
  template <class T>
  void field(T& member, const ParamSpec& spec) {
    if (m_set.has(spec.key)) detail::fromParamValue(m_set.value(spec.key), member);
  }
  template <class E>
  void enumField(E& member, const ParamSpec& spec, const std::vector<std::pair<std::string, E>>& names) {
    if (!m_set.has(spec.key)) return;
    const auto& key = std::get<std::string>(m_set.value(spec.key));
    for (const auto& [name, value] : names)
      if (name == key) member = value;
  }

 private:
  const ParamSet& m_set;
};

/// The fields an applyLiveEdits call changed, for learners that must react to a new value
/// (restart a decay from it, hand it to an object that keeps its own copy).
class LiveEdits {
 public:
  /// True when `field`, a member of the config given to applyLiveEdits, took a new value.
  template <class T>
  bool changed(const T& field) const {
    return std::find(m_fields.begin(), m_fields.end(), static_cast<const void*>(&field)) != m_fields.end();
  }
  /// The keys of the changed fields, in declaration order.
  const std::vector<std::string>& keys() const { return m_keys; }
  /// Records that the field at `field` with this key changed (used by LiveEditApplier).
  void add(const void* field, const std::string& key) {
    m_fields.push_back(field);
    m_keys.push_back(key);
  }

 private:
  std::vector<const void*> m_fields;
  std::vector<std::string> m_keys;
};

/// Writes the values of the Live specs from a ParamSet into a running config's fields; fields of
/// NextEpisode and Restart specs keep the values the learner was built with.
class LiveEditApplier {
 public:
  explicit LiveEditApplier(const ParamSet& set) : m_set(set) {}
  template <class T>
  void field(T& member, const ParamSpec& spec) {
    if (spec.when != ApplyWhen::Live || !m_set.has(spec.key)) return;
    T value = member;
    detail::fromParamValue(m_set.value(spec.key), value);
    assign(member, std::move(value), spec);
  }
  template <class E>
  void enumField(E& member, const ParamSpec& spec, const std::vector<std::pair<std::string, E>>& names) {
    if (spec.when != ApplyWhen::Live || !m_set.has(spec.key)) return;
    const auto& key = std::get<std::string>(m_set.value(spec.key));
    for (const auto& [name, value] : names)
      if (name == key) assign(member, value, spec);
  }
  /// The fields that changed.
  LiveEdits take() { return std::move(m_edits); }

 private:
  template <class T>
  void assign(T& member, T value, const ParamSpec& spec) {
    if (value == member) return;
    member = std::move(value);
    m_edits.add(&member, spec.key);
  }
  const ParamSet& m_set;
  LiveEdits m_edits;
};

/// Reads a config struct's fields into a ParamSet of its specs.
class ParamReader {
 public:
  explicit ParamReader(ParamSet& set) : m_set(set) {}
  template <class T>
  void field(T& member, const ParamSpec& spec) {
    m_set.set(spec.key, detail::toParamValue(member));
  }
  template <class E>
  void enumField(E& member, const ParamSpec& spec, const std::vector<std::pair<std::string, E>>& names) {
    for (const auto& [name, value] : names)
      if (value == member) m_set.set(spec.key, name);
  }

 private:
  ParamSet& m_set;
};

/// The specs of a config type (defaults from a default-constructed instance).
template <class Config>
std::vector<ParamSpec> paramSpecsOf(Config config = {}) {
  ParamSpecCollector collector;
  config.describe(collector);
  return collector.take();
}

/// A ParamSet holding a config's current field values.
template <class Config>
ParamSet paramSetOf(Config config) {
  ParamSet set(paramSpecsOf<Config>());
  ParamReader reader(set);
  config.describe(reader);
  return set;
}

/// A config built from defaults overridden by a ParamSet's values.
template <class Config>
Config configFrom(const ParamSet& set) {
  Config config;
  ParamApplier applier(set);
  config.describe(applier);
  return config;
}

/// Applies an edited ParamSet to a running config: every field whose spec is ApplyWhen::Live takes
/// the edited value, every other field keeps its current one. This is the whole of a learner's
/// setParams for fields it reads from its config on use; the result names the fields that changed
/// for the few that must also react (restart a decay, reset a learned coefficient).
template <class Config>
LiveEdits applyLiveEdits(Config& running, const ParamSet& edited) {
  LiveEditApplier applier(edited);
  running.describe(applier);
  return applier.take();
}

}  // namespace dojo::core
