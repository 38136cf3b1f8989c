#pragma once
// ParamSpec: the single description of a tunable, from which YAML, CLI, validation and GUI come.

#include <array>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace dojo::core {

/// The value kinds a tunable can have.
enum class ParamType { Bool, Int, Float, Enum, Vec3, String, IntList, FloatList };

/// When an edit made during training takes effect.
enum class ApplyWhen {
  Live,         ///< at the next safe point (between env steps / updates)
  NextEpisode,  ///< when the affected agent's next episode starts
  Restart       ///< only in a new run; refused while training runs
};

/// A tunable's value. Ints are stored as long long, floats as double, enums as their key string.
using ParamValue = std::variant<bool, long long, double, std::string, std::array<double, 3>, std::vector<long long>,
                                std::vector<double>>;

/// Describes one tunable. The key is the YAML key and never changes; the label is free text.
struct ParamSpec {
  /// Stable snake_case key, as in YAML and `--set key=value`.
  std::string key;
  /// Human label for the GUI.
  std::string label;
  /// One sentence with units, shown as tooltip and in `robodojo list params`.
  std::string help;
  /// Lower bound (inclusive) for Int, Float, Vec3 components and list elements.
  double min = -std::numeric_limits<double>::infinity();
  /// Upper bound (inclusive).
  double max = std::numeric_limits<double>::infinity();
  /// Suggested GUI increment (0: the editor chooses).
  double step = 0.0;
  /// True when the GUI should edit the value on a logarithmic scale (learning rates).
  bool logScale = false;
  /// Unit symbol such as "m", "rad/s", "steps"; empty when dimensionless.
  std::string unit;
  /// GUI group name, such as "Optimizer" or "Exploration".
  std::string group;
  /// When an edit during training takes effect.
  ApplyWhen when = ApplyWhen::Restart;
  /// Allowed keys for Enum (and optionally String) values.
  std::vector<std::string> choices;
  /// Filled in by the binder from the C++ field type.
  ParamType type = ParamType::Float;
  /// Filled in by the binder from the field's initial value.
  ParamValue defaultValue = 0.0;
};

/// "bool", "int", "float", "enum", "vec3", "string", "int list", "float list".
const char* paramTypeName(ParamType type);
/// "live", "next_episode", "restart".
const char* applyWhenName(ApplyWhen when);
/// The value as YAML-compatible text (flow style for lists).
std::string formatParamValue(const ParamValue& value);

}  // namespace dojo::core
