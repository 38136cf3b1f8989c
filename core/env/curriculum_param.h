#pragma once
// A scene's curriculum declaration: scene parameters that move linearly with a difficulty level λ
// in [0, 1], and the scene parameters they give at a level.

#include <string>
#include <vector>

#include "core/params/param_set.h"

namespace dojo::core {

/// How a curriculum value becomes the parameter's value.
enum class CurriculumRounding {
  None,         ///< the linear value itself (Float parameters)
  HalfEven,     ///< to the nearest integer, halves to even (Python's round(): 3.5 → 4, 4.5 → 4)
  HalfAwayZero  ///< to the nearest integer, halves away from zero (3.5 → 4, 4.5 → 5)
};

/// One scene parameter driven by the curriculum: value(λ) = atZero + λ · (atOne − atZero), then rounded.
/// The key names a scene parameter that is not ApplyWhen::Restart; the scene reads it at its next
/// reset and keeps what it derives from it for the episode in its snapshot(), so a restored env
/// continues an episode with the values it began with.
struct CurriculumParam {
  /// The scene parameter's key, e.g. "extent".
  std::string key;
  /// Its value at λ = 0 (the easiest task).
  double atZero = 0.0;
  /// Its value at λ = 1 (the full task, also used for evaluation).
  double atOne = 1.0;
  /// Rounding rule (integer parameters need one).
  CurriculumRounding rounding = CurriculumRounding::None;
};

/// The value of one curriculum parameter at level `level` (clamped to [0, 1]).
double curriculumValue(const CurriculumParam& param, double level);

/// `base` with every declared parameter set to its value at `level`. Throws InputError naming
/// `scene.<key>` when a value falls outside the parameter's range.
ParamSet sceneParamsAtLevel(const ParamSet& base, const std::vector<CurriculumParam>& params, double level);

/// Checks a declaration against the scene's parameters: every key exists, appears once and is not a
/// Restart parameter, Int parameters have a rounding rule, and both ends are within the range.
/// Throws std::logic_error naming the scene and key (a declaration error is a programming error).
void checkCurriculumDeclaration(const std::string& sceneId, const std::vector<CurriculumParam>& params,
                                const ParamSet& sceneParams);

}  // namespace dojo::core
