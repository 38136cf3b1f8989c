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

}  // namespace dojo::core
